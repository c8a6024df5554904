//! Decoded images kept between runs, next to the IBL bake cache (`<cache dir>/images`), so that a
//! model opened again skips its image decode: DamagedHelmet's five 2048² JPEGs take ~0.3 s of
//! CPU time to decode and ~10 ms to read back from here.
//!
//! An entry is named by a hash of the encoded image's bytes and the decoder's version, and holds
//! the decoded texels behind a header with their size, bit depth and a checksum. A missing,
//! short, foreign or corrupt entry is decoded again and rewritten, never trusted. Entries are
//! written through a temporary file and renamed (`cache_file`), so a reader never sees a partial one. Past
//! `capacity` bytes the least recently read entries are removed.

use std::fs::File;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use super::texture::{Image, ImageData};

/// Bumped whenever Glint's own decoding changes what it produces for the same bytes (the
/// decoder crates' versions are part of the key as well).
const DECODE_VERSION: u32 = 1;
const MAGIC: &[u8; 8] = b"GLINTIMG";
/// Magic, version, bit depth, width, height (4 bytes each after the magic), the encoded image's
/// length (8), then the checksum (8) of the fields before it and the texels.
const HEADER_BYTES: usize = 40;
/// Bytes kept before the least recently read entries go: ~25 models like DamagedHelmet (five
/// 2048² RGBA8 images, 80 MiB).
pub const DEFAULT_CAPACITY: u64 = 2 << 30;
/// A temporary file this old is left over from a writer that was stopped, not one still writing.
const STALE_TEMPORARY: Duration = Duration::from_secs(600);

/// A directory of decoded images.
#[derive(Clone, Debug)]
pub struct ImageCache {
    dir: PathBuf,
    capacity: u64,
}

/// What names an entry: a hash of the encoded image with the decoders' versions (the file name)
/// and the encoded length (kept in the entry and compared, so that a hash collision between two
/// images also needs their lengths to agree).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Key {
    hash: u64,
    encoded_len: u64,
}

impl ImageCache {
    /// The cache in `<cache_dir>/images`, holding at most `DEFAULT_CAPACITY` bytes.
    pub fn new(cache_dir: &Path) -> Self {
        Self::with_capacity(cache_dir, DEFAULT_CAPACITY)
    }

    /// The cache in `<cache_dir>/images`, holding at most `capacity` bytes.
    pub fn with_capacity(cache_dir: &Path, capacity: u64) -> Self {
        Self { dir: cache_dir.join("images"), capacity }
    }

    /// The key of an encoded image: its bytes, Glint's decode version and the decoder crates'.
    pub fn key(encoded: &[u8]) -> Key {
        let versions = format!("{DECODE_VERSION} {}", env!("GLINT_DECODER_VERSIONS"));
        Key { hash: fast_hash(encoded, fast_hash(versions.as_bytes(), 0)), encoded_len: encoded.len() as u64 }
    }

    /// The file an entry is kept in.
    pub fn path(&self, key: Key) -> PathBuf {
        self.dir.join(format!("{:016x}.texels", key.hash))
    }

    /// The decoded image stored under `key`, named `name`; `None` unless a whole, valid entry is
    /// there. A hit marks the entry as recently used.
    pub fn read(&self, key: Key, name: &str) -> Option<Image> {
        let path = self.path(key);
        let mut file = File::open(&path).ok()?;
        let mut header = [0u8; HEADER_BYTES];
        file.read_exact(&mut header).ok()?;
        let word = |at: usize| u32::from_le_bytes(header[at..at + 4].try_into().expect("4 bytes"));
        let long = |at: usize| u64::from_le_bytes(header[at..at + 8].try_into().expect("8 bytes"));
        let (version, bits, width, height) = (word(8), word(12), word(16), word(20));
        if &header[..8] != MAGIC
            || version != DECODE_VERSION
            || long(24) != key.encoded_len
            || width == 0
            || height == 0
        {
            return None;
        }
        let texels = (width as usize).checked_mul(height as usize)?.checked_mul(4)?;
        let bytes = match bits {
            8 => texels,
            16 => texels.checked_mul(2)?,
            _ => return None,
        };
        if file.metadata().ok()?.len() != (HEADER_BYTES + bytes) as u64 {
            return None;
        }
        let mut payload = vec![0u8; bytes];
        file.read_exact(&mut payload).ok()?;
        if checksum(&header[..32], &payload) != long(32) {
            log::warn!("'{}': corrupt cached image; decoding it again", path.display());
            return None;
        }
        // Recently used: eviction takes the oldest modification times first. Setting a time
        // needs a handle with write access on some systems.
        let touched = File::options().write(true).open(&path).and_then(|f| f.set_modified(SystemTime::now()));
        if let Err(e) = touched {
            log::debug!("'{}': cannot mark the cached image as used ({e})", path.display());
        }
        let data = if bits == 8 {
            ImageData::Rgba8(payload)
        } else {
            ImageData::Rgba16(payload.chunks_exact(2).map(|c| u16::from_le_bytes([c[0], c[1]])).collect())
        };
        Some(Image { name: name.to_string(), width, height, data })
    }

    /// Stores `image` under `key`, then trims the cache to its capacity. Failures are logged:
    /// the cache only saves time.
    pub fn write(&self, key: Key, image: &Image) {
        if let Err(e) = self.try_write(key, image) {
            log::warn!("cannot write the image cache '{}': {e}", self.path(key).display());
        }
    }

    fn try_write(&self, key: Key, image: &Image) -> std::io::Result<()> {
        let converted;
        let (bits, payload): (u32, &[u8]) = match &image.data {
            ImageData::Rgba8(data) => (8, data),
            ImageData::Rgba16(data) => {
                converted = data.iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>();
                (16, &converted)
            }
        };
        let mut header = Vec::with_capacity(HEADER_BYTES);
        header.extend_from_slice(MAGIC);
        for word in [DECODE_VERSION, bits, image.width, image.height] {
            header.extend_from_slice(&word.to_le_bytes());
        }
        header.extend_from_slice(&key.encoded_len.to_le_bytes());
        let sum = checksum(&header, payload);
        header.extend_from_slice(&sum.to_le_bytes());
        crate::cache_file::write_atomically(&self.path(key), &[&header, payload])?;
        self.trim()
    }

    /// Removes the least recently used entries until the rest fit the capacity, and temporary
    /// files that stopped writers left behind.
    fn trim(&self) -> std::io::Result<()> {
        let now = SystemTime::now();
        let mut entries = Vec::new();
        for entry in std::fs::read_dir(&self.dir)?.flatten() {
            let path = entry.path();
            let Ok((modified, len)) = entry.metadata().and_then(|m| Ok((m.modified()?, m.len()))) else { continue };
            match path.extension().and_then(|e| e.to_str()) {
                Some("texels") => entries.push((modified, len, path)),
                Some(crate::cache_file::TEMPORARY_EXTENSION)
                    if now.duration_since(modified).is_ok_and(|age| age > STALE_TEMPORARY) =>
                {
                    let _ = std::fs::remove_file(&path);
                }
                _ => {}
            }
        }
        let mut total: u64 = entries.iter().map(|e| e.1).sum();
        entries.sort();
        for (_, len, path) in entries {
            if total <= self.capacity {
                break;
            }
            // Gone already: another writer trimmed it.
            let removed = match std::fs::remove_file(&path) {
                Ok(()) => true,
                Err(e) => e.kind() == std::io::ErrorKind::NotFound,
            };
            if removed {
                log::debug!("image cache: removed '{}' ({len} bytes) to stay under its capacity", path.display());
                total -= len;
            }
        }
        Ok(())
    }
}

/// The checksum of an entry: its texels, seeded with the header fields before the checksum.
fn checksum(header: &[u8], payload: &[u8]) -> u64 {
    fast_hash(payload, fast_hash(header, 0))
}

const P1: u64 = 0x9e37_79b1_85eb_ca87;
const P2: u64 = 0xc2b2_ae3d_27d4_eb4f;
const P3: u64 = 0x1656_67b1_9e37_79f9;
const P4: u64 = 0x85eb_ca77_c2b2_ae63;
const P5: u64 = 0x27d4_eb2f_1656_67c5;

/// One accumulator step of XXH64 (Collet): multiply, rotate, multiply, so that every input bit
/// reaches every output bit within a few steps.
fn round(accumulator: u64, word: u64) -> u64 {
    accumulator.wrapping_add(word.wrapping_mul(P2)).rotate_left(31).wrapping_mul(P1)
}

fn word_at(bytes: &[u8], at: usize) -> u64 {
    u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"))
}

/// A 64-bit hash of `bytes` with XXH64's structure: four independent lanes over 32-byte stripes
/// (~4× the speed of one dependent chain: a cached 2048² image's 16 MiB in a few ms), merged,
/// the length and the tail mixed in, then an avalanche.
pub fn fast_hash(bytes: &[u8], seed: u64) -> u64 {
    let stripes = bytes.len() / 32;
    let mut h = if stripes == 0 {
        seed.wrapping_add(P5)
    } else {
        let mut lanes = [seed.wrapping_add(P1).wrapping_add(P2), seed.wrapping_add(P2), seed, seed.wrapping_sub(P1)];
        for stripe in bytes[..stripes * 32].chunks_exact(32) {
            for (lane, accumulator) in lanes.iter_mut().enumerate() {
                *accumulator = round(*accumulator, word_at(stripe, lane * 8));
            }
        }
        let mut h = lanes[0]
            .rotate_left(1)
            .wrapping_add(lanes[1].rotate_left(7))
            .wrapping_add(lanes[2].rotate_left(12))
            .wrapping_add(lanes[3].rotate_left(18));
        for lane in lanes {
            h = (h ^ round(0, lane)).wrapping_mul(P1).wrapping_add(P4);
        }
        h
    };
    h = h.wrapping_add(bytes.len() as u64);
    let mut tail = &bytes[stripes * 32..];
    while tail.len() >= 8 {
        h = (h ^ round(0, word_at(tail, 0))).rotate_left(27).wrapping_mul(P1).wrapping_add(P4);
        tail = &tail[8..];
    }
    if tail.len() >= 4 {
        let word = u32::from_le_bytes(tail[..4].try_into().expect("4 bytes")) as u64;
        h = (h ^ word.wrapping_mul(P1)).rotate_left(23).wrapping_mul(P2).wrapping_add(P3);
        tail = &tail[4..];
    }
    for &byte in tail {
        h = (h ^ (byte as u64).wrapping_mul(P5)).rotate_left(11).wrapping_mul(P1);
    }
    h ^= h >> 33;
    h = h.wrapping_mul(P2);
    h ^= h >> 29;
    h = h.wrapping_mul(P3);
    h ^ (h >> 32)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("glint-image-cache-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    fn image(width: u32, height: u32, seed: u8) -> Image {
        let data = (0..width * height * 4).map(|i| (i as u8).wrapping_mul(31).wrapping_add(seed)).collect();
        Image { name: "test".into(), width, height, data: ImageData::Rgba8(data) }
    }

    #[test]
    fn an_entry_round_trips_and_a_changed_byte_is_a_miss() {
        let dir = dir("round-trip");
        let cache = ImageCache::new(&dir);
        let eight = image(7, 5, 3);
        let sixteen = Image {
            name: "deep".into(),
            width: 3,
            height: 2,
            data: ImageData::Rgba16((0..24).map(|i| i * 2731).collect()),
        };
        let (one, two) = (ImageCache::key(b"one"), ImageCache::key(b"two"));
        assert!(cache.read(one, "test").is_none(), "an empty cache has no entry");
        cache.write(one, &eight);
        cache.write(two, &sixteen);
        assert_eq!(cache.read(one, "test").as_ref(), Some(&eight));
        assert_eq!(cache.read(two, "deep").as_ref(), Some(&sixteen));
        let longer = Key { encoded_len: 4, ..one };
        assert!(cache.read(longer, "test").is_none(), "an entry of another encoded length is another image's");

        let path = cache.path(one);
        let original = std::fs::read(&path).unwrap();
        let mut bytes = original.clone();
        let last = bytes.len() - 1;
        bytes[last] ^= 1;
        std::fs::write(&path, &bytes).unwrap();
        assert!(cache.read(one, "test").is_none(), "a corrupt payload must not be trusted");
        // Width and height swapped: the same payload size, a checksum over the header catches it.
        let mut swapped = original.clone();
        swapped[16..20].copy_from_slice(&5u32.to_le_bytes());
        swapped[20..24].copy_from_slice(&7u32.to_le_bytes());
        std::fs::write(&path, &swapped).unwrap();
        assert!(cache.read(one, "test").is_none(), "a changed header must not be trusted");
        std::fs::write(&path, &original[..original.len() - 1]).unwrap();
        assert!(cache.read(one, "test").is_none(), "a short entry must not be read");
        std::fs::write(&path, b"GLINTIMG").unwrap();
        assert!(cache.read(one, "test").is_none(), "a header alone is no entry");
        cache.write(one, &eight);
        assert_eq!(cache.read(one, "test").as_ref(), Some(&eight), "a rewritten entry serves again");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn keys_follow_the_encoded_bytes() {
        assert_eq!(ImageCache::key(b"same bytes"), ImageCache::key(b"same bytes"));
        assert_ne!(ImageCache::key(b"same bytes"), ImageCache::key(b"same bytez"));
        // Every length class of the tail, and a moved byte, changes the hash.
        let bytes: Vec<u8> = (0..100).collect();
        let hashes: std::collections::HashSet<u64> = (0..=bytes.len()).map(|n| fast_hash(&bytes[..n], 0)).collect();
        assert_eq!(hashes.len(), bytes.len() + 1);
        let mut swapped = bytes.clone();
        swapped.swap(40, 41);
        assert_ne!(fast_hash(&bytes, 0), fast_hash(&swapped, 0));
        // Top bits of one lane's word and of its next word flipped together: a multiply-xorshift
        // step without a rotation cancelled this change.
        let mut flipped = bytes.clone();
        flipped[7] ^= 0x80;
        flipped[32 + 7] ^= 0x80;
        flipped[32 + 4] ^= 0x01;
        assert_ne!(fast_hash(&bytes, 0), fast_hash(&flipped, 0));
        // Every single-bit change of a stripe changes the hash.
        let stripe: Vec<u8> = (0..64).collect();
        let base = fast_hash(&stripe, 7);
        for bit in 0..64 * 8 {
            let mut changed = stripe.clone();
            changed[bit / 8] ^= 1 << (bit % 8);
            assert_ne!(fast_hash(&changed, 7), base, "bit {bit}");
        }
    }

    #[test]
    fn past_its_capacity_the_least_recently_read_entries_go() {
        let dir = dir("capacity");
        // Each entry: its header and 16×16×4 texels.
        let entry = (HEADER_BYTES + 16 * 16 * 4) as u64;
        let cache = ImageCache::with_capacity(&dir, 2 * entry);
        let old = SystemTime::now() - Duration::from_secs(3600);
        let [one, two, three] = [b"1", b"2", b"3"].map(|b| ImageCache::key(b));
        cache.write(one, &image(16, 16, 1));
        cache.write(two, &image(16, 16, 2));
        for key in [one, two] {
            File::options().write(true).open(cache.path(key)).unwrap().set_modified(old).unwrap();
        }
        // A writer stopped an hour ago left a temporary file; one writing now has a fresh one.
        let (stale, fresh) = (dir.join("images/0.texels.1-1.partial"), dir.join("images/0.texels.2-1.partial"));
        std::fs::write(&stale, b"partial").unwrap();
        File::options().write(true).open(&stale).unwrap().set_modified(old).unwrap();
        std::fs::write(&fresh, b"partial").unwrap();
        // Reading entry one makes entry two the least recently used.
        assert!(cache.read(one, "test").is_some());
        cache.write(three, &image(16, 16, 3));
        assert!(cache.path(one).exists(), "the entry read last must stay");
        assert!(!cache.path(two).exists(), "the least recently used entry must go");
        assert!(cache.path(three).exists(), "the new entry must stay");
        assert!(!stale.exists() && fresh.exists(), "only a stopped writer's temporary file goes");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

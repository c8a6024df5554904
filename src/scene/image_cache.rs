//! Decoded images kept between runs, next to the IBL bake cache (`<cache dir>/images`), so that a
//! model opened again skips its image decode: DamagedHelmet's five 2048² JPEGs take ~0.3 s of
//! CPU time to decode and ~10 ms to read back from here.
//!
//! An entry is named by a hash of the encoded image's bytes and the decoder's version, and holds
//! the decoded texels behind a header with their size, bit depth and a checksum. A missing,
//! short, foreign or corrupt entry is decoded again and rewritten, never trusted. Entries are
//! written through a temporary file and renamed, so a reader never sees a partial one. Past
//! `capacity` bytes the least recently read entries are removed.

use std::fs::File;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use super::texture::{Image, ImageData};

/// Bumped whenever decoding changes what it produces for the same bytes.
const DECODE_VERSION: u32 = 1;
const MAGIC: &[u8; 8] = b"GLINTIMG";
const HEADER_BYTES: usize = 32;
/// Bytes kept before the least recently read entries go: ~25 models like DamagedHelmet (five
/// 2048² RGBA8 images, 80 MiB).
pub const DEFAULT_CAPACITY: u64 = 2 << 30;

/// A directory of decoded images.
#[derive(Clone, Debug)]
pub struct ImageCache {
    dir: PathBuf,
    capacity: u64,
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

    /// The key of an encoded image: its bytes, the decoder's version and this build's.
    pub fn key(encoded: &[u8]) -> u64 {
        let version = fast_hash(env!("CARGO_PKG_VERSION").as_bytes(), DECODE_VERSION as u64);
        fast_hash(encoded, version)
    }

    /// The file an entry is kept in.
    pub fn path(&self, key: u64) -> PathBuf {
        self.dir.join(format!("{key:016x}.texels"))
    }

    /// The decoded image stored under `key`, named `name`; `None` unless a whole, valid entry is
    /// there. A hit marks the entry as recently used.
    pub fn read(&self, key: u64, name: &str) -> Option<Image> {
        let path = self.path(key);
        let mut file = File::open(&path).ok()?;
        let mut header = [0u8; HEADER_BYTES];
        file.read_exact(&mut header).ok()?;
        let word = |at: usize| u32::from_le_bytes(header[at..at + 4].try_into().expect("4 bytes"));
        let (version, bits, width, height) = (word(8), word(12), word(16), word(20));
        let checksum = u64::from_le_bytes(header[24..32].try_into().expect("8 bytes"));
        if &header[..8] != MAGIC || version != DECODE_VERSION || width == 0 || height == 0 {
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
        if fast_hash(&payload, 0) != checksum {
            log::warn!("'{}': corrupt cached image; decoding it again", path.display());
            return None;
        }
        // Recently used: eviction takes the oldest modification times first.
        let _ = file.set_modified(std::time::SystemTime::now());
        let data = if bits == 8 {
            ImageData::Rgba8(payload)
        } else {
            ImageData::Rgba16(payload.chunks_exact(2).map(|c| u16::from_le_bytes([c[0], c[1]])).collect())
        };
        Some(Image { name: name.to_string(), width, height, data })
    }

    /// Stores `image` under `key`, then trims the cache to its capacity. Failures are logged:
    /// the cache only saves time.
    pub fn write(&self, key: u64, image: &Image) {
        if let Err(e) = self.try_write(key, image) {
            log::warn!("cannot write the image cache '{}': {e}", self.path(key).display());
        }
    }

    fn try_write(&self, key: u64, image: &Image) -> std::io::Result<()> {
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
        header.extend_from_slice(&fast_hash(payload, 0).to_le_bytes());
        std::fs::create_dir_all(&self.dir)?;
        let path = self.path(key);
        let temp = path.with_extension(format!("tmp-{}-{:?}", std::process::id(), std::thread::current().id()));
        let written = File::create(&temp).and_then(|mut file| {
            file.write_all(&header)?;
            file.write_all(payload)
        });
        if let Err(e) = written.and_then(|()| std::fs::rename(&temp, &path)) {
            let _ = std::fs::remove_file(&temp);
            return Err(e);
        }
        self.trim()
    }

    /// Removes the least recently used entries until the rest fit the capacity.
    fn trim(&self) -> std::io::Result<()> {
        let mut entries = Vec::new();
        for entry in std::fs::read_dir(&self.dir)? {
            let entry = entry?;
            let Ok(metadata) = entry.metadata() else { continue };
            if entry.path().extension().is_some_and(|e| e == "texels") {
                entries.push((metadata.modified()?, metadata.len(), entry.path()));
            }
        }
        let mut total: u64 = entries.iter().map(|e| e.1).sum();
        entries.sort();
        for (_, len, path) in entries {
            if total <= self.capacity {
                break;
            }
            if std::fs::remove_file(&path).is_ok() {
                log::debug!("image cache: removed '{}' ({len} bytes) to stay under its capacity", path.display());
                total -= len;
            }
        }
        Ok(())
    }
}

/// A 64-bit hash of `bytes` over four independent lanes of 8-byte words (multiply and xor-shift,
/// the constants of splitmix64), ~4× the speed of one dependent chain: a cached 2048² image's
/// 16 MiB checksum costs ~2 ms, where byte-wise FNV-1a took ~12.
pub fn fast_hash(bytes: &[u8], seed: u64) -> u64 {
    const K: [u64; 4] = [0x9e37_79b9_7f4a_7c15, 0xbf58_476d_1ce4_e5b9, 0x94d0_49bb_1331_11eb, 0xff51_afd7_ed55_8ccd];
    let mut lanes = [seed ^ K[0], seed ^ K[1], seed ^ K[2], seed ^ K[3]];
    let mix = |h: u64, w: u64, k: u64| {
        let h = (h ^ w).wrapping_mul(k);
        h ^ (h >> 31)
    };
    let mut blocks = bytes.chunks_exact(32);
    for block in &mut blocks {
        for (lane, (h, k)) in lanes.iter_mut().zip(K).enumerate() {
            let w = u64::from_le_bytes(block[lane * 8..lane * 8 + 8].try_into().expect("8 bytes"));
            *h = mix(*h, w, k);
        }
    }
    let mut tail = [0u8; 32];
    let rest = blocks.remainder();
    tail[..rest.len()].copy_from_slice(rest);
    for (lane, (h, k)) in lanes.iter_mut().zip(K).enumerate() {
        let w = u64::from_le_bytes(tail[lane * 8..lane * 8 + 8].try_into().expect("8 bytes"));
        *h = mix(*h, w, k);
    }
    let mut h = bytes.len() as u64;
    for (lane, k) in lanes.iter().zip(K) {
        h = mix(h, *lane, k);
    }
    h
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
        assert!(cache.read(1, "test").is_none(), "an empty cache has no entry");
        cache.write(1, &eight);
        cache.write(2, &sixteen);
        assert_eq!(cache.read(1, "test").as_ref(), Some(&eight));
        assert_eq!(cache.read(2, "deep").as_ref(), Some(&sixteen));

        let path = cache.path(1);
        let mut bytes = std::fs::read(&path).unwrap();
        let last = bytes.len() - 1;
        bytes[last] ^= 1;
        std::fs::write(&path, &bytes).unwrap();
        assert!(cache.read(1, "test").is_none(), "a corrupt payload must not be trusted");
        std::fs::write(&path, &bytes[..bytes.len() - 1]).unwrap();
        assert!(cache.read(1, "test").is_none(), "a short entry must not be read");
        std::fs::write(&path, b"GLINTIMG").unwrap();
        assert!(cache.read(1, "test").is_none(), "a header alone is no entry");
        cache.write(1, &eight);
        assert_eq!(cache.read(1, "test").as_ref(), Some(&eight), "a rewritten entry serves again");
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
    }

    #[test]
    fn past_its_capacity_the_least_recently_read_entries_go() {
        let dir = dir("capacity");
        // Each entry: 32 header bytes and 16×16×4 texels.
        let entry = (HEADER_BYTES + 16 * 16 * 4) as u64;
        let cache = ImageCache::with_capacity(&dir, 2 * entry);
        let old = std::time::SystemTime::now() - std::time::Duration::from_secs(3600);
        cache.write(1, &image(16, 16, 1));
        cache.write(2, &image(16, 16, 2));
        for key in [1, 2] {
            File::options().write(true).open(cache.path(key)).unwrap().set_modified(old).unwrap();
        }
        // Reading entry 1 makes entry 2 the least recently used.
        assert!(cache.read(1, "test").is_some());
        cache.write(3, &image(16, 16, 3));
        assert!(cache.path(1).exists(), "the entry read last must stay");
        assert!(!cache.path(2).exists(), "the least recently used entry must go");
        assert!(cache.path(3).exists(), "the new entry must stay");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

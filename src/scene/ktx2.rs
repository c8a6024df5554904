//! A minimal KTX 2.0 writer/reader (Khronos KTX File Format Specification 2.0) for the
//! uncompressed float images the IBL bake caches: 2D or cube, any mip count, one basic Data
//! Format Descriptor, key/value data, no supercompression. Standard tools (ktx info, Khronos'
//! viewers) open the files.

const IDENTIFIER: [u8; 12] = [0xAB, b'K', b'T', b'X', b' ', b'2', b'0', 0xBB, b'\r', b'\n', 0x1A, b'\n'];

/// VkFormat values this module describes.
pub const VK_FORMAT_R16G16_SFLOAT: u32 = 83;
/// `VK_FORMAT_R16G16B16A16_SFLOAT`: four 16-bit float channels (8-byte texels).
pub const VK_FORMAT_R16G16B16A16_SFLOAT: u32 = 97;

/// An image as stored: `levels[l]` holds level l, all faces one after another.
#[derive(Clone, Debug, PartialEq)]
pub struct Ktx2Image {
    /// The texels' VkFormat; only the `VK_FORMAT_*` constants of this module are supported.
    pub vk_format: u32,
    /// Width of level 0 in texels.
    pub width: u32,
    /// Height of level 0 in texels.
    pub height: u32,
    /// 1 for a 2D image, 6 for a cube map (faces in +X, −X, +Y, −Y, +Z, −Z order).
    pub faces: u32,
    /// Mip levels, level 0 (the largest) first; each holds the tightly packed texels of every face.
    pub levels: Vec<Vec<u8>>,
    /// Key/value metadata (keys must not contain NUL).
    pub metadata: Vec<(String, Vec<u8>)>,
}

fn channels(vk_format: u32) -> Option<u32> {
    match vk_format {
        VK_FORMAT_R16G16_SFLOAT => Some(2),
        VK_FORMAT_R16G16B16A16_SFLOAT => Some(4),
        _ => None,
    }
}

fn push_u32(out: &mut Vec<u8>, v: u32) {
    out.extend_from_slice(&v.to_le_bytes());
}
fn push_u64(out: &mut Vec<u8>, v: u64) {
    out.extend_from_slice(&v.to_le_bytes());
}

/// The basic DFD block for 16-bit float RGBA/RG, linear Rec.709 (KDFD 1.3 §5).
fn data_format_descriptor(vk_format: u32) -> Vec<u8> {
    let n = channels(vk_format).expect("callers check the format");
    let mut block = Vec::new();
    push_u32(&mut block, 0); // vendorId 0 (Khronos), descriptorType 0 (basic)
    push_u32(&mut block, 2 | ((24 + 16 * n) << 16)); // versionNumber 2, descriptorBlockSize
    push_u32(&mut block, 1 | (1 << 8) | (1 << 16)); // colorModel RGBSDA, primaries BT.709, transfer linear, flags 0
    push_u32(&mut block, 0); // texel block 1×1×1×1
    push_u32(&mut block, 2 * n); // bytesPlane0
    push_u32(&mut block, 0); // bytesPlane4..7
    let ids: &[u32] = if n == 2 { &[0, 1] } else { &[0, 1, 2, 15] };
    for (i, &id) in ids.iter().enumerate() {
        // bitOffset, bitLength − 1, channel id with the FLOAT and SIGNED qualifiers.
        push_u32(&mut block, (16 * i as u32) | (15 << 16) | ((id | 0x80 | 0x40) << 24));
        push_u32(&mut block, 0); // sample position
        push_u32(&mut block, 0xBF80_0000); // sampleLower = −1.0 (float channels)
        push_u32(&mut block, 0x3F80_0000); // sampleUpper = 1.0
    }
    let mut dfd = Vec::new();
    push_u32(&mut dfd, 4 + block.len() as u32);
    dfd.extend(block);
    dfd
}

fn key_value_data(metadata: &[(String, Vec<u8>)]) -> Vec<u8> {
    let mut out = Vec::new();
    for (key, value) in metadata {
        let length = key.len() + 1 + value.len();
        push_u32(&mut out, length as u32);
        out.extend_from_slice(key.as_bytes());
        out.push(0);
        out.extend_from_slice(value);
        while out.len() % 4 != 0 {
            out.push(0);
        }
    }
    out
}

impl Ktx2Image {
    /// Serialises the image as a KTX 2.0 file; fails for an unsupported `vk_format`.
    pub fn encode(&self) -> Result<Vec<u8>, String> {
        channels(self.vk_format).ok_or_else(|| format!("VkFormat {} is not supported", self.vk_format))?;
        let level_count = self.levels.len();
        let dfd = data_format_descriptor(self.vk_format);
        let kvd = key_value_data(&self.metadata);
        let index_end = 80 + 24 * level_count;
        let dfd_offset = index_end;
        let kvd_offset = dfd_offset + dfd.len();
        let mut data_start = kvd_offset + kvd.len();
        let alignment = 8; // lcm(texel size, 4) for 4- and 8-byte texels
        data_start = data_start.div_ceil(alignment) * alignment;

        // Level data is stored smallest level first (KTX 2.0 §3.9).
        let mut offsets = vec![0u64; level_count];
        let mut cursor = data_start;
        for level in (0..level_count).rev() {
            cursor = cursor.div_ceil(alignment) * alignment;
            offsets[level] = cursor as u64;
            cursor += self.levels[level].len();
        }
        let mut out = Vec::with_capacity(cursor);
        out.extend_from_slice(&IDENTIFIER);
        // typeSize 2: the formats are 16-bit floats (KTX 2.0 §3.2, the unit of endian conversion).
        for v in [self.vk_format, 2, self.width, self.height, 0, 0, self.faces, level_count as u32, 0] {
            push_u32(&mut out, v);
        }
        push_u32(&mut out, dfd_offset as u32);
        push_u32(&mut out, dfd.len() as u32);
        push_u32(&mut out, if kvd.is_empty() { 0 } else { kvd_offset as u32 });
        push_u32(&mut out, kvd.len() as u32);
        push_u64(&mut out, 0);
        push_u64(&mut out, 0);
        for (level, data) in self.levels.iter().enumerate() {
            push_u64(&mut out, offsets[level]);
            push_u64(&mut out, data.len() as u64);
            push_u64(&mut out, data.len() as u64);
        }
        out.extend(dfd);
        out.extend(kvd);
        for level in (0..level_count).rev() {
            out.resize(offsets[level] as usize, 0);
            out.extend_from_slice(&self.levels[level]);
        }
        Ok(out)
    }

    /// Parses a KTX 2.0 file in a supported format without supercompression (what `encode` writes).
    pub fn decode(bytes: &[u8]) -> Result<Self, String> {
        if bytes.len() < 80 || bytes[..12] != IDENTIFIER {
            return Err("not a KTX 2.0 file".into());
        }
        let u32_at = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().expect("4 bytes"));
        let u64_at = |at: usize| u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"));
        let vk_format = u32_at(12);
        channels(vk_format).ok_or_else(|| format!("VkFormat {vk_format} is not supported"))?;
        let (width, height, faces, level_count) = (u32_at(20), u32_at(24), u32_at(36), u32_at(40) as usize);
        if u32_at(44) != 0 {
            return Err("supercompressed KTX2 files are not supported".into());
        }
        if level_count == 0 || level_count > 16 || !(faces == 1 || faces == 6) {
            return Err("unexpected level or face count".into());
        }
        if bytes.len() < 80 + 24 * level_count {
            return Err("truncated level index".into());
        }
        let mut levels = Vec::with_capacity(level_count);
        for level in 0..level_count {
            let at = 80 + 24 * level;
            let (offset, length) = (u64_at(at) as usize, u64_at(at + 8) as usize);
            let data = bytes
                .get(offset..offset.checked_add(length).ok_or("level range overflows")?)
                .ok_or_else(|| format!("level {level} lies outside the file"))?;
            levels.push(data.to_vec());
        }
        let (kvd_offset, kvd_length) = (u32_at(56) as usize, u32_at(60) as usize);
        let mut metadata = Vec::new();
        if kvd_length > 0 {
            let kvd = bytes.get(kvd_offset..kvd_offset + kvd_length).ok_or("key/value data lies outside the file")?;
            let mut at = 0;
            while at + 4 <= kvd.len() {
                let length = u32::from_le_bytes(kvd[at..at + 4].try_into().expect("4 bytes")) as usize;
                let pair = kvd.get(at + 4..at + 4 + length).ok_or("truncated key/value pair")?;
                let nul = pair.iter().position(|&b| b == 0).ok_or("key without terminator")?;
                metadata.push((String::from_utf8_lossy(&pair[..nul]).into_owned(), pair[nul + 1..].to_vec()));
                at = (at + 4 + length).div_ceil(4) * 4;
            }
        }
        Ok(Self { vk_format, width, height, faces, levels, metadata })
    }

    /// The value stored under `key` in the key/value data, if any.
    pub fn metadata(&self, key: &str) -> Option<&[u8]> {
        self.metadata.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_slice())
    }
}

/// FNV-1a, 64-bit: a stable hash for cache keys and payload checksums (not for security).
pub fn fnv1a(bytes: impl IntoIterator<Item = u8>, seed: u64) -> u64 {
    bytes.into_iter().fold(seed ^ 0xcbf2_9ce4_8422_2325, |h, b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_cube_with_mips_and_metadata() {
        let image = Ktx2Image {
            vk_format: VK_FORMAT_R16G16B16A16_SFLOAT,
            width: 4,
            height: 4,
            faces: 6,
            levels: (0..3).map(|l| ((0..6 * 8 * (16 >> (2 * l))).map(|i| (i * 7 + l) as u8)).collect()).collect(),
            metadata: vec![("KTXwriter".into(), b"glint".to_vec()), ("glint.checksum".into(), b"1234".to_vec())],
        };
        let bytes = image.encode().unwrap();
        assert_eq!(&bytes[..12], &IDENTIFIER);
        let back = Ktx2Image::decode(&bytes).unwrap();
        assert_eq!(back, image);
        assert_eq!(back.metadata("glint.checksum"), Some(&b"1234"[..]));
        // Smallest level first in the file.
        let offset = |level: usize| u64::from_le_bytes(bytes[80 + 24 * level..88 + 24 * level].try_into().unwrap());
        assert!(offset(2) < offset(1) && offset(1) < offset(0));
        assert!(Ktx2Image::decode(&bytes[..100]).is_err());
        assert!(Ktx2Image::decode(b"garbage").is_err());
    }
}

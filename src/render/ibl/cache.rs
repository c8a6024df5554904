//! The IBL bake cache: each baked image as a KTX 2.0 file named by a hash of the environment's
//! texels and every bake parameter, with a checksum of its payload in the key/value data. A
//! missing, unreadable, stale or corrupt entry is rebaked and rewritten, never trusted.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ash::vk;

use crate::gpu::upload::{read_back_subresource, Uploader};
use crate::gpu::{Access, Device, Image, ImageDesc, Result};
use crate::scene::environment::EnvironmentImage;
use crate::scene::ktx2::{fnv1a, Ktx2Image, VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R16G16_SFLOAT};
use crate::shader_interface as si;

/// Bumped whenever a bake shader or its parameters change meaning.
const BAKE_VERSION: u32 = 4;
const CHECKSUM_KEY: &str = "glint.checksum";

/// The cache key of an environment's baked set.
pub fn key(image: &EnvironmentImage) -> u64 {
    let parameters = [
        BAKE_VERSION,
        si::ENVIRONMENT_CUBE_SIZE,
        si::IRRADIANCE_SIZE,
        si::IRRADIANCE_SOURCE_SIZE,
        si::PREFILTER_SIZE,
        si::PREFILTER_SAMPLES,
        si::PREFILTER_QUADRATURE_ROUGHNESS.to_bits(),
        si::BRDF_LUT_SIZE,
        si::BRDF_LUT_SAMPLES,
        si::SHEEN_PREFILTER_SIZE,
        si::SHEEN_SOURCE_SIZE,
        si::MIN_SHEEN_ROUGHNESS.to_bits(),
        image.width,
        image.height,
    ];
    let texels = image.pixels.iter().flat_map(|p| p.iter().flat_map(|c| c.to_le_bytes()));
    fnv1a(parameters.iter().flat_map(|p| p.to_le_bytes()).chain(texels), 0)
}

fn checksum(levels: &[Vec<u8>]) -> String {
    format!("{:016x}", fnv1a(levels.iter().flatten().copied(), 1))
}

pub fn path(dir: &Path, key: u64, name: &str) -> PathBuf {
    dir.join(format!("{key:016x}-{name}.ktx2"))
}

/// Reads an image back level by level (faces concatenated) and writes it as KTX2.
pub fn store(device: &Arc<Device>, image: &Image, current: Access, file: &Path) -> Result<()> {
    let faces = image.desc.layers();
    let mut levels = Vec::new();
    for level in 0..image.desc.mip_levels {
        let mut data = Vec::new();
        for face in 0..faces {
            data.extend(read_back_subresource(device, image, face, level, current)?);
        }
        levels.push(data);
    }
    let vk_format = match image.desc.format {
        vk::Format::R16G16_SFLOAT => VK_FORMAT_R16G16_SFLOAT,
        _ => VK_FORMAT_R16G16B16A16_SFLOAT,
    };
    let ktx = Ktx2Image {
        vk_format,
        width: image.extent().width,
        height: image.extent().height,
        faces,
        metadata: vec![
            ("KTXwriter".into(), b"glint\0".to_vec()),
            (CHECKSUM_KEY.into(), checksum(&levels).into_bytes()),
        ],
        levels,
    };
    // Batch workers may write the same entry at once; `write_atomically` keeps each whole.
    let write = || crate::cache_file::write_atomically(file, &[&ktx.encode().map_err(std::io::Error::other)?]);
    if let Err(e) = write() {
        log::warn!("cannot write the IBL cache entry '{}': {e}", file.display());
    }
    Ok(())
}

/// An image rebuilt from a cache entry, or `None` (with a logged reason) if the entry is
/// missing, unreadable, of the wrong shape or fails its checksum.
pub fn load(
    device: &Arc<Device>,
    file: &Path,
    expected: ImageDesc,
    final_access: Access,
    name: &str,
) -> Result<Option<Image>> {
    let Ok(bytes) = std::fs::read(file) else { return Ok(None) };
    Ok(match from_ktx2(device, &bytes, expected, final_access, name)? {
        Ok(image) => Some(image),
        Err(reason) => {
            log::warn!("IBL cache entry '{}' {reason}; rebaking", file.display());
            None
        }
    })
}

/// An image of shape `expected` uploaded from KTX2 bytes that `store` wrote, or why not (the
/// bytes are unreadable, of another shape, or fail their checksum).
pub fn from_ktx2(
    device: &Arc<Device>,
    bytes: &[u8],
    expected: ImageDesc,
    final_access: Access,
    name: &str,
) -> Result<std::result::Result<Image, String>> {
    let ktx = match Ktx2Image::decode(bytes) {
        Ok(ktx) => ktx,
        Err(e) => return Ok(Err(format!("is unreadable ({e})"))),
    };
    let faces = if expected.cube { 6 } else { 1 };
    let shape_ok = ktx.vk_format == expected.format.as_raw() as u32
        && ktx.width == expected.extent.width
        && ktx.height == expected.extent.height
        && ktx.faces == faces
        && ktx.levels.len() as u32 == expected.mip_levels;
    let checksum_ok = ktx.metadata(CHECKSUM_KEY) == Some(checksum(&ktx.levels).as_bytes());
    if !shape_ok || !checksum_ok {
        return Ok(Err("is stale or corrupt".into()));
    }
    let image = Image::new(device, expected, name)?;
    let mut uploader = Uploader::new(device);
    uploader.image_levels(&image, &ktx.levels, final_access, name)?;
    uploader.finish()?;
    Ok(Ok(image))
}

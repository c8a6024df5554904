//! `Environment`: the baked IBL set (irradiance cube, prefiltered specular cube, one BRDF LUT
//! per variant) as one value, bound by the forward pass in set 0.

use std::sync::Arc;

use ash::vk;

use std::path::Path;

use super::ibl::{brdf_lut, cache, cubemap, irradiance, prefilter};
use crate::gpu::upload::Uploader;
use crate::gpu::{Access, Device, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::scene::environment::EnvironmentImage;
use crate::settings::BrdfVariant;
use crate::shader_interface as si;

/// A baked image-based lighting set (Karis 2013, "Real Shading in Unreal Engine 4"): what
/// `Renderer::bake_environment` makes from a panorama and `Renderer::set_environment` lights
/// frames with. Shared between renderers of one device through an `Arc`.
pub struct Environment {
    /// Cosine-convolved radiance (diffuse irradiance / π) per direction, a small cube.
    pub irradiance: Image,
    /// Radiance prefiltered with the GGX lobe, one roughness per mip level (perceptual roughness
    /// = level / (levels − 1)).
    pub prefiltered: Image,
    luts: [Image; 2],
    /// KHR_materials_sheen: radiance prefiltered with the Charlie lobe (sheen roughness =
    /// level / (levels − 1)).
    pub sheen: Image,
    pub(crate) cube_sampler: Sampler,
    pub(crate) lut_sampler: Sampler,
    /// Whether this is a real environment (false: the black placeholder bound without IBL).
    pub enabled: bool,
}

impl Environment {
    /// Bakes the full set from an equirect panorama (compute only; waits for the GPU).
    pub fn bake(device: &Arc<Device>, image: &EnvironmentImage) -> Result<Self> {
        Self::bake_with_progress(device, image, &mut |_, _| {})
    }

    /// `bake`, calling `progress(stage, milliseconds)` after each of its four stages.
    pub fn bake_with_progress(
        device: &Arc<Device>,
        image: &EnvironmentImage,
        progress: &mut dyn FnMut(&str, f64),
    ) -> Result<Self> {
        let mut clock = std::time::Instant::now();
        let mut stage = |name: &str| {
            let ms = clock.elapsed().as_secs_f64() * 1e3;
            log::info!("IBL bake: {name} {ms:.1} ms");
            progress(name, ms);
            clock = std::time::Instant::now();
        };
        let cube = cubemap::bake_environment_cube(device, image, si::ENVIRONMENT_CUBE_SIZE, Access::COMPUTE_SAMPLED)?;
        stage("cube");
        let irradiance = irradiance::bake_irradiance(device, &cube, Access::FRAGMENT_SAMPLED)?;
        stage("irradiance");
        let prefiltered = prefilter::bake_prefiltered(device, &cube, Access::FRAGMENT_SAMPLED)?;
        stage("prefilter");
        let luts = shipped_luts(device)?;
        stage("BRDF LUTs");
        let sheen = prefilter::bake_sheen(device, &cube, Access::FRAGMENT_SAMPLED)?;
        stage("sheen");
        let (cube_sampler, lut_sampler) = Self::samplers(device)?;
        Ok(Self { irradiance, prefiltered, luts, sheen, cube_sampler, lut_sampler, enabled: true })
    }

    /// The baked set from `cache_dir` when a valid entry exists, else baked (and stored there).
    /// Returns whether it came from the cache.
    pub fn load_or_bake(
        device: &Arc<Device>,
        image: &EnvironmentImage,
        cache_dir: Option<&Path>,
    ) -> Result<(Self, bool)> {
        let Some(dir) = cache_dir else { return Ok((Self::bake(device, image)?, false)) };
        let key = cache::key(image);
        let usage =
            vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST | vk::ImageUsageFlags::TRANSFER_SRC;
        let cube = |size: u32| ImageDesc::cube(size, cubemap::CUBE_FORMAT).usage(usage);
        // The BRDF LUTs depend on no environment: the build ships them (`brdf_lut`).
        let entries = [
            ("irradiance", cube(si::IRRADIANCE_SIZE)),
            ("prefiltered", cube(si::PREFILTER_SIZE).full_mips()),
            ("sheen", cube(si::SHEEN_PREFILTER_SIZE).full_mips()),
        ];
        let mut loaded = Vec::new();
        for (name, desc) in entries {
            match cache::load(device, &cache::path(dir, key, name), desc, Access::FRAGMENT_SAMPLED, name)? {
                Some(image) => loaded.push(image),
                None => break,
            }
        }
        if loaded.len() == entries.len() {
            let mut it = loaded.into_iter();
            let mut next = || it.next().expect("one image per entry");
            let (irradiance, prefiltered, sheen) = (next(), next(), next());
            let luts = shipped_luts(device)?;
            let (cube_sampler, lut_sampler) = Self::samplers(device)?;
            log::info!("IBL set loaded from the cache ({key:016x})");
            let environment = Self { irradiance, prefiltered, luts, sheen, cube_sampler, lut_sampler, enabled: true };
            return Ok((environment, true));
        }
        let environment = Self::bake(device, image)?;
        store_images(device, &environment.baked_images(), &|name| cache::path(dir, key, name))?;
        Ok((environment, false))
    }

    /// The images baked from the environment, by their file names (the BRDF LUTs are not).
    fn baked_images(&self) -> Vec<(&'static str, &Image)> {
        vec![("irradiance", &self.irradiance), ("prefiltered", &self.prefiltered), ("sheen", &self.sheen)]
    }

    /// Writes the baked images as KTX2 files at `path(name)` (irradiance, prefiltered,
    /// lut-khronos, lut-seed, sheen).
    pub fn store(&self, device: &Arc<Device>, path: &dyn Fn(&str) -> std::path::PathBuf) -> Result<()> {
        let mut images = self.baked_images();
        images.extend([("lut-khronos", &self.luts[0]), ("lut-seed", &self.luts[1])]);
        store_images(device, &images, path)
    }

    /// Black 1×1 cubes and a zero LUT: what set 0 binds when the frame has no IBL.
    pub fn placeholder(device: &Arc<Device>) -> Result<Self> {
        let black_cube = |name: &str, uploader: &mut Uploader| -> Result<Image> {
            let image = Image::new(
                device,
                ImageDesc::cube(1, cubemap::CUBE_FORMAT)
                    .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST),
                name,
            )?;
            // All six faces in one copy: 6 texels of zeros.
            uploader.image(&image, &[0u8; 6 * 8], Access::FRAGMENT_SAMPLED, name)?;
            Ok(image)
        };
        let mut uploader = Uploader::new(device);
        let irradiance = black_cube("no irradiance", &mut uploader)?;
        let prefiltered = black_cube("no prefiltered", &mut uploader)?;
        let lut = |name: &str, uploader: &mut Uploader| -> Result<Image> {
            let image = Image::new(
                device,
                ImageDesc::d2(1, 1, brdf_lut::FORMAT)
                    .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST),
                name,
            )?;
            uploader.image(&image, &[0u8; 4], Access::FRAGMENT_SAMPLED, name)?;
            Ok(image)
        };
        let luts = [lut("no LUT", &mut uploader)?, lut("no LUT", &mut uploader)?];
        let sheen = black_cube("no sheen", &mut uploader)?;
        uploader.finish()?;
        let (cube_sampler, lut_sampler) = Self::samplers(device)?;
        Ok(Self { irradiance, prefiltered, luts, sheen, cube_sampler, lut_sampler, enabled: false })
    }

    /// (cube sampler, LUT sampler).
    fn samplers(device: &Arc<Device>) -> Result<(Sampler, Sampler)> {
        let lut = Sampler::new(device, SamplerDesc::linear_clamp(), "BRDF LUT sampler")?;
        Ok((irradiance::cube_sampler(device)?, lut))
    }

    /// The split-sum BRDF look-up table (scale, bias of F0 by NdotV × roughness) for `variant`.
    pub fn lut(&self, variant: BrdfVariant) -> &Image {
        match variant {
            BrdfVariant::Khronos => &self.luts[0],
            BrdfVariant::Seed => &self.luts[1],
        }
    }
}

/// Both variants' split-sum LUTs, from the tables the build ships (`brdf_lut`).
fn shipped_luts(device: &Arc<Device>) -> Result<[Image; 2]> {
    Ok([
        brdf_lut::shipped_or_bake(device, BrdfVariant::Khronos)?,
        brdf_lut::shipped_or_bake(device, BrdfVariant::Seed)?,
    ])
}

/// Writes each image as a KTX2 file at `path(name)`.
fn store_images(
    device: &Arc<Device>,
    images: &[(&str, &Image)],
    path: &dyn Fn(&str) -> std::path::PathBuf,
) -> Result<()> {
    images.iter().try_for_each(|(name, image)| cache::store(device, image, Access::FRAGMENT_SAMPLED, &path(name)))
}

//! `Environment`: the baked IBL set (irradiance cube, prefiltered specular cube, one BRDF LUT
//! per variant) as one value, bound by the forward pass in set 0.

use std::sync::Arc;

use ash::vk;

use super::ibl::{brdf_lut, cubemap, irradiance, prefilter};
use crate::gpu::upload::Uploader;
use crate::gpu::{Access, Device, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::scene::environment::EnvironmentImage;
use crate::settings::BrdfVariant;
use crate::shader_interface as si;

pub struct Environment {
    pub irradiance: Image,
    pub prefiltered: Image,
    luts: [Image; 2],
    pub(crate) cube_sampler: Sampler,
    pub(crate) lut_sampler: Sampler,
    /// Whether this is a real environment (false: the black placeholder bound without IBL).
    pub enabled: bool,
}

impl Environment {
    /// Bakes the full set from an equirect panorama (compute only; waits for the GPU).
    pub fn bake(device: &Arc<Device>, image: &EnvironmentImage) -> Result<Self> {
        let mut clock = std::time::Instant::now();
        let mut stage = |name: &str| {
            log::info!("IBL bake: {name} {:.1} ms", clock.elapsed().as_secs_f64() * 1e3);
            clock = std::time::Instant::now();
        };
        let cube = cubemap::bake_environment_cube(device, image, si::ENVIRONMENT_CUBE_SIZE, Access::COMPUTE_SAMPLED)?;
        stage("cube");
        let irradiance = irradiance::bake_irradiance(device, &cube, Access::FRAGMENT_SAMPLED)?;
        stage("irradiance");
        let prefiltered = prefilter::bake_prefiltered(device, &cube, Access::FRAGMENT_SAMPLED)?;
        stage("prefilter");
        let luts = [brdf_lut::bake(device, BrdfVariant::Khronos)?, brdf_lut::bake(device, BrdfVariant::Seed)?];
        stage("BRDF LUTs");
        let (cube_sampler, lut_sampler) = Self::samplers(device)?;
        Ok(Self { irradiance, prefiltered, luts, cube_sampler, lut_sampler, enabled: true })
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
        uploader.finish()?;
        let (cube_sampler, lut_sampler) = Self::samplers(device)?;
        Ok(Self { irradiance, prefiltered, luts, cube_sampler, lut_sampler, enabled: false })
    }

    /// (cube sampler, LUT sampler).
    fn samplers(device: &Arc<Device>) -> Result<(Sampler, Sampler)> {
        let lut = SamplerDesc {
            mag_filter: vk::Filter::LINEAR,
            min_filter: vk::Filter::LINEAR,
            ..SamplerDesc::nearest_clamp()
        };
        Ok((irradiance::cube_sampler(device)?, Sampler::new(device, lut, "BRDF LUT sampler")?))
    }

    pub fn lut(&self, variant: BrdfVariant) -> &Image {
        match variant {
            BrdfVariant::Khronos => &self.luts[0],
            BrdfVariant::Seed => &self.luts[1],
        }
    }
}

//! The diffuse irradiance cube (`shaders/ibl/irradiance.comp`): IRRADIANCE_SIZE² faces of
//! E(n)/π, baked from the environment cube by quadrature over every texel of one of its mip
//! levels (its quadrature table).

use std::sync::Arc;

use ash::vk;

use super::bake_pass::{bake_pool, BakeConstants, BakePass};
use super::cubemap::CUBE_FORMAT;
use super::quadrature_table::QuadratureTable;
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::command::submit_and_wait;
use crate::gpu::image::ImageView;
use crate::gpu::{Device, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::render::shaders;
use crate::shader_interface as si;

/// Trilinear, clamped: how every bake reads the environment cube.
pub fn cube_sampler(device: &Arc<Device>) -> Result<Sampler> {
    Sampler::new(device, SamplerDesc::trilinear_clamp(), "environment cube sampler")
}

/// Solid angle of one level-0 texel of a cube with `size`² faces (the mean, 4π / 6size²).
pub fn texel_solid_angle(size: u32) -> f32 {
    4.0 * std::f32::consts::PI / (6.0 * (size * size) as f32)
}

pub fn bake_irradiance(device: &Arc<Device>, environment: &Image, final_access: Access) -> Result<Image> {
    let size = si::IRRADIANCE_SIZE;
    let irradiance = Image::new(
        device,
        ImageDesc::cube(size, CUBE_FORMAT)
            .usage(vk::ImageUsageFlags::STORAGE | vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_SRC),
        "irradiance cube",
    )?;
    let target =
        ImageView::new(device, &irradiance, CUBE_FORMAT, (0, 1), vk::ImageUsageFlags::STORAGE, "irradiance storage")?;
    let table = QuadratureTable::new(device, si::IRRADIANCE_SOURCE_SIZE)?;
    let pass = BakePass::new(device, shaders::IRRADIANCE_COMP, &[])?;
    let sampler = cube_sampler(device)?;
    let pool = bake_pool(device, 2)?;
    let constants = BakeConstants {
        source_texel_solid_angle: texel_solid_angle(environment.extent().width),
        roughness: 1.0,
        samples: 6 * si::IRRADIANCE_SOURCE_SIZE * si::IRRADIANCE_SOURCE_SIZE,
        _pad: 0,
    };
    submit_and_wait(device, "irradiance bake", |cmd| {
        table.record(device, cmd, &pool, environment, &sampler)?;
        image_barriers(device, cmd, &[ImageBarrier::new(&irradiance, Access::UNDEFINED, Access::COMPUTE_WRITE)]);
        let groups = [size.div_ceil(si::COMPUTE_TILE), size.div_ceil(si::COMPUTE_TILE), 6];
        pass.record(cmd, &pool, table.io(&target), constants, groups)?;
        image_barriers(device, cmd, &[ImageBarrier::new(&irradiance, Access::COMPUTE_WRITE, final_access)]);
        Ok(())
    })?;
    Ok(irradiance)
}

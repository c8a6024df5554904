//! Equirect panorama → environment cube (R16G16B16A16_SFLOAT, full mip chain), compute only:
//! `equirect_to_cube.comp` fills level 0 with bilinear lookups, `cube_downsample.comp` builds
//! each further level as the per-face 2×2 average of the one above.

use std::sync::Arc;

use ash::vk;

use super::bake_pass::{bake_pool, BakeConstants, BakeIo, BakePass, BakeSource};
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::command::submit_and_wait;
use crate::gpu::image::ImageView;
use crate::gpu::upload::Uploader;
use crate::gpu::{Device, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::render::shaders;
use crate::scene::environment::EnvironmentImage;
use crate::shader_interface as si;

pub const CUBE_FORMAT: vk::Format = vk::Format::R16G16B16A16_SFLOAT;

/// The environment as a cube of `size`² faces with mips; every level ends in `final_access`.
pub fn bake_environment_cube(
    device: &Arc<Device>,
    env: &EnvironmentImage,
    size: u32,
    final_access: Access,
) -> Result<Image> {
    let equirect = Image::new(
        device,
        ImageDesc::d2(env.width, env.height, vk::Format::R32G32B32A32_SFLOAT)
            .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST),
        "environment equirect",
    )?;
    let texels: Vec<[f32; 4]> = env.pixels.iter().map(|p| [p[0], p[1], p[2], 1.0]).collect();
    let mut uploader = Uploader::new(device);
    uploader.image(&equirect, bytemuck::cast_slice(&texels), Access::COMPUTE_SAMPLED, "environment equirect")?;
    uploader.finish()?;
    // Longitude wraps, latitude clamps at the poles.
    let equirect_sampler = SamplerDesc { address_u: vk::SamplerAddressMode::REPEAT, ..SamplerDesc::linear_clamp() };
    let equirect_sampler = Sampler::new(device, equirect_sampler, "equirect sampler")?;
    let fetch_sampler = Sampler::new(device, SamplerDesc::nearest_clamp(), "cube texel sampler")?;

    let cube = Image::new(
        device,
        ImageDesc::cube(size, CUBE_FORMAT)
            .usage(vk::ImageUsageFlags::STORAGE | vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_SRC)
            .full_mips(),
        "environment cube",
    )?;
    let levels = cube.desc.mip_levels;
    let mut views = Vec::new();
    for level in 0..levels {
        let usage = vk::ImageUsageFlags::STORAGE | vk::ImageUsageFlags::SAMPLED;
        views.push(ImageView::new(device, &cube, CUBE_FORMAT, (level, 1), usage, "environment cube level")?);
    }
    let source = ImageView::new(
        device,
        &equirect,
        vk::Format::R32G32B32A32_SFLOAT,
        (0, 1),
        vk::ImageUsageFlags::SAMPLED,
        "equirect view",
    )?;
    let to_cube = BakePass::new(device, shaders::EQUIRECT_TO_CUBE_COMP, &[])?;
    let downsample = BakePass::new(device, shaders::CUBE_DOWNSAMPLE_COMP, &[])?;
    let pool = bake_pool(device, levels)?;
    let groups = |edge: u32| [edge.div_ceil(si::COMPUTE_TILE), edge.div_ceil(si::COMPUTE_TILE), 6];
    submit_and_wait(device, "environment cube bake", |cmd| {
        image_barriers(device, cmd, &[ImageBarrier::new(&cube, Access::UNDEFINED, Access::COMPUTE_WRITE)]);
        let io = BakeIo { source: BakeSource::View(&source), sampler: &equirect_sampler, destination: &views[0] };
        to_cube.record(cmd, &pool, io, BakeConstants::default(), groups(size))?;
        for level in 1..levels {
            let previous = ImageBarrier::new(&cube, Access::COMPUTE_WRITE, Access::COMPUTE_SAMPLED).mips(level - 1, 1);
            image_barriers(device, cmd, &[previous]);
            let edge = (size >> level).max(1);
            let io = BakeIo {
                source: BakeSource::View(&views[level as usize - 1]),
                sampler: &fetch_sampler,
                destination: &views[level as usize],
            };
            downsample.record(cmd, &pool, io, BakeConstants::default(), groups(edge))?;
        }
        let last = ImageBarrier::new(&cube, Access::COMPUTE_WRITE, Access::COMPUTE_SAMPLED).mips(levels - 1, 1);
        image_barriers(device, cmd, &[last]);
        image_barriers(device, cmd, &[ImageBarrier::new(&cube, Access::COMPUTE_SAMPLED, final_access)]);
        Ok(())
    })?;
    Ok(cube)
}

//! The GGX-prefiltered specular cube (`shaders/ibl/prefilter.comp`): PREFILTER_SIZE² faces,
//! one mip per roughness step, roughness = level / (levels − 1). Smooth levels are importance
//! sampled (`prefilter.comp`); levels from PREFILTER_QUADRATURE_ROUGHNESS up by quadrature
//! over the environment's quadrature table (`prefilter_quadrature.comp`).

use std::sync::Arc;

use ash::vk;

use super::bake_pass::{bake_pool, BakeConstants, BakeIo, BakePass, BakeSource};
use super::cubemap::CUBE_FORMAT;
use super::irradiance::{cube_sampler, texel_solid_angle};
use super::quadrature_table::QuadratureTable;
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::command::submit_and_wait;
use crate::gpu::image::ImageView;
use crate::gpu::{Device, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::render::shaders;
use crate::shader_interface as si;

pub fn bake_prefiltered(device: &Arc<Device>, environment: &Image, final_access: Access) -> Result<Image> {
    bake(device, environment, final_access, Lobe::Ggx)
}

/// KHR_materials_sheen's cube: SHEEN_PREFILTER_SIZE² faces, every level by quadrature over the
/// Charlie distribution at sheen roughness level / (levels − 1).
pub fn bake_sheen(device: &Arc<Device>, environment: &Image, final_access: Access) -> Result<Image> {
    bake(device, environment, final_access, Lobe::Charlie)
}

/// Which distribution a cube is prefiltered with.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Lobe {
    Ggx,
    Charlie,
}

fn bake(device: &Arc<Device>, environment: &Image, final_access: Access, lobe: Lobe) -> Result<Image> {
    let size = if lobe == Lobe::Charlie { si::SHEEN_PREFILTER_SIZE } else { si::PREFILTER_SIZE };
    let prefiltered = Image::new(
        device,
        ImageDesc::cube(size, CUBE_FORMAT)
            .usage(vk::ImageUsageFlags::STORAGE | vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_SRC)
            .full_mips(),
        "prefiltered cube",
    )?;
    let levels = prefiltered.desc.mip_levels;
    let mut views = Vec::new();
    for level in 0..levels {
        views.push(ImageView::new(
            device,
            &prefiltered,
            CUBE_FORMAT,
            (level, 1),
            vk::ImageUsageFlags::STORAGE,
            "prefiltered level",
        )?);
    }
    let charlie = (si::SPEC_PREFILTER_CHARLIE, (lobe == Lobe::Charlie) as u32);
    let sampled = if lobe == Lobe::Charlie { None } else { Some(BakePass::new(device, shaders::PREFILTER_COMP, &[])?) };
    let quadrature = BakePass::new(device, shaders::PREFILTER_QUADRATURE_COMP, &[charlie])?;
    let source_size = if lobe == Lobe::Charlie { si::SHEEN_SOURCE_SIZE } else { si::IRRADIANCE_SOURCE_SIZE };
    let table = QuadratureTable::new(device, source_size)?;
    let sampler = cube_sampler(device)?;
    // The sampled levels read the source level nearest each sample's footprint: a sample's
    // level depends on its pdf alone, the same for every texel, so blending two levels
    // (trilinear) only blurred every texel alike at twice the texel reads. Against the f64
    // quadrature the error stayed where it was (lightroom, roughness 0.125: RMS 4.9 → 4.3 %).
    let nearest_level = Sampler::new(device, SamplerDesc::nearest_level_clamp(), "environment cube, nearest level")?;
    let pool = bake_pool(device, levels + 1)?;
    submit_and_wait(device, "prefilter bake", |cmd| {
        table.record(device, cmd, &pool, environment, &sampler)?;
        image_barriers(device, cmd, &[ImageBarrier::new(&prefiltered, Access::UNDEFINED, Access::COMPUTE_WRITE)]);
        for level in 0..levels {
            let edge = (size >> level).max(1);
            let roughness = level as f32 / (levels - 1).max(1) as f32;
            let constants = BakeConstants {
                source_texel_solid_angle: texel_solid_angle(environment.extent().width),
                roughness,
                // Each level has a quarter of the texels of the one above, so quadrupling its
                // samples keeps the cost per level constant while rough (wide) lobes get the
                // samples they need.
                samples: (si::PREFILTER_SAMPLES << (2 * level.saturating_sub(1))).min(1024),
                _pad: 0,
            };
            let groups = [edge.div_ceil(si::COMPUTE_TILE), edge.div_ceil(si::COMPUTE_TILE), 6];
            let destination = &views[level as usize];
            match &sampled {
                Some(sampled) if roughness < si::PREFILTER_QUADRATURE_ROUGHNESS => {
                    let io = BakeIo { source: BakeSource::Image(environment), sampler: &nearest_level, destination };
                    sampled.record(cmd, &pool, io, constants, groups)?;
                }
                _ => quadrature.record(cmd, &pool, table.io(destination), constants, groups)?,
            }
        }
        image_barriers(device, cmd, &[ImageBarrier::new(&prefiltered, Access::COMPUTE_WRITE, final_access)]);
        Ok(())
    })?;
    Ok(prefiltered)
}

//! The split-sum BRDF LUT bake (`shaders/ibl/brdf_lut.comp`): R16G16_SFLOAT (A, B) over
//! N·V × roughness texel centres, one LUT per BRDF variant, integrating that variant's own
//! visibility term from brdf.glsl.
//!
//! The tables depend on no environment, so this build ships them (`assets/luts/`, KTX2 as
//! `glint bake` writes them) and an environment's bake uploads them instead of running the
//! shader, 76 ms of a ~620 ms bake on lavapipe. `tests/brdf_lut.rs` holds the shipped tables
//! to the f64 oracle and to this build's bake, and writes the baked ones to copy over when
//! the shader or its constants change.

use std::sync::Arc;

use ash::vk;

use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::command::submit_and_wait;
use crate::gpu::descriptors::{write_descriptors, DescriptorPool, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::image::ImageView;
use crate::gpu::pipeline::{Pipeline, PipelineLayout};
use crate::gpu::upload::read_back_image;
use crate::gpu::{Device, Image, ImageDesc, Result};
use crate::render::shaders;
use crate::settings::BrdfVariant;
use crate::shader_interface as si;

pub const FORMAT: vk::Format = vk::Format::R16G16_SFLOAT;

/// The shipped table of `variant` (KTX2), as `glint bake` wrote it from `bake`.
pub fn shipped_ktx2(variant: BrdfVariant) -> &'static [u8] {
    match variant {
        BrdfVariant::Khronos => include_bytes!("../../../assets/luts/lut-khronos.ktx2"),
        BrdfVariant::Seed => include_bytes!("../../../assets/luts/lut-seed.ktx2"),
    }
}

/// The LUT for `variant` from the shipped table, or baked where that does not fit this build
/// (another size or format); the image ends in FRAGMENT_SAMPLED. Waits for the GPU.
pub fn shipped_or_bake(device: &Arc<Device>, variant: BrdfVariant) -> Result<Image> {
    let desc = ImageDesc::d2(si::BRDF_LUT_SIZE, si::BRDF_LUT_SIZE, FORMAT)
        .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST | vk::ImageUsageFlags::TRANSFER_SRC);
    let name = format!("BRDF LUT {variant:?}");
    match super::cache::from_ktx2(device, shipped_ktx2(variant), desc, Access::FRAGMENT_SAMPLED, &name)? {
        Ok(image) => Ok(image),
        Err(reason) => {
            log::warn!("the shipped {name} {reason}; baking it");
            bake(device, variant)
        }
    }
}

/// Bakes the LUT for `variant`; the image ends in FRAGMENT_SAMPLED. Waits for the GPU.
pub fn bake(device: &Arc<Device>, variant: BrdfVariant) -> Result<Image> {
    bake_lut(
        device,
        shaders::BRDF_LUT_COMP,
        &[(si::SPEC_BRDF_VARIANT, variant.shader_id())],
        si::BRDF_LUT_SIZE,
        &format!("BRDF LUT {variant:?}"),
    )
}

/// Runs a LUT compute shader (one invocation per texel, writing binding BINDING_LUT_OUTPUT)
/// into a new `size`² image of `FORMAT`, left in FRAGMENT_SAMPLED. Waits for the GPU.
pub fn bake_lut(
    device: &Arc<Device>,
    shader: crate::gpu::ShaderSource,
    specialization: &[(u32, u32)],
    size: u32,
    name: &str,
) -> Result<Image> {
    let image = Image::new(
        device,
        ImageDesc::d2(size, size, FORMAT)
            .usage(vk::ImageUsageFlags::STORAGE | vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_SRC),
        name,
    )?;
    let storage = ImageView::new(device, &image, FORMAT, (0, 1), vk::ImageUsageFlags::STORAGE, "BRDF LUT storage")?;
    let compute = vk::ShaderStageFlags::COMPUTE;
    let set_layout = DescriptorSetLayout::new(
        device,
        &[(si::BINDING_LUT_OUTPUT, vk::DescriptorType::STORAGE_IMAGE, compute)],
        "BRDF LUT set layout",
    )?;
    let layout = PipelineLayout::new(device, &[&set_layout], 0, vk::ShaderStageFlags::empty(), "BRDF LUT layout")?;
    let pipeline = Pipeline::compute(device, shader, specialization, &layout, name)?;
    let pool = DescriptorPool::new(device, 1, &[(vk::DescriptorType::STORAGE_IMAGE, 1)], "BRDF LUT descriptors")?;
    let set = pool.allocate(&set_layout, "BRDF LUT set")?;
    write_descriptors(device, set, &[DescriptorWrite::StorageView { binding: si::BINDING_LUT_OUTPUT, view: &storage }]);
    submit_and_wait(device, "BRDF LUT bake", |cmd| {
        image_barriers(device, cmd, &[ImageBarrier::new(&image, Access::UNDEFINED, Access::COMPUTE_WRITE)]);
        // SAFETY: cmd is recording; pipeline, set and image outlive the waited-for submission.
        unsafe {
            device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::COMPUTE, pipeline.raw());
            device.raw.cmd_bind_descriptor_sets(cmd, vk::PipelineBindPoint::COMPUTE, layout.raw(), 0, &[set], &[]);
            let groups = size.div_ceil(si::COMPUTE_TILE);
            device.raw.cmd_dispatch(cmd, groups, groups, 1);
        }
        image_barriers(device, cmd, &[ImageBarrier::new(&image, Access::COMPUTE_WRITE, Access::FRAGMENT_SAMPLED)]);
        Ok(())
    })?;
    Ok(image)
}

/// The LUT's (A, B) texels, row = roughness index, column = N·V index.
pub fn read_back(device: &Arc<Device>, lut: &Image) -> Result<Vec<[f32; 2]>> {
    let bytes = read_back_image(device, lut, Access::FRAGMENT_SAMPLED)?;
    Ok(bytes
        .chunks_exact(4)
        .map(|t| [half::f16::from_le_bytes([t[0], t[1]]).to_f32(), half::f16::from_le_bytes([t[2], t[3]]).to_f32()])
        .collect())
}

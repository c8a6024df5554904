//! Mip chains on the GPU with a compute downsampler (`shaders/include/mipgen.glsl`), one
//! dispatch per level. On lavapipe a chain of vkCmdBlitImage cost ~290 ms of DamagedHelmet's
//! ~390 ms upload; with this pass the upload measures ~190 ms. 16-bit textures (rare) still
//! use blits: rgba16 storage images need an optional device feature.

use std::sync::Arc;

use ash::vk;

use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::command::submit_and_wait;
use crate::gpu::descriptors::{write_descriptors, DescriptorPool, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::image::ImageView;
use crate::gpu::pipeline::{Pipeline, PipelineLayout};
use crate::gpu::{Device, Image, Result, Sampler, SamplerDesc};
use crate::render::shaders;
use crate::shader_interface as si;

pub struct MipGenerator {
    set_layout: DescriptorSetLayout,
    layout: PipelineLayout,
    srgb: Pipeline,
    unorm: Pipeline,
    /// R8 and R8G8 (textures packed to the channels read of them), where the device can store them.
    packed: Option<(Pipeline, Pipeline)>,
    sampler: Sampler,
    device: Arc<Device>,
}

impl MipGenerator {
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let compute = vk::ShaderStageFlags::COMPUTE;
        let set_layout = DescriptorSetLayout::new(
            device,
            &[
                (si::BINDING_MIP_SOURCE, vk::DescriptorType::COMBINED_IMAGE_SAMPLER, compute),
                (si::BINDING_MIP_DESTINATION, vk::DescriptorType::STORAGE_IMAGE, compute),
            ],
            "mipgen set layout",
        )?;
        let layout = PipelineLayout::new(device, &[&set_layout], 0, vk::ShaderStageFlags::empty(), "mipgen layout")?;
        let srgb = Pipeline::compute(
            device,
            shaders::MIPGEN_RGBA8_COMP,
            &[(si::SPEC_MIP_ENCODE_SRGB, 1)],
            &layout,
            "mipgen sRGB",
        )?;
        let unorm = Pipeline::compute(
            device,
            shaders::MIPGEN_RGBA8_COMP,
            &[(si::SPEC_MIP_ENCODE_SRGB, 0)],
            &layout,
            "mipgen UNORM",
        )?;
        let packed = if device.info.packed_storage {
            let r8 = Pipeline::compute(device, shaders::MIPGEN_R8_COMP, &[], &layout, "mipgen R8")?;
            let rg8 = Pipeline::compute(device, shaders::MIPGEN_RG8_COMP, &[], &layout, "mipgen R8G8")?;
            Some((r8, rg8))
        } else {
            None
        };
        let sampler = Sampler::new(device, SamplerDesc::linear_clamp(), "mipgen source sampler")?;
        Ok(Self { set_layout, layout, srgb, unorm, packed, sampler, device: device.clone() })
    }

    /// Formats this generator writes on `device` (the image needs STORAGE usage; an sRGB one is
    /// created `mutable_format`).
    pub fn supports(device: &Device, format: vk::Format) -> bool {
        match format {
            vk::Format::R8G8B8A8_SRGB | vk::Format::R8G8B8A8_UNORM => true,
            vk::Format::R8_UNORM | vk::Format::R8G8_UNORM => device.info.packed_storage,
            _ => false,
        }
    }

    /// Fills levels 1.. of `image` from level 0, which must be in COMPUTE_SAMPLED; leaves every
    /// level in `final_access`. Waits for its own submission (load-time work).
    pub fn generate(&self, image: &Image, final_access: Access) -> Result<()> {
        let device = &self.device;
        let levels = image.desc.mip_levels;
        let format = image.desc.format;
        let mut views = Vec::new();
        for level in 0..levels {
            let sampled =
                ImageView::new(device, image, format, (level, 1), vk::ImageUsageFlags::SAMPLED, "mip source view")?;
            // An sRGB image is written through its UNORM twin.
            let storage_format = if format == vk::Format::R8G8B8A8_SRGB { vk::Format::R8G8B8A8_UNORM } else { format };
            let storage = ImageView::new(
                device,
                image,
                storage_format,
                (level, 1),
                vk::ImageUsageFlags::STORAGE,
                "mip storage view",
            )?;
            views.push((sampled, storage));
        }
        let sets = levels.saturating_sub(1).max(1);
        let pool = DescriptorPool::new(
            device,
            sets,
            &[(vk::DescriptorType::COMBINED_IMAGE_SAMPLER, sets), (vk::DescriptorType::STORAGE_IMAGE, sets)],
            "mipgen descriptors",
        )?;
        let packed = || self.packed.as_ref().expect("`supports` admits packed formats only with their pipelines");
        let pipeline = match format {
            vk::Format::R8G8B8A8_SRGB => &self.srgb,
            vk::Format::R8_UNORM => &packed().0,
            vk::Format::R8G8_UNORM => &packed().1,
            _ => &self.unorm,
        };
        submit_and_wait(device, "mip generation", |cmd| {
            // SAFETY: cmd is recording; the pipeline, views and sets outlive the submission
            // (this function waits for it before they drop).
            unsafe { device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::COMPUTE, pipeline.raw()) };
            for level in 1..levels {
                let set = pool.allocate(&self.set_layout, "mipgen set")?;
                write_descriptors(
                    device,
                    set,
                    &[
                        DescriptorWrite::SampledView {
                            binding: si::BINDING_MIP_SOURCE,
                            view: &views[level as usize - 1].0,
                            sampler: &self.sampler,
                        },
                        DescriptorWrite::StorageView {
                            binding: si::BINDING_MIP_DESTINATION,
                            view: &views[level as usize].1,
                        },
                    ],
                );
                image_barriers(
                    device,
                    cmd,
                    &[ImageBarrier::new(image, Access::UNDEFINED, Access::COMPUTE_WRITE).mips(level, 1)],
                );
                let extent = image.extent();
                let (w, h) = ((extent.width >> level).max(1), (extent.height >> level).max(1));
                // SAFETY: as above; the destination level is in GENERAL, the source sampled.
                unsafe {
                    device.raw.cmd_bind_descriptor_sets(
                        cmd,
                        vk::PipelineBindPoint::COMPUTE,
                        self.layout.raw(),
                        0,
                        &[set],
                        &[],
                    );
                    device.raw.cmd_dispatch(cmd, w.div_ceil(si::COMPUTE_TILE), h.div_ceil(si::COMPUTE_TILE), 1);
                }
                image_barriers(
                    device,
                    cmd,
                    &[ImageBarrier::new(image, Access::COMPUTE_WRITE, Access::COMPUTE_SAMPLED).mips(level, 1)],
                );
            }
            image_barriers(device, cmd, &[ImageBarrier::new(image, Access::COMPUTE_SAMPLED, final_access)]);
            Ok(())
        })
    }
}

//! A compute bake pass with the layout every IBL bake shares: a sampled source at
//! BINDING_BAKE_SOURCE and a storage destination at BINDING_BAKE_DESTINATION.

use std::sync::Arc;

use ash::vk;

use crate::gpu::descriptors::{write_descriptors, DescriptorPool, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::image::ImageView;
use crate::gpu::pipeline::{Pipeline, PipelineLayout};
use crate::gpu::shader::ShaderSource;
use crate::gpu::{Device, Image, Result, Sampler};
use crate::shader_interface as si;

/// Push constants of every bake shader (`BakeConstants` in include/bake.glsl).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub struct BakeConstants {
    /// Solid angle of one texel of the source cube's level 0 (for mip-filtered sampling).
    pub source_texel_solid_angle: f32,
    /// Perceptual roughness of the level being written (prefilter).
    pub roughness: f32,
    pub samples: u32,
    pub _pad: u32,
}

/// A bake's sampled input: a view made for the bake, or an image's default view (e.g. a cube).
pub enum BakeSource<'a> {
    View(&'a ImageView),
    Image(&'a Image),
}

/// What one dispatch reads (through `sampler`) and writes.
pub struct BakeIo<'a> {
    pub source: BakeSource<'a>,
    pub sampler: &'a Sampler,
    pub destination: &'a ImageView,
}

pub struct BakePass {
    set_layout: DescriptorSetLayout,
    layout: PipelineLayout,
    pipeline: Pipeline,
    device: Arc<Device>,
}

impl BakePass {
    pub fn new(device: &Arc<Device>, shader: ShaderSource, specialization: &[(u32, u32)]) -> Result<Self> {
        let compute = vk::ShaderStageFlags::COMPUTE;
        let set_layout = DescriptorSetLayout::new(
            device,
            &[
                (si::BINDING_BAKE_SOURCE, vk::DescriptorType::COMBINED_IMAGE_SAMPLER, compute),
                (si::BINDING_BAKE_DESTINATION, vk::DescriptorType::STORAGE_IMAGE, compute),
            ],
            &format!("{} set layout", shader.name),
        )?;
        let layout = PipelineLayout::new(
            device,
            &[&set_layout],
            std::mem::size_of::<BakeConstants>() as u32,
            compute,
            &format!("{} layout", shader.name),
        )?;
        let pipeline = Pipeline::compute(device, shader, specialization, &layout, shader.name)?;
        Ok(Self { set_layout, layout, pipeline, device: device.clone() })
    }

    /// Records one dispatch of `groups`. The set comes from `pool`, which must outlive the
    /// submission.
    pub fn record(
        &self,
        cmd: vk::CommandBuffer,
        pool: &DescriptorPool,
        io: BakeIo<'_>,
        constants: BakeConstants,
        groups: [u32; 3],
    ) -> Result<()> {
        let BakeIo { source, sampler, destination } = io;
        let set = pool.allocate(&self.set_layout, "bake set")?;
        let binding = si::BINDING_BAKE_SOURCE;
        let source = match source {
            BakeSource::View(view) => DescriptorWrite::SampledView { binding, view, sampler },
            BakeSource::Image(image) => DescriptorWrite::SampledImage { binding, image, sampler },
        };
        write_descriptors(
            &self.device,
            set,
            &[source, DescriptorWrite::StorageView { binding: si::BINDING_BAKE_DESTINATION, view: destination }],
        );
        // SAFETY: cmd is recording; pipeline, layout and set outlive the waited-for submission.
        unsafe {
            self.device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::COMPUTE, self.pipeline.raw());
            self.device.raw.cmd_bind_descriptor_sets(
                cmd,
                vk::PipelineBindPoint::COMPUTE,
                self.layout.raw(),
                0,
                &[set],
                &[],
            );
            self.device.raw.cmd_push_constants(
                cmd,
                self.layout.raw(),
                vk::ShaderStageFlags::COMPUTE,
                0,
                bytemuck::bytes_of(&constants),
            );
            self.device.raw.cmd_dispatch(cmd, groups[0], groups[1], groups[2]);
        }
        Ok(())
    }
}

/// Descriptor pool for `sets` bake dispatches.
pub fn bake_pool(device: &Arc<Device>, sets: u32) -> Result<DescriptorPool> {
    DescriptorPool::new(
        device,
        sets,
        &[(vk::DescriptorType::COMBINED_IMAGE_SAMPLER, sets), (vk::DescriptorType::STORAGE_IMAGE, sets)],
        "bake descriptors",
    )
}

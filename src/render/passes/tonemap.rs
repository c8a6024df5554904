//! The tone-map pass: HDR → display transform → sRGB-encoded RGBA8 in the render target.

use std::collections::HashMap;
use std::sync::Arc;

use ash::vk;

use super::{full_scissor, FrameCtx};
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::descriptors::{write_descriptors, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::pipeline::{DepthTest, GraphicsPipelineDesc, Pipeline, PipelineLayout};
use crate::gpu::{Device, Image, Result, Sampler, SamplerDesc};
use crate::render::shaders;
use crate::render::target::RenderTarget;
use crate::settings::Tonemap;
use crate::shader_interface as si;

pub struct TonemapPass {
    set_layout: DescriptorSetLayout,
    layout: PipelineLayout,
    sampler: Sampler,
    pipelines: HashMap<(Tonemap, vk::Format), Pipeline>,
    device: Arc<Device>,
}

impl TonemapPass {
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let set_layout = DescriptorSetLayout::new(
            device,
            &[(si::BINDING_TONEMAP_SOURCE, vk::DescriptorType::COMBINED_IMAGE_SAMPLER, vk::ShaderStageFlags::FRAGMENT)],
            "tonemap set layout",
        )?;
        let layout = PipelineLayout::new(device, &[&set_layout], 0, vk::ShaderStageFlags::empty(), "tonemap layout")?;
        let sampler = Sampler::new(device, SamplerDesc::nearest_clamp(), "tonemap source sampler")?;
        Ok(Self { set_layout, layout, sampler, pipelines: HashMap::new(), device: device.clone() })
    }

    fn pipeline(&mut self, op: Tonemap, format: vk::Format) -> Result<vk::Pipeline> {
        if let Some(p) = self.pipelines.get(&(op, format)) {
            return Ok(p.raw());
        }
        let desc = GraphicsPipelineDesc {
            vertex: shaders::FULLSCREEN_VERT,
            fragment: shaders::TONEMAP_FRAG,
            vertex_layout: None,
            color_format: format,
            depth_format: None,
            samples: vk::SampleCountFlags::TYPE_1,
            cull_mode: vk::CullModeFlags::NONE,
            dynamic_cull: false,
            blend: false,
            depth_test: DepthTest::Off,
            specialization: vec![(si::SPEC_TONEMAP_OPERATOR, op.shader_id())],
            depth_only: None,
        };
        let pipeline = Pipeline::graphics(&self.device, &desc, &self.layout, &format!("tonemap {op:?}"))?;
        let raw = pipeline.raw();
        self.pipelines.insert((op, format), pipeline);
        Ok(raw)
    }

    /// Records the pass. `source` must be in FRAGMENT_SAMPLED; the target ends in its
    /// `final_access`.
    pub fn record(&mut self, ctx: &FrameCtx<'_>, source: &Image, target: &RenderTarget, op: Tonemap) -> Result<()> {
        let pipeline = self.pipeline(op, target.format)?;
        let device = &self.device;
        let set = ctx.descriptors.allocate(&self.set_layout, "tonemap source set")?;
        write_descriptors(
            device,
            set,
            &[DescriptorWrite::SampledImage {
                binding: si::BINDING_TONEMAP_SOURCE,
                image: source,
                sampler: &self.sampler,
            }],
        );
        let to_attachment = ImageBarrier {
            image: target.image,
            aspect: vk::ImageAspectFlags::COLOR,
            from: target.initial_access,
            to: Access::COLOR_ATTACHMENT,
            mips: (0, 1),
        };
        image_barriers(device, ctx.cmd, &[to_attachment]);
        let attachments = [vk::RenderingAttachmentInfo::default()
            .image_view(target.view)
            .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
            .load_op(vk::AttachmentLoadOp::DONT_CARE)
            .store_op(vk::AttachmentStoreOp::STORE)];
        let rendering = vk::RenderingInfo::default()
            .render_area(full_scissor(target.extent))
            .layer_count(1)
            .color_attachments(&attachments);
        let viewport = vk::Viewport {
            x: 0.0,
            y: 0.0,
            width: target.extent.width as f32,
            height: target.extent.height as f32,
            min_depth: 0.0,
            max_depth: 1.0,
        };
        // SAFETY: cmd is recording; the set, source and target outlive the submission.
        unsafe {
            device.raw.cmd_begin_rendering(ctx.cmd, &rendering);
            device.raw.cmd_bind_pipeline(ctx.cmd, vk::PipelineBindPoint::GRAPHICS, pipeline);
            device.raw.cmd_set_viewport(ctx.cmd, 0, &[viewport]);
            device.raw.cmd_set_scissor(ctx.cmd, 0, &[full_scissor(target.extent)]);
            device.raw.cmd_bind_descriptor_sets(
                ctx.cmd,
                vk::PipelineBindPoint::GRAPHICS,
                self.layout.raw(),
                0,
                &[set],
                &[],
            );
            device.raw.cmd_draw(ctx.cmd, 3, 1, 0, 0);
            device.raw.cmd_end_rendering(ctx.cmd);
        }
        let to_final = ImageBarrier { to: target.final_access, from: Access::COLOR_ATTACHMENT, ..to_attachment };
        image_barriers(device, ctx.cmd, &[to_final]);
        Ok(())
    }
}

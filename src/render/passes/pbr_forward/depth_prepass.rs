//! The forward pass's depth pre-pass: the camera's depth of the opaque and masked draws at one
//! sample per pixel, drawn with the forward pass's layout, frame set, viewport and facing (so
//! that it matches what the forward pass shows), for the ambient occlusion to read.

use ash::vk;

use super::{flipped_viewport, full_scissor, Draw, DrawPlan, FrameCtx, PbrForwardPass, DEPTH_FORMAT};
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::pipeline::{DepthOnly, DepthTest, GraphicsPipelineDesc, Pipeline};
use crate::gpu::{Image, Result};
use crate::render::gpu_scene::GpuScene;
use crate::render::shaders;
use crate::shader_interface as si;

impl PbrForwardPass {
    fn prepass_pipeline(&mut self, alpha_test: bool) -> Result<vk::Pipeline> {
        if let Some(p) = self.prepass.get(&alpha_test) {
            return Ok(p.raw());
        }
        let desc = GraphicsPipelineDesc {
            vertex: shaders::DEPTH_PREPASS_VERT,
            fragment: shaders::SHADOW_FRAG,
            vertex_layout: Some(crate::render::shadows::vertex_layout()),
            color_format: vk::Format::UNDEFINED,
            depth_format: Some(DEPTH_FORMAT),
            samples: vk::SampleCountFlags::TYPE_1,
            cull_mode: vk::CullModeFlags::BACK,
            dynamic_cull: true,
            blend: false,
            depth_test: DepthTest::Nearest,
            specialization: vec![(si::SPEC_SHADOW_ALPHA_TEST, alpha_test as u32)],
            depth_only: Some(DepthOnly::Prepass),
        };
        let name = if alpha_test { "depth pre-pass (alpha test)" } else { "depth pre-pass" };
        let pipeline = Pipeline::graphics(&self.device, &desc, &self.layout, name)?;
        let raw = pipeline.raw();
        self.prepass.insert(alpha_test, pipeline);
        Ok(raw)
    }

    /// Draws the depth of the plan's opaque and masked draws into `depth` (one sample per
    /// pixel, the forward pass's viewport and facing), as the ambient occlusion sees the scene.
    /// Leaves `depth` as a depth attachment.
    pub fn record_depth_prepass(
        &mut self,
        ctx: &FrameCtx<'_>,
        depth: &Image,
        scene: &GpuScene,
        frame_set: vk::DescriptorSet,
        plan: &DrawPlan,
    ) -> Result<()> {
        let opaque = self.prepass_pipeline(false)?;
        let masked = self.prepass_pipeline(true)?;
        let (device, cmd) = (&self.device, ctx.cmd);
        let instances = ctx.instances.expect("a scene pass has the frame's instance records");
        image_barriers(device, cmd, &[ImageBarrier::new(depth, Access::UNDEFINED, Access::DEPTH_ATTACHMENT)]);
        let attachment = vk::RenderingAttachmentInfo::default()
            .image_view(depth.view())
            .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
            .load_op(vk::AttachmentLoadOp::CLEAR)
            .store_op(vk::AttachmentStoreOp::STORE)
            .clear_value(vk::ClearValue { depth_stencil: vk::ClearDepthStencilValue { depth: 0.0, stencil: 0 } });
        let rendering = vk::RenderingInfo::default()
            .render_area(full_scissor(ctx.extent))
            .layer_count(1)
            .depth_attachment(&attachment);
        let opaque_end = plan.first_unopaque(scene);
        let pick = |draw: &Draw| if draw.alpha_masked { masked } else { opaque };
        // SAFETY: cmd is recording outside any rendering; everything the draws reference lives
        // until the frame completes.
        unsafe {
            device.raw.cmd_begin_rendering(cmd, &rendering);
            device.raw.cmd_set_viewport(cmd, 0, &[flipped_viewport(ctx.extent)]);
            device.raw.cmd_set_scissor(cmd, 0, &[full_scissor(ctx.extent)]);
            device.raw.cmd_bind_vertex_buffers(cmd, 1, &[instances.0], &[instances.1]);
            self.draw_batches(cmd, scene, plan, &plan.batches[..opaque_end], pick, frame_set);
            device.raw.cmd_end_rendering(cmd);
        }
        Ok(())
    }
}

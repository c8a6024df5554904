//! The forward PBR pass: every draw of the scene shaded by punctual lights into the HDR
//! target, multisampled and resolved.

use std::collections::HashMap;
use std::sync::Arc;

use ash::vk;
use glam::Vec3;

use super::{flipped_viewport, full_scissor, FrameCtx};
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::descriptors::DescriptorSetLayout;
use crate::gpu::pipeline::{GraphicsPipelineDesc, Pipeline, PipelineLayout, VertexLayout};
use crate::gpu::{Device, Result};
use crate::render::frame_targets::{FrameTargets, DEPTH_FORMAT, HDR_FORMAT};
use crate::render::gpu_scene::GpuScene;
use crate::render::gpu_types::{DrawConstants, Vertex};
use crate::render::shaders;
use crate::settings::BrdfVariant;
use crate::shader_interface as si;

pub struct PbrForwardPass {
    layout: PipelineLayout,
    pipelines: HashMap<(vk::SampleCountFlags, BrdfVariant), Pipeline>,
    device: Arc<Device>,
}

impl PbrForwardPass {
    pub fn new(
        device: &Arc<Device>,
        frame_layout: &DescriptorSetLayout,
        scene_layout: &DescriptorSetLayout,
    ) -> Result<Self> {
        let layout = PipelineLayout::new(
            device,
            &[frame_layout, scene_layout],
            std::mem::size_of::<DrawConstants>() as u32,
            "pbr_forward layout",
        )?;
        Ok(Self {
            layout,
            pipelines: HashMap::new(),
            device: device.clone(),
        })
    }

    fn pipeline(
        &mut self,
        samples: vk::SampleCountFlags,
        brdf: BrdfVariant,
    ) -> Result<vk::Pipeline> {
        if let Some(p) = self.pipelines.get(&(samples, brdf)) {
            return Ok(p.raw());
        }
        let vertex_layout = VertexLayout {
            stride: std::mem::size_of::<Vertex>() as u32,
            attributes: vec![
                (
                    si::LOCATION_POSITION,
                    vk::Format::R32G32B32_SFLOAT,
                    std::mem::offset_of!(Vertex, position) as u32,
                ),
                (
                    si::LOCATION_NORMAL,
                    vk::Format::R32G32B32_SFLOAT,
                    std::mem::offset_of!(Vertex, normal) as u32,
                ),
                (
                    si::LOCATION_UV0,
                    vk::Format::R32G32_SFLOAT,
                    std::mem::offset_of!(Vertex, uv0) as u32,
                ),
            ],
        };
        let desc = GraphicsPipelineDesc {
            vertex: shaders::PBR_FORWARD_VERT,
            fragment: shaders::PBR_FORWARD_FRAG,
            vertex_layout: Some(vertex_layout),
            color_format: HDR_FORMAT,
            depth_format: Some(DEPTH_FORMAT),
            samples,
            cull_mode: vk::CullModeFlags::BACK,
            fragment_specialization: vec![(si::SPEC_BRDF_VARIANT, brdf.shader_id())],
        };
        let name = format!("pbr_forward {brdf:?} x{}", samples.as_raw());
        let pipeline = Pipeline::graphics(&self.device, &desc, &self.layout, &name)?;
        let raw = pipeline.raw();
        self.pipelines.insert((samples, brdf), pipeline);
        Ok(raw)
    }

    /// Records the pass. Leaves `targets.hdr` ready for sampling in the fragment shader.
    #[allow(clippy::too_many_arguments)]
    pub fn record(
        &mut self,
        ctx: &FrameCtx<'_>,
        targets: &FrameTargets,
        scene: &GpuScene,
        frame_set: vk::DescriptorSet,
        brdf: BrdfVariant,
        clear: [f32; 4],
    ) -> Result<()> {
        let pipeline = self.pipeline(targets.samples, brdf)?;
        let device = &self.device;
        let cmd = ctx.cmd;

        let mut barriers = vec![
            ImageBarrier::new(&targets.hdr, Access::UNDEFINED, Access::COLOR_ATTACHMENT),
            ImageBarrier::new(&targets.depth, Access::UNDEFINED, Access::DEPTH_ATTACHMENT),
        ];
        if let Some(msaa) = &targets.msaa_color {
            barriers.push(ImageBarrier::new(
                msaa,
                Access::UNDEFINED,
                Access::COLOR_ATTACHMENT,
            ));
        }
        image_barriers(device, cmd, &barriers);

        let clear_color = vk::ClearValue {
            color: vk::ClearColorValue { float32: clear },
        };
        let color_attachment = match &targets.msaa_color {
            Some(msaa) => vk::RenderingAttachmentInfo::default()
                .image_view(msaa.view())
                .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                .resolve_mode(vk::ResolveModeFlags::AVERAGE)
                .resolve_image_view(targets.hdr.view())
                .resolve_image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                .load_op(vk::AttachmentLoadOp::CLEAR)
                .store_op(vk::AttachmentStoreOp::DONT_CARE)
                .clear_value(clear_color),
            None => vk::RenderingAttachmentInfo::default()
                .image_view(targets.hdr.view())
                .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                .load_op(vk::AttachmentLoadOp::CLEAR)
                .store_op(vk::AttachmentStoreOp::STORE)
                .clear_value(clear_color),
        };
        // Reverse-Z: clear to 0 (infinitely far).
        let depth_attachment = vk::RenderingAttachmentInfo::default()
            .image_view(targets.depth.view())
            .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
            .load_op(vk::AttachmentLoadOp::CLEAR)
            .store_op(vk::AttachmentStoreOp::DONT_CARE)
            .clear_value(vk::ClearValue {
                depth_stencil: vk::ClearDepthStencilValue {
                    depth: 0.0,
                    stencil: 0,
                },
            });
        let color_attachments = [color_attachment];
        let rendering = vk::RenderingInfo::default()
            .render_area(full_scissor(ctx.extent))
            .layer_count(1)
            .color_attachments(&color_attachments)
            .depth_attachment(&depth_attachment);

        // SAFETY: cmd is recording; every image, buffer and set referenced is alive until the
        // frame's submission completes (owners defer destruction past it).
        unsafe {
            device.raw.cmd_begin_rendering(cmd, &rendering);
            device
                .raw
                .cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, pipeline);
            device
                .raw
                .cmd_set_viewport(cmd, 0, &[flipped_viewport(ctx.extent)]);
            device
                .raw
                .cmd_set_scissor(cmd, 0, &[full_scissor(ctx.extent)]);
            device.raw.cmd_bind_descriptor_sets(
                cmd,
                vk::PipelineBindPoint::GRAPHICS,
                self.layout.raw(),
                0,
                &[frame_set, scene.material_set],
                &[],
            );
            let mut bound_mesh = usize::MAX;
            for draw in &scene.draws {
                let mesh = &scene.meshes[draw.mesh];
                if draw.mesh != bound_mesh {
                    device
                        .raw
                        .cmd_bind_vertex_buffers(cmd, 0, &[mesh.vertices.raw()], &[0]);
                    device.raw.cmd_bind_index_buffer(
                        cmd,
                        mesh.indices.raw(),
                        0,
                        vk::IndexType::UINT32,
                    );
                    bound_mesh = draw.mesh;
                }
                device.raw.cmd_push_constants(
                    cmd,
                    self.layout.raw(),
                    vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT,
                    0,
                    bytemuck::bytes_of(&draw.constants),
                );
                device
                    .raw
                    .cmd_draw_indexed(cmd, mesh.index_count, 1, 0, 0, 0);
            }
            device.raw.cmd_end_rendering(cmd);
        }
        image_barriers(
            device,
            cmd,
            &[ImageBarrier::new(
                &targets.hdr,
                Access::COLOR_ATTACHMENT,
                Access::FRAGMENT_SAMPLED,
            )],
        );
        Ok(())
    }
}

/// The clear value of the HDR target: background radiance × exposure, opaque; or transparent
/// black (alpha = 0 → coverage).
pub fn clear_value(background: Option<Vec3>, exposure: f32) -> [f32; 4] {
    match background {
        Some(c) => [c.x * exposure, c.y * exposure, c.z * exposure, 1.0],
        None => [0.0; 4],
    }
}

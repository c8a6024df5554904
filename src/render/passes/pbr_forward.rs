//! The forward PBR pass: every draw of the scene shaded by punctual lights into the HDR
//! target, multisampled and resolved. Opaque and masked draws go first in scene order, then
//! blended draws sorted back to front by the view depth of their bounds' centres.

use std::collections::HashMap;
use std::sync::Arc;

use ash::vk;
use glam::Vec3;

use super::draw_plan::{Batch, DrawPlan};
use super::{flipped_viewport, full_scissor, FrameCtx};
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::descriptors::DescriptorSetLayout;
use crate::gpu::pipeline::{Pipeline, PipelineLayout};
use crate::gpu::{Device, Image, Result};
use crate::render::frame_targets::{FrameTargets, DEPTH_FORMAT};
use crate::render::gpu_scene::{Draw, GpuScene};
use crate::render::material_variant::MaterialShading;
use crate::render::target::SharedDepth;
use crate::settings::BrdfVariant;
use crate::shader_interface as si;

mod depth_prepass;
mod frame_keys;
mod variants;

pub use frame_keys::Extras;
use frame_keys::FrameKeys;
use variants::PipelineKey;

/// A depth resolve target: resolves run in the colour-attachment-output stage with colour
/// attachment accesses (Vulkan 1.3 §8.9, "Multisample Resolve Operations").
const DEPTH_RESOLVE: Access = Access {
    stage: vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
    access: vk::AccessFlags2::COLOR_ATTACHMENT_WRITE,
    layout: vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL,
};

/// The multisampled depth as the first half of a split pass leaves it with a depth resolve:
/// tested and written by the fragment tests, and read by the SAMPLE_ZERO resolve, which runs in
/// the colour-attachment-output stage as a colour attachment read.
const DEPTH_RESOLVED_FROM: Access = Access {
    stage: vk::PipelineStageFlags2::from_raw(
        vk::PipelineStageFlags2::EARLY_FRAGMENT_TESTS.as_raw()
            | vk::PipelineStageFlags2::LATE_FRAGMENT_TESTS.as_raw()
            | vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT.as_raw(),
    ),
    access: vk::AccessFlags2::from_raw(
        vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE.as_raw()
            | vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_READ.as_raw()
            | vk::AccessFlags2::COLOR_ATTACHMENT_READ.as_raw(),
    ),
    layout: vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL,
};

pub struct PbrForwardPass {
    layout: PipelineLayout,
    pipelines: HashMap<PipelineKey, Pipeline>,
    /// The depth pre-pass's pipelines, by alpha test.
    prepass: HashMap<bool, Pipeline>,
    device: Arc<Device>,
}

impl PbrForwardPass {
    pub fn new(
        device: &Arc<Device>,
        frame_layout: &DescriptorSetLayout,
        material_layout: &DescriptorSetLayout,
    ) -> Result<Self> {
        // Per-instance data comes from the frame set's instance buffer: no push constants.
        let layout = PipelineLayout::new(
            device,
            &[frame_layout, material_layout],
            0,
            vk::ShaderStageFlags::empty(),
            "pbr_forward layout",
        )?;
        Ok(Self { layout, pipelines: HashMap::new(), prepass: HashMap::new(), device: device.clone() })
    }

    /// Creates the pipelines of `keys` this pass has none of yet, several at a time on the
    /// CPU's cores (`variants::create_all`).
    fn ensure(&mut self, keys: &[PipelineKey]) -> Result<()> {
        if keys.iter().all(|key| self.pipelines.contains_key(key)) {
            return Ok(()); // every frame after the first
        }
        let mut missing: Vec<PipelineKey> = Vec::new();
        for key in keys {
            if !self.pipelines.contains_key(key) && !missing.contains(key) {
                missing.push(*key);
            }
        }
        let created = variants::create_all(&self.device, &self.layout, &missing)?;
        self.pipelines.extend(missing.into_iter().zip(created));
        Ok(())
    }

    /// Creates the pipelines a frame that draws `plan` with `extras` at `samples` will use, so
    /// that its recording does not stop to compile them.
    pub fn prepare(
        &mut self,
        samples: vk::SampleCountFlags,
        scene: &GpuScene,
        plan: &DrawPlan,
        brdf: BrdfVariant,
        extras: Extras,
    ) -> Result<()> {
        self.ensure(&FrameKeys::new(samples, scene, plan, brdf, extras).all())
    }

    /// Like `prepare`, for draws of `shadings` (from a scene not uploaded yet).
    pub fn prepare_shadings(
        &mut self,
        samples: vk::SampleCountFlags,
        shadings: &[MaterialShading],
        brdf: BrdfVariant,
        extras: Extras,
    ) -> Result<()> {
        self.ensure(&FrameKeys::of_shadings(samples, shadings.iter().copied(), brdf, extras).all())
    }

    /// Records the pass as `plan` says (the frame set's instance buffer holds the records of
    /// `plan.order`, in that order). Leaves `targets.hdr` ready for sampling in the fragment shader.
    #[allow(clippy::too_many_arguments)]
    pub fn record(
        &mut self,
        ctx: &FrameCtx<'_>,
        targets: &FrameTargets,
        shared_depth: Option<&SharedDepth>,
        scene: &GpuScene,
        frame_set: vk::DescriptorSet,
        plan: &DrawPlan,
        brdf: BrdfVariant,
        clear: [f32; 4],
        extras: Extras,
        scene_color: Option<&Image>,
    ) -> Result<()> {
        let keys = FrameKeys::new(targets.samples, scene, plan, brdf, extras);
        self.ensure(&keys.all())?;
        let variants: Vec<(PipelineKey, vk::Pipeline)> =
            keys.materials.iter().map(|&k| (k, self.pipelines[&k].raw())).collect();
        let skybox_pipeline = keys.skybox.map(|k| self.pipelines[&k].raw());
        let ground_pipeline = keys.ground.map(|k| self.pipelines[&k].raw());
        let shaded = |draw: &Draw| {
            let variant = variants.iter().find(|(v, _)| *v == keys.of(draw));
            variant.map(|(_, p)| *p).expect("created above")
        };
        let device = &self.device;
        let cmd = ctx.cmd;

        // The caller's depth image is the depth attachment at one sample per pixel, and the
        // resolve target of the multisampled one otherwise.
        let multisampled = targets.msaa_color.is_some();
        let shared_access = if multisampled { DEPTH_RESOLVE } else { Access::DEPTH_ATTACHMENT };
        let shared_barrier = |depth: &SharedDepth, from: Access, to: Access| ImageBarrier {
            image: depth.image,
            aspect: vk::ImageAspectFlags::DEPTH,
            from,
            to,
            mips: (0, 1),
        };
        let mut barriers = vec![ImageBarrier::new(&targets.hdr, Access::UNDEFINED, Access::COLOR_ATTACHMENT)];
        if shared_depth.is_none() || multisampled {
            barriers.push(ImageBarrier::new(&targets.depth, Access::UNDEFINED, Access::DEPTH_ATTACHMENT));
        }
        if let Some(depth) = shared_depth {
            // Cleared or resolved over: what it held before is not needed.
            barriers.push(shared_barrier(
                depth,
                Access { layout: vk::ImageLayout::UNDEFINED, ..depth.initial_access },
                shared_access,
            ));
        }
        if let Some(msaa) = &targets.msaa_color {
            barriers.push(ImageBarrier::new(msaa, Access::UNDEFINED, Access::COLOR_ATTACHMENT));
        }
        let split = plan.transmissive_from.filter(|_| scene_color.is_some());
        if let (Some(_), Some(scene_color)) = (split, scene_color) {
            // Last frame's copy is not needed; the layout is what the first half's sets declare.
            barriers.push(ImageBarrier::new(scene_color, Access::UNDEFINED, Access::FRAGMENT_SAMPLED));
        }
        image_barriers(device, cmd, &barriers);

        // With a transmissive draw in view the pass runs in two halves: the opaque draws, the
        // scene colour copied out of them, then the rest (which reads it) over the same
        // attachments, loaded.
        let first_half = split.unwrap_or(plan.batches.len());
        // The ground goes after the opaque draws: transmissive objects see it, blended ones cover it.
        let opaque_end = plan.first_unopaque(scene).min(first_half);
        let attachments = Attachments { targets, shared_depth, clear, continued: split.is_some() };
        let instances = ctx.instances.expect("a scene pass has the frame's instance records");
        // SAFETY: cmd is recording; every image, buffer and set referenced is alive until the
        // frame's submission completes (owners defer destruction past it).
        unsafe {
            // The instance records stay bound through both halves (vertex binding 1).
            device.raw.cmd_bind_vertex_buffers(cmd, 1, &[instances.0], &[instances.1]);
            attachments.begin(device, cmd, ctx.extent, false);
            if let Some(pipeline) = skybox_pipeline {
                self.bind(cmd, pipeline, frame_set);
                device.raw.cmd_draw(cmd, 3, 1, 0, 0);
            }
            self.draw_batches(cmd, scene, plan, &plan.batches[..opaque_end], shaded, frame_set);
            if let Some(pipeline) = ground_pipeline {
                self.bind(cmd, pipeline, frame_set);
                device.raw.cmd_draw(cmd, 3, 1, 0, 0);
            }
            self.draw_batches(cmd, scene, plan, &plan.batches[opaque_end..first_half], shaded, frame_set);
            device.raw.cmd_end_rendering(cmd);
        }
        if let (Some(first), Some(scene_color)) = (split, scene_color) {
            super::scene_color::record(device, cmd, &targets.hdr, scene_color);
            // The second half loads what the first wrote.
            let mut barriers = Vec::new();
            if let Some(msaa) = &targets.msaa_color {
                barriers.push(ImageBarrier::new(msaa, Access::COLOR_ATTACHMENT, Access::COLOR_ATTACHMENT));
            }
            match shared_depth {
                Some(depth) if !multisampled => barriers.push(shared_barrier(depth, shared_access, shared_access)),
                Some(depth) => {
                    barriers.push(shared_barrier(depth, shared_access, shared_access));
                    barriers.push(ImageBarrier::new(&targets.depth, DEPTH_RESOLVED_FROM, Access::DEPTH_ATTACHMENT));
                }
                None => {
                    barriers.push(ImageBarrier::new(&targets.depth, Access::DEPTH_ATTACHMENT, Access::DEPTH_ATTACHMENT))
                }
            }
            image_barriers(device, cmd, &barriers);
            // SAFETY: as above.
            unsafe {
                attachments.begin(device, cmd, ctx.extent, true);
                self.draw_batches(cmd, scene, plan, &plan.batches[first..], shaded, frame_set);
                device.raw.cmd_end_rendering(cmd);
            }
        }
        let mut barriers = vec![ImageBarrier::new(&targets.hdr, Access::COLOR_ATTACHMENT, Access::FRAGMENT_SAMPLED)];
        if let Some(depth) = shared_depth {
            barriers.push(shared_barrier(depth, shared_access, depth.final_access));
        }
        image_barriers(device, cmd, &barriers);
        Ok(())
    }

    /// Binds a pipeline with the frame set (set 0) it shares with every other one.
    ///
    /// # Safety
    /// `cmd` is recording inside the pass's rendering.
    unsafe fn bind(&self, cmd: vk::CommandBuffer, pipeline: vk::Pipeline, frame_set: vk::DescriptorSet) {
        self.device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, pipeline);
        self.bind_frame_set(cmd, frame_set, 0);
    }

    /// Binds the frame set with its material-uniform binding at row `material` of the table.
    ///
    /// # Safety
    /// `cmd` is recording inside the pass's rendering; `material` is below the table's capacity.
    unsafe fn bind_frame_set(&self, cmd: vk::CommandBuffer, frame_set: vk::DescriptorSet, material: usize) {
        self.device.raw.cmd_bind_descriptor_sets(
            cmd,
            vk::PipelineBindPoint::GRAPHICS,
            self.layout.raw(),
            si::SET_FRAME,
            &[frame_set],
            &[material as u32 * si::MATERIAL_ENTRY_BYTES],
        );
    }

    /// Records `batches` (a range of `plan.batches`), each with the pipeline `pipeline_for` picks.
    ///
    /// # Safety
    /// `cmd` is recording inside the pass's rendering; everything the draws reference lives
    /// until the frame completes.
    unsafe fn draw_batches(
        &self,
        cmd: vk::CommandBuffer,
        scene: &GpuScene,
        plan: &DrawPlan,
        batches: &[Batch],
        pipeline_for: impl Fn(&Draw) -> vk::Pipeline,
        frame_set: vk::DescriptorSet,
    ) {
        let device = &self.device;
        let mut bound_pipeline = vk::Pipeline::null();
        let mut bound_mesh = usize::MAX;
        let mut bound_material = usize::MAX;
        for batch in batches {
            let draw = &scene.draws[plan.order[batch.first as usize]];
            let pipeline = pipeline_for(draw);
            if pipeline != bound_pipeline {
                device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, pipeline);
                bound_pipeline = pipeline;
                bound_material = usize::MAX;
            }
            if draw.material != bound_material {
                self.bind_frame_set(cmd, frame_set, draw.material);
                device.raw.cmd_bind_descriptor_sets(
                    cmd,
                    vk::PipelineBindPoint::GRAPHICS,
                    self.layout.raw(),
                    si::SET_MATERIAL,
                    &[scene.material_set(draw.material)],
                    &[],
                );
                bound_material = draw.material;
            }
            let mesh = scene.mesh(draw.mesh).expect("a drawn mesh is not removed");
            if let Some(deform) = &draw.deform {
                // Posed vertices from the deformation pre-pass, private to this draw.
                device.raw.cmd_bind_vertex_buffers(cmd, 0, &[deform.output.raw()], &[0]);
                device.raw.cmd_bind_index_buffer(cmd, mesh.indices.raw(), 0, vk::IndexType::UINT32);
                bound_mesh = usize::MAX;
            } else if draw.mesh != bound_mesh {
                device.raw.cmd_bind_vertex_buffers(cmd, 0, &[mesh.vertices.raw()], &[0]);
                device.raw.cmd_bind_index_buffer(cmd, mesh.indices.raw(), 0, vk::IndexType::UINT32);
                bound_mesh = draw.mesh;
            }
            let cull = if draw.double_sided { vk::CullModeFlags::NONE } else { vk::CullModeFlags::BACK };
            device.raw.cmd_set_cull_mode(cmd, cull);
            // glTF 2.0 §3.7.4: a negative-determinant transform reverses the winding.
            let front = if draw.mirrored { vk::FrontFace::CLOCKWISE } else { vk::FrontFace::COUNTER_CLOCKWISE };
            device.raw.cmd_set_front_face(cmd, front);
            // gl_InstanceIndex = firstInstance + i indexes the batch's instance records.
            device.raw.cmd_draw_indexed(cmd, mesh.index_count, batch.count, 0, 0, batch.first);
        }
    }
}

/// The forward pass's attachments for one rendering: cleared for the first (or only) half,
/// loaded for the second; stored between halves.
struct Attachments<'a> {
    targets: &'a FrameTargets,
    shared_depth: Option<&'a SharedDepth>,
    clear: [f32; 4],
    /// The pass runs in two halves: the first must keep its multisampled colour and depth.
    continued: bool,
}

impl Attachments<'_> {
    /// # Safety
    /// `cmd` is recording outside any rendering; the attachments are in their attachment layouts.
    unsafe fn begin(&self, device: &Device, cmd: vk::CommandBuffer, extent: vk::Extent2D, second_half: bool) {
        let targets = self.targets;
        let load = if second_half { vk::AttachmentLoadOp::LOAD } else { vk::AttachmentLoadOp::CLEAR };
        let keep = if self.continued && !second_half {
            vk::AttachmentStoreOp::STORE
        } else {
            vk::AttachmentStoreOp::DONT_CARE
        };
        let clear_color = vk::ClearValue { color: vk::ClearColorValue { float32: self.clear } };
        let color_attachment = match &targets.msaa_color {
            Some(msaa) => vk::RenderingAttachmentInfo::default()
                .image_view(msaa.view())
                .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                .resolve_mode(vk::ResolveModeFlags::AVERAGE)
                .resolve_image_view(targets.hdr.view())
                .resolve_image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                .load_op(load)
                .store_op(keep)
                .clear_value(clear_color),
            None => vk::RenderingAttachmentInfo::default()
                .image_view(targets.hdr.view())
                .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                .load_op(load)
                .store_op(vk::AttachmentStoreOp::STORE)
                .clear_value(clear_color),
        };
        // Reverse-Z: clear to 0 (infinitely far).
        let mut depth_attachment = vk::RenderingAttachmentInfo::default()
            .image_view(targets.depth.view())
            .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
            .load_op(load)
            .store_op(keep)
            .clear_value(vk::ClearValue { depth_stencil: vk::ClearDepthStencilValue { depth: 0.0, stencil: 0 } });
        let multisampled = targets.msaa_color.is_some();
        match self.shared_depth {
            // SAMPLE_ZERO: the one depth resolve mode every Vulkan 1.2 device supports.
            Some(depth) if multisampled => {
                depth_attachment = depth_attachment
                    .resolve_mode(vk::ResolveModeFlags::SAMPLE_ZERO)
                    .resolve_image_view(depth.view)
                    .resolve_image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL);
            }
            Some(depth) => {
                depth_attachment = depth_attachment.image_view(depth.view).store_op(vk::AttachmentStoreOp::STORE);
            }
            None => {}
        }
        let color_attachments = [color_attachment];
        let rendering = vk::RenderingInfo::default()
            .render_area(full_scissor(extent))
            .layer_count(1)
            .color_attachments(&color_attachments)
            .depth_attachment(&depth_attachment);
        device.raw.cmd_begin_rendering(cmd, &rendering);
        device.raw.cmd_set_viewport(cmd, 0, &[flipped_viewport(extent)]);
        device.raw.cmd_set_scissor(cmd, 0, &[full_scissor(extent)]);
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

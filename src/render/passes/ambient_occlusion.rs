//! Screen-space ambient occlusion of the environment light: the camera's depth pre-pass (drawn
//! by the forward pass, `PbrForwardPass::record_depth_prepass`), then GTAO over it at full or
//! half resolution (`SsaoResolution`; `shaders/gtao.frag`), then a depth-aware 4×4 denoise
//! (`shaders/gtao_denoise.frag`) that writes one visibility per pixel, which opaque draws
//! multiply into their IBL. Both are full-screen fragment passes, depth-tested (read-only)
//! against the pre-pass's depth, or at half resolution GTAO against a copy of it at its own
//! size (`shaders/gtao_depth.frag`), so that they shade only pixels showing a surface: llvmpipe
//! runs both sides of a branch, but skips a block that fails the early depth test. The
//! background keeps the targets' clear values. Recomputed only when the camera, the target or
//! what the draws show changed.

use std::sync::Arc;

use ash::vk;
use glam::Mat4;

use super::full_scissor;
use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::descriptors::{write_descriptors, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::pipeline::{DepthOnly, DepthTest, GraphicsPipelineDesc, Pipeline, PipelineLayout};
use crate::gpu::{Device, FrameSlot, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::render::frame_targets::DEPTH_FORMAT;
use crate::render::shaders;
use crate::scene::Camera;
use crate::shader_interface as si;

/// GTAO's output per texel (one per pixel, or per 2×2 pixels at half resolution): its
/// visibility integral and the open one as two halves, and the view depth as a float's bits (0
/// on the background). The denoiser reads 16 of them per pixel: the depth kept linear lets it
/// compare two depths with a multiply instead of an exp2 of their log2 difference.
const RAW_FORMAT: vk::Format = vk::Format::R32G32_UINT;
/// The denoised visibility.
const VISIBILITY_FORMAT: vk::Format = vk::Format::R32_SFLOAT;
/// Where, as a fraction of the radius, occluders begin to fade out (none count at the radius).
const FADE_START: f32 = 0.8;

/// The ambient-occlusion images of one output size.
pub(crate) struct AoTargets {
    /// The depth pre-pass: one sample per pixel, reverse-Z like the forward pass.
    pub depth: Image,
    /// At half resolution, the depth of the pixel each GTAO texel stands for (GTAO's depth
    /// test); at full resolution GTAO tests `depth` itself.
    gtao_depth: Option<Image>,
    /// GTAO's output, the depth's size over `scale` in each axis (rounded up); 0 (weighs
    /// nothing) on the background.
    raw: Image,
    /// Output pixels per GTAO texel along each axis (1 or 2).
    scale: u32,
    /// The denoised visibility the forward pass reads (FRAGMENT_SAMPLED once computed), 1
    /// where the pre-pass drew no surface.
    pub visibility: Image,
}

impl AoTargets {
    pub fn new(device: &Arc<Device>, extent: vk::Extent2D, scale: u32) -> Result<Self> {
        let (w, h) = (extent.width, extent.height);
        let depth_usage = vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT | vk::ImageUsageFlags::SAMPLED;
        let depth =
            Image::new(device, ImageDesc::d2(w, h, DEPTH_FORMAT).usage(depth_usage), "ambient occlusion depth")?;
        let usage = vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::SAMPLED;
        let (raw_w, raw_h) = (w.div_ceil(scale), h.div_ceil(scale));
        let gtao_depth = if scale > 1 {
            let desc = ImageDesc::d2(raw_w, raw_h, DEPTH_FORMAT).usage(vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT);
            Some(Image::new(device, desc, "ambient occlusion depth, half resolution")?)
        } else {
            None
        };
        let raw = Image::new(device, ImageDesc::d2(raw_w, raw_h, RAW_FORMAT).usage(usage), "raw ambient occlusion")?;
        let visibility = Image::new(
            device,
            ImageDesc::d2(w, h, VISIBILITY_FORMAT).usage(usage | vk::ImageUsageFlags::TRANSFER_SRC),
            "ambient occlusion",
        )?;
        Ok(Self { depth, gtao_depth, raw, scale, visibility })
    }
}

/// The push constants every pass reads (shaders/include/gtao.glsl).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct AoParams {
    inverse_projection: [[f32; 4]; 4],
    params: [f32; 4],
    /// x: output pixels per GTAO texel along each axis.
    layout: [u32; 4],
}

pub(crate) struct AmbientOcclusionPass {
    set_layout: DescriptorSetLayout,
    layout: PipelineLayout,
    gtao_depth: Pipeline,
    gtao: Pipeline,
    denoise: Pipeline,
    sampler: Sampler,
    /// What the visibility image last computed shows.
    rendered: Option<u64>,
    device: Arc<Device>,
}

/// A full-screen pass: writing the colour `format` where the depth attachment holds a surface,
/// or (`format` UNDEFINED) writing the depth attachment itself.
fn fullscreen(
    device: &Arc<Device>,
    fragment: crate::gpu::ShaderSource,
    format: vk::Format,
    layout: &PipelineLayout,
    name: &str,
) -> Result<Pipeline> {
    let depth_copy = format == vk::Format::UNDEFINED;
    let desc = GraphicsPipelineDesc {
        vertex: shaders::FULLSCREEN_VERT,
        fragment,
        vertex_layout: None,
        color_format: format,
        depth_format: Some(DEPTH_FORMAT),
        samples: vk::SampleCountFlags::TYPE_1,
        cull_mode: vk::CullModeFlags::NONE,
        dynamic_cull: false,
        blend: false,
        depth_test: if depth_copy { DepthTest::Always } else { DepthTest::SurfacesOnly },
        specialization: Vec::new(),
        depth_only: depth_copy.then_some(DepthOnly::Copy),
    };
    Pipeline::graphics(device, &desc, layout, name)
}

impl AmbientOcclusionPass {
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let fragment = vk::ShaderStageFlags::FRAGMENT;
        let sampled = vk::DescriptorType::COMBINED_IMAGE_SAMPLER;
        let set_layout = DescriptorSetLayout::new(
            device,
            &[(si::BINDING_AO_DEPTH, sampled, fragment), (si::BINDING_AO_INPUT, sampled, fragment)],
            "ambient occlusion set layout",
        )?;
        let size = std::mem::size_of::<AoParams>() as u32;
        let layout = PipelineLayout::new(device, &[&set_layout], size, fragment, "ambient occlusion layout")?;
        let undefined = vk::Format::UNDEFINED;
        Ok(Self {
            gtao_depth: fullscreen(device, shaders::GTAO_DEPTH_FRAG, undefined, &layout, "gtao depth")?,
            gtao: fullscreen(device, shaders::GTAO_FRAG, RAW_FORMAT, &layout, "gtao")?,
            denoise: fullscreen(device, shaders::GTAO_DENOISE_FRAG, VISIBILITY_FORMAT, &layout, "gtao denoise")?,
            // Texel fetches and gathers only (D32 need not support linear filtering).
            sampler: Sampler::new(device, SamplerDesc::nearest_clamp(), "ambient occlusion sampler")?,
            set_layout,
            layout,
            rendered: None,
            device: device.clone(),
        })
    }

    /// The sampler the forward pass reads the visibility with (texel fetches).
    pub fn sampler(&self) -> &Sampler {
        &self.sampler
    }

    /// Forgets what the visibility shows (new targets), so that the next frame computes it.
    pub fn invalidate(&mut self) {
        self.rendered = None;
    }

    /// Whether the visibility must be computed again for a frame whose content is `key`.
    pub fn stale(&self, key: u64) -> bool {
        self.rendered != Some(key)
    }

    /// Computes the visibility from `targets.depth` (which the depth pre-pass just drew, left
    /// as a depth attachment) and leaves it sampled by fragment shaders.
    pub fn record(
        &mut self,
        cmd: vk::CommandBuffer,
        slot: &FrameSlot,
        targets: &AoTargets,
        params: &AoSettings,
        key: u64,
    ) -> Result<()> {
        let device = &self.device;
        let descriptors = &slot.descriptors;
        let mut barriers = vec![
            ImageBarrier::new(&targets.depth, Access::DEPTH_ATTACHMENT, Access::DEPTH_READ_SAMPLED),
            ImageBarrier::new(&targets.raw, Access::UNDEFINED, Access::COLOR_ATTACHMENT),
            ImageBarrier::new(&targets.visibility, Access::UNDEFINED, Access::COLOR_ATTACHMENT),
        ];
        if let Some(gtao_depth) = &targets.gtao_depth {
            barriers.push(ImageBarrier::new(gtao_depth, Access::UNDEFINED, Access::DEPTH_ATTACHMENT));
        }
        image_barriers(device, cmd, &barriers);
        let sampled = |binding, image| DescriptorWrite::SampledImage { binding, image, sampler: &self.sampler };
        let depth =
            |binding| DescriptorWrite::SampledReadOnlyDepth { binding, image: &targets.depth, sampler: &self.sampler };
        let gtao_set = descriptors.allocate(&self.set_layout, "gtao set")?;
        // The input binding is not read by gtao.frag, but every binding of a set holds a descriptor.
        write_descriptors(device, gtao_set, &[depth(si::BINDING_AO_DEPTH), depth(si::BINDING_AO_INPUT)]);
        let denoise_set = descriptors.allocate(&self.set_layout, "gtao denoise set")?;
        write_descriptors(
            device,
            denoise_set,
            &[depth(si::BINDING_AO_DEPTH), sampled(si::BINDING_AO_INPUT, &targets.raw)],
        );
        let constants = AoParams {
            inverse_projection: params.projection.inverse().to_cols_array_2d(),
            params: [params.radius, params.pixels_per_unit, if params.orthographic { 1.0 } else { 0.0 }, FADE_START],
            layout: [targets.scale, 0, 0, 0],
        };
        // SAFETY: cmd is recording outside any rendering; the pipelines, sets and images live
        // until the frame completes (the targets are retired per frame slot).
        let draw = |pipeline: &Pipeline, set: vk::DescriptorSet, pass: FullScreenPass<'_>| unsafe {
            let extent = pass.depth.extent();
            let viewport = vk::Viewport {
                x: 0.0,
                y: 0.0,
                width: extent.width as f32,
                height: extent.height as f32,
                min_depth: 0.0,
                max_depth: 1.0,
            };
            let colour: Vec<_> = pass
                .colour
                .iter()
                .map(|(image, clear)| {
                    vk::RenderingAttachmentInfo::default()
                        .image_view(image.view())
                        .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                        .load_op(vk::AttachmentLoadOp::CLEAR)
                        .store_op(vk::AttachmentStoreOp::STORE)
                        .clear_value(vk::ClearValue { color: *clear })
                })
                .collect();
            // Tested read-only by a colour pass, or written (and then only written) by a depth copy.
            let depth_attachment = if pass.colour.is_some() {
                vk::RenderingAttachmentInfo::default()
                    .image_view(pass.depth.view())
                    .image_layout(vk::ImageLayout::DEPTH_READ_ONLY_OPTIMAL)
                    .load_op(vk::AttachmentLoadOp::LOAD)
                    .store_op(vk::AttachmentStoreOp::NONE)
            } else {
                vk::RenderingAttachmentInfo::default()
                    .image_view(pass.depth.view())
                    .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
                    .load_op(vk::AttachmentLoadOp::DONT_CARE)
                    .store_op(vk::AttachmentStoreOp::STORE)
            };
            let rendering = vk::RenderingInfo::default()
                .render_area(full_scissor(extent))
                .layer_count(1)
                .color_attachments(&colour)
                .depth_attachment(&depth_attachment);
            device.raw.cmd_begin_rendering(cmd, &rendering);
            device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, pipeline.raw());
            device.raw.cmd_set_viewport(cmd, 0, &[viewport]);
            device.raw.cmd_set_scissor(cmd, 0, &[full_scissor(extent)]);
            device.raw.cmd_bind_descriptor_sets(
                cmd,
                vk::PipelineBindPoint::GRAPHICS,
                self.layout.raw(),
                0,
                &[set],
                &[],
            );
            let bytes = bytemuck::bytes_of(&constants);
            device.raw.cmd_push_constants(cmd, self.layout.raw(), vk::ShaderStageFlags::FRAGMENT, 0, bytes);
            device.raw.cmd_draw(cmd, 3, 1, 0, 0);
            device.raw.cmd_end_rendering(cmd);
        };
        let gtao_depth = match &targets.gtao_depth {
            Some(gtao_depth) => {
                draw(&self.gtao_depth, gtao_set, FullScreenPass { colour: None, depth: gtao_depth });
                image_barriers(
                    device,
                    cmd,
                    &[ImageBarrier::new(gtao_depth, Access::DEPTH_ATTACHMENT, Access::DEPTH_READ)],
                );
                slot.time_mark(cmd, "gtao depth");
                gtao_depth
            }
            None => &targets.depth,
        };
        let background = vk::ClearColorValue { uint32: [0; 4] };
        draw(&self.gtao, gtao_set, FullScreenPass { colour: Some((&targets.raw, background)), depth: gtao_depth });
        image_barriers(
            device,
            cmd,
            &[ImageBarrier::new(&targets.raw, Access::COLOR_ATTACHMENT, Access::FRAGMENT_SAMPLED)],
        );
        slot.time_mark(cmd, "gtao");
        let open = vk::ClearColorValue { float32: [1.0, 0.0, 0.0, 0.0] };
        draw(
            &self.denoise,
            denoise_set,
            FullScreenPass { colour: Some((&targets.visibility, open)), depth: &targets.depth },
        );
        image_barriers(
            device,
            cmd,
            &[ImageBarrier::new(&targets.visibility, Access::COLOR_ATTACHMENT, Access::FRAGMENT_SAMPLED)],
        );
        self.rendered = Some(key);
        Ok(())
    }
}

/// The attachments of one full-screen pass: a colour target cleared to the given value and
/// written where `depth` holds a surface, or none and `depth` written.
struct FullScreenPass<'a> {
    colour: Option<(&'a Image, vk::ClearColorValue)>,
    depth: &'a Image,
}

/// What the occlusion of one frame is computed with.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AoSettings {
    pub projection: Mat4,
    /// World units within which geometry occludes.
    pub radius: f32,
    /// Pixels a world unit covers at view distance 1 (perspective) or anywhere (orthographic).
    pub pixels_per_unit: f32,
    pub orthographic: bool,
}

impl AoSettings {
    /// For `camera` drawing `height` pixels tall at `aspect`, occluding within `radius`.
    pub fn new(camera: &Camera, aspect: f32, height: u32, radius: f32) -> Self {
        let projection = camera.projection(aspect);
        // Clip y per view y (at distance 1 for perspective), times half the height in pixels.
        let pixels_per_unit = 0.5 * height as f32 * projection.y_axis.y;
        Self { projection, radius, pixels_per_unit, orthographic: camera.orthographic.is_some() }
    }
}

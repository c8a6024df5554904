//! Screen-space ambient occlusion of the environment light: the camera's depth pre-pass (drawn
//! by the forward pass, `PbrForwardPass::record_depth_prepass`), then GTAO over it
//! (`shaders/gtao.comp`) and a depth-aware 4×4 denoise (`shaders/gtao_denoise.comp`) into one
//! visibility per pixel that opaque draws multiply into their IBL. Recomputed only when the
//! camera, the target or what the draws show changed.

use std::sync::Arc;

use ash::vk;
use glam::Mat4;

use crate::gpu::barrier::{image_barriers, Access, ImageBarrier};
use crate::gpu::descriptors::{write_descriptors, DescriptorPool, DescriptorSetLayout, DescriptorWrite};
use crate::gpu::image::ImageView;
use crate::gpu::pipeline::{Pipeline, PipelineLayout};
use crate::gpu::{Device, Image, ImageDesc, Result, Sampler, SamplerDesc};
use crate::render::frame_targets::DEPTH_FORMAT;
use crate::render::shaders;
use crate::scene::Camera;
use crate::shader_interface as si;

/// GTAO's output per pixel: its visibility integral and the open one (a basic storage format).
const RAW_FORMAT: vk::Format = vk::Format::R16G16B16A16_SFLOAT;
/// The denoised visibility.
const VISIBILITY_FORMAT: vk::Format = vk::Format::R32_SFLOAT;
/// Where, as a fraction of the radius, occluders begin to fade out (none count at the radius).
const FADE_START: f32 = 0.8;

/// The ambient-occlusion images of one output size.
pub(crate) struct AoTargets {
    /// The depth pre-pass: one sample per pixel, reverse-Z like the forward pass.
    pub depth: Image,
    raw: Image,
    raw_storage: ImageView,
    /// The denoised visibility the forward pass reads (FRAGMENT_SAMPLED once computed).
    pub visibility: Image,
    visibility_storage: ImageView,
}

impl AoTargets {
    pub fn new(device: &Arc<Device>, extent: vk::Extent2D) -> Result<Self> {
        let (w, h) = (extent.width, extent.height);
        let depth = Image::new(
            device,
            ImageDesc::d2(w, h, DEPTH_FORMAT)
                .usage(vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT | vk::ImageUsageFlags::SAMPLED),
            "ambient occlusion depth",
        )?;
        let storage = |format: vk::Format, name: &str| -> Result<(Image, ImageView)> {
            let usage = vk::ImageUsageFlags::STORAGE | vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_SRC;
            let image = Image::new(device, ImageDesc::d2(w, h, format).usage(usage), name)?;
            let view = ImageView::new(
                device,
                &image,
                format,
                (0, 1),
                vk::ImageUsageFlags::STORAGE,
                &format!("{name} storage"),
            )?;
            Ok((image, view))
        };
        let (raw, raw_storage) = storage(RAW_FORMAT, "raw ambient occlusion")?;
        let (visibility, visibility_storage) = storage(VISIBILITY_FORMAT, "ambient occlusion")?;
        Ok(Self { depth, raw, raw_storage, visibility, visibility_storage })
    }
}

/// The push constants both passes read (shaders/include/gtao.glsl).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct AoParams {
    inverse_projection: [[f32; 4]; 4],
    params: [f32; 4],
}

pub(crate) struct AmbientOcclusionPass {
    set_layout: DescriptorSetLayout,
    layout: PipelineLayout,
    gtao: Pipeline,
    denoise: Pipeline,
    sampler: Sampler,
    /// What the visibility image last computed shows.
    rendered: Option<u64>,
    device: Arc<Device>,
}

impl AmbientOcclusionPass {
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let compute = vk::ShaderStageFlags::COMPUTE;
        let sampled = vk::DescriptorType::COMBINED_IMAGE_SAMPLER;
        let set_layout = DescriptorSetLayout::new(
            device,
            &[
                (si::BINDING_AO_DEPTH, sampled, compute),
                (si::BINDING_AO_INPUT, sampled, compute),
                (si::BINDING_AO_OUTPUT, vk::DescriptorType::STORAGE_IMAGE, compute),
            ],
            "ambient occlusion set layout",
        )?;
        let size = std::mem::size_of::<AoParams>() as u32;
        let layout = PipelineLayout::new(device, &[&set_layout], size, compute, "ambient occlusion layout")?;
        Ok(Self {
            gtao: Pipeline::compute(device, shaders::GTAO_COMP, &[], &layout, "gtao")?,
            denoise: Pipeline::compute(device, shaders::GTAO_DENOISE_COMP, &[], &layout, "gtao denoise")?,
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
        descriptors: &DescriptorPool,
        targets: &AoTargets,
        params: &AoSettings,
        key: u64,
    ) -> Result<()> {
        let device = &self.device;
        image_barriers(
            device,
            cmd,
            &[
                ImageBarrier::new(&targets.depth, Access::DEPTH_ATTACHMENT, Access::COMPUTE_SAMPLED),
                ImageBarrier::new(&targets.raw, Access::UNDEFINED, Access::COMPUTE_WRITE),
                ImageBarrier::new(&targets.visibility, Access::UNDEFINED, Access::COMPUTE_WRITE),
            ],
        );
        let gtao_set = descriptors.allocate(&self.set_layout, "gtao set")?;
        write_descriptors(
            device,
            gtao_set,
            &[
                DescriptorWrite::SampledImage {
                    binding: si::BINDING_AO_DEPTH,
                    image: &targets.depth,
                    sampler: &self.sampler,
                },
                // Not read by gtao.comp, but every binding of a set holds a descriptor.
                DescriptorWrite::SampledImage {
                    binding: si::BINDING_AO_INPUT,
                    image: &targets.depth,
                    sampler: &self.sampler,
                },
                DescriptorWrite::StorageView { binding: si::BINDING_AO_OUTPUT, view: &targets.raw_storage },
            ],
        );
        let denoise_set = descriptors.allocate(&self.set_layout, "gtao denoise set")?;
        write_descriptors(
            device,
            denoise_set,
            &[
                DescriptorWrite::SampledImage {
                    binding: si::BINDING_AO_DEPTH,
                    image: &targets.depth,
                    sampler: &self.sampler,
                },
                DescriptorWrite::SampledImage {
                    binding: si::BINDING_AO_INPUT,
                    image: &targets.raw,
                    sampler: &self.sampler,
                },
                DescriptorWrite::StorageView { binding: si::BINDING_AO_OUTPUT, view: &targets.visibility_storage },
            ],
        );
        let extent = targets.visibility.extent();
        let constants = AoParams {
            inverse_projection: params.projection.inverse().to_cols_array_2d(),
            params: [params.radius, params.pixels_per_unit, if params.orthographic { 1.0 } else { 0.0 }, FADE_START],
        };
        let groups = (extent.width.div_ceil(si::COMPUTE_TILE), extent.height.div_ceil(si::COMPUTE_TILE));
        // SAFETY: cmd is recording outside any rendering; the pipelines, sets and images live
        // until the frame completes (the targets are retired per frame slot).
        unsafe {
            let dispatch = |pipeline: &Pipeline, set: vk::DescriptorSet| {
                device.raw.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::COMPUTE, pipeline.raw());
                device.raw.cmd_bind_descriptor_sets(
                    cmd,
                    vk::PipelineBindPoint::COMPUTE,
                    self.layout.raw(),
                    0,
                    &[set],
                    &[],
                );
                device.raw.cmd_push_constants(
                    cmd,
                    self.layout.raw(),
                    vk::ShaderStageFlags::COMPUTE,
                    0,
                    bytemuck::bytes_of(&constants),
                );
                device.raw.cmd_dispatch(cmd, groups.0, groups.1, 1);
            };
            dispatch(&self.gtao, gtao_set);
            image_barriers(
                device,
                cmd,
                &[ImageBarrier::new(&targets.raw, Access::COMPUTE_WRITE, Access::COMPUTE_SAMPLED)],
            );
            dispatch(&self.denoise, denoise_set);
        }
        image_barriers(
            device,
            cmd,
            &[ImageBarrier::new(&targets.visibility, Access::COMPUTE_WRITE, Access::FRAGMENT_SAMPLED)],
        );
        self.rendered = Some(key);
        Ok(())
    }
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

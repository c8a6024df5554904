//! `Renderer`: owns the passes and the frame slots, and draws a `GpuScene` into a
//! `RenderTarget` the caller owns: deform (skinning/morphs, when the pose changed) → shadow
//! maps and the depth pre-pass with ambient occlusion (when what they show changed) →
//! pbr_forward → tonemap → the caller's overlay (`FrameHooks`), in that fixed order.

pub(crate) mod deform;
pub mod environment;
mod frame_data;
mod frame_queries;
mod frame_set;
pub mod frame_settings;
pub(crate) mod frame_targets;
pub mod gpu_scene;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod gpu_types;
pub mod handles;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod ibl;
pub(crate) mod material_table;
pub(crate) mod material_variant;
pub(crate) mod mipmaps;
pub(crate) mod passes;
mod prepare;
mod readback;
pub(crate) mod retired;
mod scene_assets;
mod scene_edit;
#[doc(hidden)] // internal: public for the project's own tests and tools, not a stable API
pub mod shaders;
pub(crate) mod shadows;
pub mod target;
pub(crate) mod texture_channels;
mod texture_upload;
pub(crate) mod textures;
pub mod uploader;

use std::sync::Arc;

use ash::vk;

use crate::gpu::descriptors::DescriptorSetLayout;
use crate::gpu::format::sample_count_flags;
use crate::gpu::upload::Uploader;
use crate::gpu::{
    Access, Device, Error, FrameSlot, FrameTiming, Image, ImageDesc, Result, Sampler, SamplerDesc, FRAMES_IN_FLIGHT,
};
use crate::scene::{Camera, Light, Scene};
use crate::settings::Tonemap;
use crate::shader_interface as si;
pub use environment::Environment;
pub use frame_settings::{FrameSettings, FrameStats, FrameView};
use frame_targets::FrameTargets;
pub use gpu_scene::GpuScene;
use gpu_types::GpuInstance;
pub use handles::{ColorSpace, InstanceHandle, LightHandle, MaterialHandle, MeshHandle, TextureHandle};
use passes::ambient_occlusion::{AmbientOcclusionPass, AoSettings};
use passes::pbr_forward::{clear_value, PbrForwardPass};
use passes::tonemap::TonemapPass;
use passes::FrameCtx;
pub use prepare::PipelinePlan;
pub use scene_edit::MaterialFactors;
use shadows::ShadowPass;
pub use target::{FrameHooks, OffscreenTarget, RenderTarget, SharedDepth};
pub use uploader::SceneUploader;

/// Draws `GpuScene`s into caller-owned targets: either submitting itself (`render`, for
/// headless use and simple programs) or recording into the caller's command buffer (`record`,
/// for engines that own the frame). Owns the pipelines, per-frame resources for
/// `FRAMES_IN_FLIGHT` frame slots and the environment lighting frames use.
pub struct Renderer {
    deform: deform::DeformPass,
    forward: PbrForwardPass,
    tonemap: TonemapPass,
    targets: Option<FrameTargets>,
    slots: Vec<FrameSlot>,
    frame_index: usize,
    /// GPU times of the frames completed and not yet taken.
    gpu_timings: Vec<FrameTiming>,
    last_frame: FrameStats,
    /// CPU milliseconds the last frame's recording took (planning, constants, commands).
    last_record_ms: f64,
    /// Per slot: frame targets replaced while that slot's frame was recorded.
    retired: Vec<Vec<FrameTargets>>,
    /// Per slot: shadow maps replaced while that slot's frame was recorded.
    retired_shadow_maps: Vec<Vec<shadows::ShadowMaps>>,
    shadows: ShadowPass,
    ambient_occlusion: AmbientOcclusionPass,
    /// KHR_materials_sheen's albedo LUT E(N·V, sheen roughness): independent of the
    /// environment, baked the first time a scene with a sheen material is drawn; a 1×1 zero
    /// LUT is bound until then.
    sheen_lut: Option<Arc<Image>>,
    no_sheen_lut: Image,
    /// Bound as the scene colour in frames without a transmissive draw (1×1 black).
    no_scene_color: Image,
    scene_color_sampler: Sampler,
    /// The IBL set the forward pass binds (the black placeholder when there is none).
    environment: Arc<Environment>,
    placeholder_environment: Arc<Environment>,
    uploader: SceneUploader,
    frame_layout: DescriptorSetLayout,
    device: Arc<Device>,
}

impl Renderer {
    /// A renderer on `device`. Pipelines are compiled on first use (one per sample count,
    /// BRDF and blend state), so the first frame of each kind takes longer.
    pub fn new(device: &Arc<Device>) -> Result<Self> {
        let frame_layout = frame_set::layout(device)?;
        let fragment = vk::ShaderStageFlags::FRAGMENT;
        let sampled = vk::DescriptorType::COMBINED_IMAGE_SAMPLER;
        // One sampled texture per material texture slot, bindings in `TextureSlot` order.
        let texture_bindings: Vec<_> =
            (0..si::MATERIAL_TEXTURE_COUNT).map(|i| (si::BINDING_BASE_COLOR_TEXTURE + i, sampled, fragment)).collect();
        let scene_layout = DescriptorSetLayout::new(device, &texture_bindings, "material set layout")?;
        let forward = PbrForwardPass::new(device, &frame_layout, &scene_layout)?;
        let tonemap = TonemapPass::new(device)?;
        let slots = (0..FRAMES_IN_FLIGHT).map(|i| FrameSlot::new(device, i)).collect::<Result<Vec<_>>>()?;
        let placeholder_environment = Arc::new(Environment::placeholder(device)?);
        let no_sheen_lut = Image::new(
            device,
            ImageDesc::d2(1, 1, ibl::brdf_lut::FORMAT)
                .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST),
            "no sheen LUT",
        )?;
        let mut uploader = Uploader::new(device);
        uploader.image(&no_sheen_lut, &[0u8; 4], Access::FRAGMENT_SAMPLED, "no sheen LUT")?;
        let no_scene_color = Image::new(
            device,
            ImageDesc::d2(1, 1, frame_targets::HDR_FORMAT)
                .usage(vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST),
            "no scene colour",
        )?;
        uploader.image(&no_scene_color, &[0u8; 8], Access::FRAGMENT_SAMPLED, "no scene colour")?;
        uploader.finish()?;
        Ok(Self {
            sheen_lut: None,
            no_sheen_lut,
            no_scene_color,
            scene_color_sampler: Sampler::new(device, SamplerDesc::trilinear_clamp(), "scene colour sampler")?,
            deform: deform::DeformPass::new(device)?,
            forward,
            tonemap,
            targets: None,
            slots,
            frame_index: 0,
            gpu_timings: Vec::new(),
            last_frame: FrameStats::default(),
            last_record_ms: 0.0,
            retired: (0..FRAMES_IN_FLIGHT).map(|_| Vec::new()).collect(),
            retired_shadow_maps: (0..FRAMES_IN_FLIGHT).map(|_| Vec::new()).collect(),
            shadows: ShadowPass::new(device, &scene_layout)?,
            ambient_occlusion: AmbientOcclusionPass::new(device)?,
            environment: placeholder_environment.clone(),
            placeholder_environment,
            uploader: SceneUploader {
                scene_layout: Arc::new(scene_layout),
                mipgen: Default::default(),
                device: device.clone(),
            },
            frame_layout,
            device: device.clone(),
        })
    }

    /// The device it renders on.
    pub fn device(&self) -> &Arc<Device> {
        &self.device
    }

    /// Lights subsequent frames with `environment` (image-based lighting), or with punctual
    /// lights only when `None`.
    pub fn set_environment(&mut self, environment: Option<Arc<Environment>>) {
        self.environment = environment.unwrap_or_else(|| self.placeholder_environment.clone());
    }

    /// The environment subsequent frames are lit by (`None`: punctual lights only).
    pub fn environment(&self) -> Option<Arc<Environment>> {
        self.environment.enabled.then(|| self.environment.clone())
    }

    /// Bakes an environment panorama into the IBL set (compute; waits for the GPU).
    pub fn bake_environment(&self, image: &crate::scene::environment::EnvironmentImage) -> Result<Environment> {
        Environment::bake(&self.device, image)
    }

    /// The supported sample count nearest to `requested` (ties go to the larger count).
    pub fn supported_sample_count(&self, requested: u32) -> u32 {
        let supported = self.device.info.color_sample_counts;
        let mut best: u32 = 1;
        for candidate in [1u32, 2, 4, 8, 16, 32, 64] {
            let flags = sample_count_flags(candidate).expect("powers of two up to 64 are sample counts");
            if supported.contains(flags) && candidate.abs_diff(requested) <= best.abs_diff(requested) {
                best = candidate;
            }
        }
        best
    }

    /// An empty live scene, filled through `GpuScene::add_mesh`, `add_material`,
    /// `add_instance`, … .
    pub fn create_scene(&self) -> Result<GpuScene> {
        GpuScene::empty(&self.uploader)
    }

    /// Uploads a scene (vertex/index buffers, textures, the material table); waits for it.
    pub fn upload(&self, scene: &Scene) -> Result<GpuScene> {
        self.uploader.upload(scene)
    }

    /// Like `upload`, but frees each decoded image as soon as it is on the GPU.
    pub fn upload_consuming(&self, scene: Scene) -> Result<GpuScene> {
        self.uploader.upload_consuming(scene)
    }

    /// An uploader for another thread.
    pub fn uploader(&self) -> SceneUploader {
        self.uploader.clone()
    }

    /// Records and submits one frame into `target`. Returns once submitted; the slot's previous
    /// frame (FRAMES_IN_FLIGHT ago) is waited for first.
    pub fn render(
        &mut self,
        scene: &GpuScene,
        camera: &Camera,
        lights: &[Light],
        settings: &FrameSettings,
        target: &RenderTarget,
    ) -> Result<()> {
        self.render_with(scene, camera, lights, settings, target, FrameHooks::default()).map(|_| ())
    }

    /// `render` into a target someone else synchronizes (a swapchain image), optionally with
    /// an overlay on top. Returns the submission's timeline value.
    pub fn render_with(
        &mut self,
        scene: &GpuScene,
        camera: &Camera,
        lights: &[Light],
        settings: &FrameSettings,
        target: &RenderTarget,
        mut hooks: FrameHooks<'_>,
    ) -> Result<u64> {
        let samples = self.check(lights, settings)?;
        let (slot_index, cmd) = self.begin_slot()?;
        let view = FrameView { camera, lights, settings };
        self.record_passes(cmd, slot_index, scene, &view, target, samples, hooks.overlay.take(), true)?;
        // The target is first written by the tone-map pass (colour attachment output).
        let waits: Vec<_> = hooks
            .wait
            .iter()
            .map(|&s| {
                vk::SemaphoreSubmitInfo::default()
                    .semaphore(s)
                    .stage_mask(vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT)
            })
            .collect();
        let signals: Vec<_> = hooks
            .signal
            .iter()
            .map(|&s| vk::SemaphoreSubmitInfo::default().semaphore(s).stage_mask(vk::PipelineStageFlags2::ALL_COMMANDS))
            .collect();
        self.submit_slot(slot_index, &waits, &signals)
    }

    /// Records one frame's passes (deformation, forward, tone mapping) into `cmd`, a command
    /// buffer the caller owns, begins, ends and submits; nothing is submitted or waited for
    /// here. The target goes from its `initial_access` to its `final_access`.
    ///
    /// `frame` (below `FRAMES_IN_FLIGHT`) picks the per-frame resources (constants ring,
    /// descriptor sets) this frame uses. The caller guarantees that the GPU has finished the
    /// frame last recorded with the same `frame` before this call, that frames are submitted
    /// to the device's queue in the order they were recorded, and that the scene (and any
    /// environment) outlives the frames that draw it.
    pub fn record(
        &mut self,
        cmd: vk::CommandBuffer,
        frame: usize,
        scene: &GpuScene,
        view: &FrameView<'_>,
        target: &RenderTarget,
    ) -> Result<()> {
        if frame >= FRAMES_IN_FLIGHT {
            return Err(Error::Unsupported(format!("frame slot {frame} is not below {FRAMES_IN_FLIGHT}")));
        }
        let samples = self.check(view.lights, view.settings)?;
        // A frame Glint itself submitted with this slot is waited for; the caller's are the
        // caller's to have waited for.
        self.slots[frame].begin_external(&self.device)?;
        self.retired[frame].clear();
        self.retired_shadow_maps[frame].clear();
        self.record_passes(cmd, frame, scene, view, target, samples, None, false)
    }

    /// The sample count `settings.msaa` stands for, after checking what a frame cannot draw.
    fn check(&self, lights: &[Light], settings: &FrameSettings) -> Result<vk::SampleCountFlags> {
        let samples = sample_count_flags(settings.msaa)
            .filter(|s| self.device.info.color_sample_counts.contains(*s))
            .ok_or(Error::UnsupportedSampleCount { requested: settings.msaa })?;
        let max = frame_data::max_lights(&self.device.info);
        if lights.len() > max {
            return Err(Error::TooManyLights { count: lights.len(), max });
        }
        Ok(samples)
    }

    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn record_passes<'o>(
        &mut self,
        cmd: vk::CommandBuffer,
        slot_index: usize,
        scene: &GpuScene,
        view: &FrameView<'_>,
        target: &RenderTarget,
        samples: vk::SampleCountFlags,
        overlay: Option<&'o mut (dyn FnMut(vk::CommandBuffer, &RenderTarget) -> Result<()> + 'o)>,
        timed: bool,
    ) -> Result<()> {
        let started = std::time::Instant::now();
        let FrameView { camera, lights, settings } = *view;
        // Without SSAO its resolution does not matter: the targets keep theirs.
        let ao_scale = match &self.targets {
            Some(t) if !settings.ssao => t.ao_scale,
            _ => settings.ssao_resolution.scale(target.extent.width, target.extent.height),
        };
        if !self.targets.as_ref().is_some_and(|t| t.matches(target.extent, samples, ao_scale)) {
            // The old targets may still be read by frames in flight: they are kept until this
            // slot comes round again (and then destroyed through the deletion queue).
            let old = self.targets.replace(FrameTargets::new(&self.device, target.extent, samples, ao_scale)?);
            self.retired[slot_index].extend(old);
            self.ambient_occlusion.invalidate();
        }
        scene.begin_frame(slot_index);
        if self.sheen_lut.is_none() && scene.uses_features(si::MATERIAL_FEATURE_SHEEN) {
            let lut =
                ibl::brdf_lut::bake_lut(&self.device, shaders::SHEEN_LUT_COMP, &[], si::SHEEN_LUT_SIZE, "sheen LUT")?;
            self.sheen_lut = Some(Arc::new(lut));
        }
        let aspect = target.extent.width as f32 / target.extent.height as f32;
        let shadow_plan = frame_data::shadow_plan(lights, camera, settings, aspect, scene);
        let uniforms = frame_data::uniforms(camera, lights, settings, &self.environment, aspect, &shadow_plan);
        let view_proj = camera.projection(aspect) * camera.view();
        let extras = self.frame_extras(lights, settings, &shadow_plan);
        let gpu_lights = frame_data::lights(lights, &shadow_plan);
        self.shadows.prepare(&shadow_plan, settings.shadow_size, &mut self.retired_shadow_maps[slot_index])?;
        let slot = &mut self.slots[slot_index];
        let [(uniform_offset, uniform_size), (light_offset, light_size), (shadow_offset, shadow_size)] =
            frame_data::push_records(&mut slot.ring, &self.device.info, &uniforms, &gpu_lights, &shadow_plan)?;
        let plan = prepare::visible_draws(scene, camera.view(), view_proj, settings);
        let targets = self.targets.as_mut().expect("frame targets were created above");
        if plan.transmissive_from.is_some() {
            targets.ensure_scene_color(&self.device)?;
        }
        let ssao = extras.ssao;
        if ssao {
            targets.ensure_ambient_occlusion(&self.device)?;
        }
        let scene_color = targets.scene_color.as_ref().filter(|_| plan.transmissive_from.is_some());
        let ao_targets = targets.ambient_occlusion.as_ref().filter(|_| ssao);
        // The visible instances' records, written straight into the mapped ring.
        let record_size = std::mem::size_of::<GpuInstance>();
        let (instance_offset, _, destination) = slot.ring.reserve(plan.order.len().max(1) * record_size)?;
        for (chunk, &i) in destination.chunks_exact_mut(record_size).zip(&plan.order) {
            let draw = &scene.draws[i];
            chunk.copy_from_slice(bytemuck::bytes_of(&GpuInstance::new(draw.transform, draw.material as u32)));
        }
        let frame_set = slot.descriptors.allocate(&self.frame_layout, "frame set")?;
        frame_set::write(
            &self.device,
            frame_set,
            &frame_set::FrameSetData {
                ring: &slot.ring.buffer,
                uniforms: (uniform_offset, uniform_size),
                lights: (light_offset, light_size),
                materials: scene.material_table.buffer(),
                environment: &self.environment,
                brdf: settings.brdf,
                sheen_lut: self.sheen_lut.as_deref().unwrap_or(&self.no_sheen_lut),
                scene_color: scene_color.unwrap_or(&self.no_scene_color),
                scene_color_sampler: &self.scene_color_sampler,
                shadow_maps: self.shadows.image(!shadow_plan.views.is_empty()),
                shadow_sampler: &self.shadows.sampler,
                shadows: (shadow_offset, shadow_size),
                // Not read by pipelines without SSAO.
                ambient_occlusion: ao_targets.map_or(&self.no_scene_color, |t| &t.visibility),
                ambient_occlusion_sampler: self.ambient_occlusion.sampler(),
            },
        );

        if timed {
            slot.time_begin(cmd);
        }
        // Posed vertices and edited material rows change what the shadow maps show.
        let rows_edited = scene.pending_update_bytes() > 0;
        scene.material_table.record_update(cmd, &mut slot.ring)?;
        let jobs = scene.take_deform_jobs();
        self.deform.record(cmd, slot, &jobs)?;
        let dirty = rows_edited || !jobs.is_empty();
        drop(jobs);
        slot.time_mark(cmd, "scene updates");
        let frame = self.frame_index as u64;
        let layers = shadow_plan.views.iter().map(|v| v.view_proj);
        let key = shadows::content_key(layers, settings.shadow_size, scene, dirty, frame);
        let shadows_rendered = self.shadows.record(cmd, slot, scene, &shadow_plan, settings.shadow_size, key)?;
        slot.time_mark(cmd, "shadow maps");
        let targets = self.targets.as_ref().expect("frame targets were created above");
        let ctx = FrameCtx {
            cmd,
            descriptors: &slot.descriptors,
            extent: target.extent,
            instances: Some((slot.ring.buffer.raw(), instance_offset)),
        };
        let mut ssao_computed = false;
        if let Some(ao) = targets.ambient_occlusion.as_ref().filter(|_| ssao) {
            let radius = frame_data::ssao_radius(settings, scene);
            let key = frame_data::ssao_key(view_proj, target.extent, radius, scene, dirty, frame);
            if self.ambient_occlusion.stale(key) {
                self.forward.record_depth_prepass(&ctx, &ao.depth, scene, frame_set, &plan)?;
                slot.time_mark(cmd, "depth pre-pass");
                let params = AoSettings::new(camera, aspect, target.extent.height, radius);
                self.ambient_occlusion.record(cmd, slot, ao, &params, key)?;
                slot.time_mark(cmd, "ao denoise");
                ssao_computed = true;
            }
        }
        let clear = clear_value(settings.background, settings.exposure);
        self.forward.record(
            &ctx,
            targets,
            target.depth.as_ref(),
            scene,
            frame_set,
            &plan,
            settings.brdf,
            clear,
            extras,
            targets.scene_color.as_ref().filter(|_| plan.transmissive_from.is_some()),
        )?;
        slot.time_mark(cmd, "forward");
        self.last_frame = FrameStats {
            draw_calls: plan.batches.len(),
            objects: plan.order.len(),
            culled: scene.draws.len() - plan.order.len(),
            shadow_layers_rendered: if shadows_rendered { shadow_plan.views.len() } else { 0 },
            ssao_computed,
        };
        // Material data views show values as authored: no tone curve.
        let tonemap = if settings.debug_view.is_data() { Tonemap::Linear } else { settings.tonemap };
        if let Some(overlay) = overlay {
            let drawn = RenderTarget { final_access: Access::COLOR_ATTACHMENT, ..*target };
            self.tonemap.record(&ctx, &targets.hdr, &drawn, tonemap)?;
            slot.time_mark(cmd, "tone map");
            overlay(cmd, &drawn)?;
            let to_final = crate::gpu::ImageBarrier {
                image: target.image,
                aspect: vk::ImageAspectFlags::COLOR,
                from: Access::COLOR_ATTACHMENT,
                to: target.final_access,
                mips: (0, 1),
            };
            crate::gpu::barrier::image_barriers(&self.device, cmd, &[to_final]);
        } else {
            self.tonemap.record(&ctx, &targets.hdr, target, tonemap)?;
            slot.time_mark(cmd, "tone map");
        }
        if timed {
            slot.time_end(cmd);
        }
        self.last_record_ms = started.elapsed().as_secs_f64() * 1e3;
        Ok(())
    }
}

// The viewer's loader thread uploads while the render thread draws.
const _: () = {
    const fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<SceneUploader>();
    assert_send_sync::<Environment>();
};

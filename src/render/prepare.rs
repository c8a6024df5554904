//! What a frame decides before recording (the draws in view, what it draws besides them), and
//! `Renderer::prepare`, which creates that frame's pipelines ahead of it.

use ash::vk;
use glam::Mat4;

use super::frame_data;
use super::gpu_scene::GpuScene;
use super::material_variant::MaterialShading;
use super::passes::draw_plan::DrawPlan;
use super::passes::pbr_forward::Extras;
use super::shadows::ShadowPlan;
use super::{FrameSettings, FrameView, Renderer};
use crate::gpu::Result;
use crate::scene::bounds::Aabb;
use crate::scene::frustum::Frustum;
use crate::scene::{Light, Scene};
use crate::settings::{BrdfVariant, DebugView};

impl Renderer {
    /// Creates the shading pipelines that a frame of `scene`, seen as `view` on a target of
    /// `extent`, draws with (one per kind of material in view, and the skybox's and ground's
    /// where it has them), so that the frame does not stop to compile them. Optional: a frame
    /// creates whatever pipelines it lacks.
    ///
    /// Compiling is the largest transient allocation of a start: an application that calls this
    /// before its first frame can hand the compiler's freed scratch memory back to the OS
    /// (`malloc_trim` with glibc) before the frame's targets are allocated.
    pub fn prepare(&mut self, scene: &GpuScene, view: &FrameView<'_>, extent: vk::Extent2D) -> Result<()> {
        let (samples, extras) = self.frame_shape(view, extent, || scene.bounds())?;
        let FrameView { camera, settings, .. } = *view;
        let aspect = extent.width as f32 / extent.height as f32;
        let plan = visible_draws(scene, camera.view(), camera.projection(aspect) * camera.view(), settings);
        self.forward.prepare(samples, scene, &plan, settings.brdf, extras)
    }

    /// What `prepare` decides, for `scene` before it is uploaded: the pipelines a frame of it
    /// seen as `view` on a target of `extent` draws with, for every material an instance uses
    /// (culling is not known yet). Cheap; `prepare_planned` then creates them, which a caller can
    /// do while another thread uploads the scene (`SceneUploader`).
    pub fn plan_pipelines(&self, scene: &Scene, view: &FrameView<'_>, extent: vk::Extent2D) -> Result<PipelinePlan> {
        let (samples, extras) = self.frame_shape(view, extent, || scene.bounds())?;
        let mut shadings: Vec<MaterialShading> = Vec::new();
        for instance in &scene.instances {
            let shading = scene
                .materials
                .get(instance.material)
                .map_or_else(|| MaterialShading::of(&crate::scene::Material::default()), MaterialShading::of);
            if !shadings.contains(&shading) {
                shadings.push(shading);
            }
        }
        Ok(PipelinePlan { samples, brdf: view.settings.brdf, extras, shadings })
    }

    /// What selects a frame's pipelines besides its draws: its sample count and its extras,
    /// for a scene of `bounds` (asked only where the frame has shadows).
    fn frame_shape(
        &self,
        view: &FrameView<'_>,
        extent: vk::Extent2D,
        bounds: impl FnOnce() -> Aabb,
    ) -> Result<(vk::SampleCountFlags, Extras)> {
        let FrameView { camera, lights, settings } = *view;
        let samples = self.check(lights, settings)?;
        let aspect = extent.width as f32 / extent.height as f32;
        let shadow_plan = frame_data::shadow_plan_of(lights, camera, settings, aspect, bounds);
        Ok((samples, self.frame_extras(lights, settings, &shadow_plan)))
    }

    /// Creates the pipelines of `plan` (see `plan_pipelines`) that this renderer lacks.
    pub fn prepare_planned(&mut self, plan: &PipelinePlan) -> Result<()> {
        self.forward.prepare_shadings(plan.samples, &plan.shadings, plan.brdf, plan.extras)
    }

    /// What a frame draws besides the scene's draws.
    pub(super) fn frame_extras(&self, lights: &[Light], settings: &FrameSettings, shadow_plan: &ShadowPlan) -> Extras {
        Extras {
            skybox: self.environment.enabled && settings.skybox.is_some(),
            ibl: self.environment.enabled,
            shadows: !shadow_plan.views.is_empty(),
            ground: shadow_plan.ground.is_some(),
            // The occlusion dims only the environment light (and shows in its debug view).
            ssao: settings.ssao && (self.environment.enabled || settings.debug_view == DebugView::AmbientOcclusion),
            light_kinds: frame_data::light_kinds(lights),
            debug_views: settings.debug_view != DebugView::None,
        }
    }
}

/// The pipelines a frame of a scene not uploaded yet will draw with (`Renderer::plan_pipelines`).
pub struct PipelinePlan {
    samples: vk::SampleCountFlags,
    brdf: BrdfVariant,
    extras: Extras,
    shadings: Vec<MaterialShading>,
}

/// The draws a frame records, culled to the view frustum where the settings ask.
pub(super) fn visible_draws(scene: &GpuScene, view: Mat4, view_proj: Mat4, settings: &FrameSettings) -> DrawPlan {
    let frustum = settings.frustum_culling.then(|| Frustum::from_view_proj(view_proj));
    DrawPlan::new(scene, view, frustum.as_ref(), settings.instancing)
}

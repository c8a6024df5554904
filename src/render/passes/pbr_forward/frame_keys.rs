//! What selects the forward pipelines of one frame: what it draws besides the scene (`Extras`)
//! and a key per kind of material drawn (`FrameKeys`).

use ash::vk;

use super::variants::PipelineKey;
use crate::render::gpu_scene::{Draw, GpuScene};
use crate::render::material_variant::{MaterialShading, MaterialVariant};
use crate::render::passes::draw_plan::DrawPlan;
use crate::settings::BrdfVariant;
use crate::shader_interface as si;

/// What a frame draws besides the scene: the skybox, IBL, shadows, the contact-shadow ground
/// and the screen-space ambient occlusion it reads.
#[derive(Clone, Copy, Debug)]
pub struct Extras {
    pub skybox: bool,
    pub ibl: bool,
    pub shadows: bool,
    pub ground: bool,
    pub ssao: bool,
    /// `LIGHT_KIND_*` bits of the frame's lights.
    pub light_kinds: u32,
    /// Whether the frame shows a debug view.
    pub debug_views: bool,
}

const TRANSMISSIVE_FEATURES: u32 = si::MATERIAL_FEATURE_TRANSMISSION | si::MATERIAL_FEATURE_DIFFUSE_TRANSMISSION;

/// What `draw` is shaded with, as its material slot recorded it.
fn shading_of(draw: &Draw) -> MaterialShading {
    MaterialShading { variant: draw.variant, blend: draw.blend, alpha_masked: draw.alpha_masked }
}

/// The pipelines one frame draws with: a variant per material kind in the plan, and the
/// skybox's and ground's where the frame has them.
pub(super) struct FrameKeys {
    /// What every draw shares: the frame's sample count, BRDF and lighting.
    pub frame: PipelineKey,
    pub materials: Vec<PipelineKey>,
    pub skybox: Option<PipelineKey>,
    pub ground: Option<PipelineKey>,
}

impl FrameKeys {
    /// The keys of `plan`'s batches.
    pub fn new(
        samples: vk::SampleCountFlags,
        scene: &GpuScene,
        plan: &DrawPlan,
        brdf: BrdfVariant,
        extras: Extras,
    ) -> Self {
        let drawn = plan.batches.iter().map(|batch| shading_of(&scene.draws[plan.order[batch.first as usize]]));
        Self::of_shadings(samples, drawn, brdf, extras)
    }

    pub fn of_shadings(
        samples: vk::SampleCountFlags,
        shadings: impl Iterator<Item = MaterialShading>,
        brdf: BrdfVariant,
        extras: Extras,
    ) -> Self {
        let Extras { skybox, ibl, shadows, ground, ssao, light_kinds, debug_views } = extras;
        let frame = PipelineKey {
            samples,
            brdf,
            blend: false,
            skybox: false,
            ground: false,
            ibl,
            shadows,
            ssao,
            material: MaterialVariant::default(),
            alpha_test: false,
            light_kinds,
            debug_views,
        };
        let mut keys = Self { frame, materials: Vec::new(), skybox: None, ground: None };
        for shading in shadings {
            let key = keys.shaded(shading);
            if !keys.materials.contains(&key) {
                keys.materials.push(key);
            }
        }
        let scene_only = PipelineKey { light_kinds: 0, debug_views: false, ..frame };
        keys.skybox = skybox.then_some(PipelineKey { skybox: true, ..scene_only });
        keys.ground = ground.then_some(PipelineKey { ground: true, ..scene_only });
        keys
    }

    /// The pipeline `draw` is shaded with.
    pub fn of(&self, draw: &Draw) -> PipelineKey {
        self.shaded(shading_of(draw))
    }

    fn shaded(&self, shading: MaterialShading) -> PipelineKey {
        let MaterialShading { variant, blend, alpha_masked } = shading;
        // Transmissive variants keep the debug views' switch: without it lavapipe (Mesa 22.3)
        // overruns a stack buffer while compiling them (a crash, not an error).
        let transmissive = variant.features & TRANSMISSIVE_FEATURES != 0;
        PipelineKey {
            blend,
            material: if alpha_masked { variant.alpha_tested() } else { variant },
            alpha_test: alpha_masked,
            debug_views: self.frame.debug_views || transmissive,
            ..self.frame
        }
    }

    pub fn all(&self) -> Vec<PipelineKey> {
        self.materials.iter().copied().chain(self.skybox).chain(self.ground).collect()
    }
}

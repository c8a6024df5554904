//! What the caller chooses per frame (`FrameSettings`, `FrameView`) and what a frame reports
//! back (`FrameStats`).

use glam::Vec3;

use crate::scene::{Camera, Light};
use crate::settings::{BrdfVariant, SsaoResolution, Tonemap};

/// Per-frame choices that are not part of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameSettings {
    /// The BRDF the forward pass evaluates.
    pub brdf: BrdfVariant,
    /// The display transform after exposure.
    pub tonemap: Tonemap,
    /// Linear multiplier applied to radiance before tone mapping.
    pub exposure: f32,
    /// Background radiance (linear); `None` is transparent (alpha = coverage).
    pub background: Option<Vec3>,
    /// Samples per pixel; must be one `Renderer::supported_sample_count` accepts.
    pub msaa: u32,
    /// Scale of the image-based lighting (when an environment is set).
    pub environment_intensity: f32,
    /// Fdez-Agüera multiple-scattering energy compensation for the IBL specular term.
    pub multiscatter: bool,
    /// Rotation of the environment about +Y, degrees.
    pub environment_rotation_deg: f32,
    /// Draw the environment as the background, blurred to this roughness (0 = sharp); `None`
    /// uses `background`. Ignored without an environment.
    pub skybox: Option<f32>,
    /// Show one shading term instead of the final image.
    pub debug_view: crate::settings::DebugView,
    /// Skip the draws whose world bounds lie outside the view (on the CPU, before recording).
    pub frustum_culling: bool,
    /// Draw runs of consecutive objects with the same mesh and material as one instanced draw.
    pub instancing: bool,
    /// Every punctual light casts shadows (cascaded for directional lights, one map for a spot
    /// light, six for a point light) from the scene's opaque, masked and blended objects.
    pub shadows: bool,
    /// Edge of each shadow map in texels.
    pub shadow_size: u32,
    /// A contact shadow on a ground plane at the bottom of the scene's bounds, as dark as this
    /// (0–1), cast straight down; the ground is transparent elsewhere. `None`: no ground.
    pub ground: Option<f32>,
    /// Screen-space ambient occlusion (GTAO) of the environment light, with the material's
    /// occlusion texture: the smaller of the two dims the diffuse and specular IBL.
    pub ssao: bool,
    /// Distance within which geometry occludes, world units; `None`: a tenth of the scene's
    /// bounding radius.
    pub ssao_radius: Option<f32>,
    /// The resolution the occlusion is computed at (the visibility is per pixel either way).
    pub ssao_resolution: SsaoResolution,
}

/// What one frame shows: the camera, the lights and the per-frame settings.
#[derive(Clone, Copy, Debug)]
pub struct FrameView<'a> {
    /// Where the frame is seen from (its aspect ratio comes from the target).
    pub camera: &'a Camera,
    /// The punctual lights of the frame (at most `MAX_LIGHTS`), e.g. `GpuScene::lights()`.
    pub lights: &'a [Light],
    /// Everything else the caller chooses per frame.
    pub settings: &'a FrameSettings,
}

/// What the last recorded frame drew.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameStats {
    /// Draw calls of the forward pass (instanced runs count once; the skybox not counted).
    pub draw_calls: usize,
    /// Objects (mesh instances) drawn.
    pub objects: usize,
    /// Objects left out by frustum culling.
    pub culled: usize,
    /// Shadow-map layers rendered (0 when the maps already showed this frame's lights and
    /// casters).
    pub shadow_layers_rendered: usize,
    /// Whether the ambient occlusion was computed (false when off, or when the last one still
    /// showed this frame's camera and draws).
    pub ssao_computed: bool,
}

impl Default for FrameSettings {
    fn default() -> Self {
        Self {
            brdf: BrdfVariant::Khronos,
            tonemap: Tonemap::Neutral,
            exposure: 1.0,
            background: None,
            msaa: 4,
            environment_intensity: 1.0,
            multiscatter: true,
            environment_rotation_deg: 0.0,
            skybox: None,
            debug_view: crate::settings::DebugView::None,
            frustum_culling: true,
            instancing: true,
            shadows: true,
            shadow_size: crate::shader_interface::DEFAULT_SHADOW_SIZE,
            ground: None,
            ssao: true,
            ssao_radius: None,
            ssao_resolution: SsaoResolution::Auto,
        }
    }
}

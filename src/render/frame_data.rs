//! The per-frame constants the forward pass reads: `FrameUniforms` and the lights' records,
//! from the camera, the settings, the environment and the frame's shadow plan.

use super::environment::Environment;
use super::gpu_scene::GpuScene;
use super::gpu_types::{shader_light_kind, FrameUniforms, GpuLight};
use super::shadows::{ShadowPlan, CASCADE_BLEND};
use super::FrameSettings;
use crate::scene::bounds::Aabb;
use crate::scene::{Camera, Light};
use crate::shader_interface as si;

pub(crate) fn uniforms(
    camera: &Camera,
    lights: &[Light],
    settings: &FrameSettings,
    environment: &Environment,
    aspect: f32,
    shadows: &ShadowPlan,
) -> FrameUniforms {
    let view_proj = camera.projection(aspect) * camera.view();
    let rotation = settings.environment_rotation_deg.to_radians();
    let prefiltered_max_lod = (environment.prefiltered.desc.mip_levels - 1) as f32;
    let skybox_lod = settings.skybox.unwrap_or(0.0).clamp(0.0, 1.0) * prefiltered_max_lod;
    let forward = (camera.target - camera.eye).normalize_or(glam::Vec3::NEG_Z);
    FrameUniforms {
        view_proj: view_proj.to_cols_array_2d(),
        camera_position: camera.eye.extend(1.0).to_array(),
        light_count: lights.len() as u32,
        exposure: settings.exposure,
        environment_intensity: settings.environment_intensity,
        ibl_flags: if environment.enabled {
            si::IBL_ENABLED | if settings.multiscatter { si::IBL_MULTISCATTER } else { 0 }
        } else {
            0
        },
        inverse_view_proj: view_proj.inverse().to_cols_array_2d(),
        environment_rotation: [rotation.cos(), rotation.sin(), skybox_lod, 0.0],
        debug_view: settings.debug_view.shader_id(),
        cascade_count: shadows.cascades,
        cascade_blend: CASCADE_BLEND,
        _pad0: 0,
        camera_forward: forward.extend(0.0).to_array(),
        cascade_splits: shadows.splits,
        ground_plane: shadows.ground.map_or([0.0; 4], |(plane, _)| plane),
        ground_layer: shadows.ground.map_or(0, |(_, layer)| layer),
        ground_strength: settings.ground.unwrap_or(0.0).clamp(0.0, 1.0),
        first_point_light: count_kinds(lights, |k| k < si::LIGHT_POINT),
        first_spot_light: count_kinds(lights, |k| k < si::LIGHT_SPOT),
    }
}

fn count_kinds(lights: &[Light], keep: impl Fn(u32) -> bool) -> u32 {
    lights.iter().filter(|l| keep(shader_light_kind(&l.kind))).count() as u32
}

/// The `LIGHT_KIND_*` bits of the kinds among `lights` (the forward pipelines' `SPEC_LIGHT_KINDS`).
pub(crate) fn light_kinds(lights: &[Light]) -> u32 {
    lights.iter().fold(0, |bits, l| bits | 1 << shader_light_kind(&l.kind))
}

/// The frame's shadow-map layers: for the lights when shadows are on, and for the ground.
pub(crate) fn shadow_plan(
    lights: &[Light],
    camera: &Camera,
    settings: &FrameSettings,
    aspect: f32,
    scene: &GpuScene,
) -> ShadowPlan {
    shadow_plan_of(lights, camera, settings, aspect, || scene.bounds())
}

/// `shadow_plan` for a scene of `bounds` (asked only where the frame has shadows).
pub(crate) fn shadow_plan_of(
    lights: &[Light],
    camera: &Camera,
    settings: &FrameSettings,
    aspect: f32,
    bounds: impl FnOnce() -> Aabb,
) -> ShadowPlan {
    let ground = settings.ground.is_some();
    let light_shadows = settings.shadows && !lights.is_empty();
    if !light_shadows && !ground {
        return ShadowPlan { first_layer: vec![si::SHADOW_NONE; lights.len()], ..Default::default() };
    }
    ShadowPlan::new(lights, settings.shadows, camera, aspect, &bounds(), settings.shadow_size, ground)
}

/// The distance within which geometry occludes: as chosen, or a tenth of the scene's bounding
/// radius (a scale-free default: glTF scenes range from millimetres to kilometres).
pub(crate) fn ssao_radius(settings: &FrameSettings, scene: &GpuScene) -> f32 {
    settings.ssao_radius.unwrap_or_else(|| {
        let bounds = scene.bounds();
        if bounds.is_empty() {
            1.0
        } else {
            0.1 * 0.5 * (bounds.max - bounds.min).length()
        }
    })
}

/// What the ambient occlusion of a frame shows, as one number: the camera, the target's size,
/// the radius and the draws (see `shadows::content_key`).
pub(crate) fn ssao_key(
    view_proj: glam::Mat4,
    extent: ash::vk::Extent2D,
    radius: f32,
    scene: &GpuScene,
    dirty: bool,
    frame: u64,
) -> u64 {
    use std::hash::{Hash, Hasher};
    let content = super::shadows::content_key(std::iter::once(view_proj), extent.width, scene, dirty, frame);
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (content, extent.height, radius.to_bits()).hash(&mut h);
    h.finish()
}

/// The most lights a frame may have: `MAX_LIGHTS`, or fewer where the device's largest
/// uniform-buffer binding cannot hold as many (they are one binding).
pub(crate) fn max_lights(device: &crate::gpu::DeviceInfo) -> usize {
    (si::MAX_LIGHTS as usize).min(device.max_uniform_buffer_range as usize / std::mem::size_of::<GpuLight>())
}

/// Writes the frame's uniforms, lights and shadow layers into its ring; returns their (offset,
/// size) ranges. The lights and layers are bound at their uniform blocks' declared sizes (the
/// device's largest binding where that is smaller), of which only the first records are set.
pub(crate) fn push_records(
    ring: &mut crate::gpu::frame::FrameRing,
    device: &crate::gpu::DeviceInfo,
    uniforms: &FrameUniforms,
    lights: &[GpuLight],
    shadows: &ShadowPlan,
) -> crate::gpu::Result<[(u64, u64); 3]> {
    let uniforms = ring.push(bytemuck::bytes_of(uniforms))?;
    let lights = ring.push_block(bytemuck::cast_slice(lights), max_lights(device) * std::mem::size_of::<GpuLight>())?;
    let layer_bytes = si::MAX_SHADOW_LAYERS as usize * std::mem::size_of::<super::gpu_types::GpuShadow>();
    let shadows = ring.push_block(bytemuck::cast_slice(&shadows.records()), layer_bytes)?;
    Ok([uniforms, lights, shadows])
}

/// The lights' GPU records, each with its first shadow-map layer, sorted by kind (stably:
/// directional, point, spot) so that the forward shader loops over each kind's run apart.
pub(crate) fn lights(lights: &[Light], shadows: &ShadowPlan) -> Vec<GpuLight> {
    let mut records: Vec<GpuLight> = lights
        .iter()
        .zip(shadows.first_layer.iter().chain(std::iter::repeat(&si::SHADOW_NONE)))
        .map(|(light, &first)| GpuLight { shadow: first, ..GpuLight::from(light) })
        .collect();
    records.sort_by_key(|r| r.kind);
    records
}

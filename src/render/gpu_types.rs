//! `#[repr(C)]` mirrors of the structs in `shaders/include/types.glsl` and `bindings.glsl`,
//! with the same names. Sizes are asserted at compile time; tests/layouts.rs compares member
//! offsets with those in the compiled SPIR-V.

use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4};

use crate::scene::{AlphaMode, Light, LightKind, Material, TextureSlot};
use crate::shader_interface as si;

/// std140 `FrameUniforms`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct FrameUniforms {
    pub view_proj: [[f32; 4]; 4],
    pub camera_position: [f32; 4],
    pub light_count: u32,
    pub exposure: f32,
    pub environment_intensity: f32,
    pub ibl_flags: u32,
    pub inverse_view_proj: [[f32; 4]; 4],
    pub environment_rotation: [f32; 4],
    pub debug_view: u32,
    pub cascade_count: u32,
    pub cascade_blend: f32,
    pub _pad0: u32,
    pub camera_forward: [f32; 4],
    pub cascade_splits: [f32; 4],
    pub ground_plane: [f32; 4],
    pub ground_layer: u32,
    pub ground_strength: f32,
    /// The lights are sorted by kind (`frame_data::lights`): directional ones first, then
    /// point lights from this index, then spot lights from the next.
    pub first_point_light: u32,
    pub first_spot_light: u32,
}
const _: () = assert!(std::mem::size_of::<FrameUniforms>() == 256);

/// std430 `GpuShadow`: one shadow-map layer.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuShadow {
    pub view_proj: [[f32; 4]; 4],
    pub params: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<GpuShadow>() == 80);

/// std430 `GpuLight`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuLight {
    pub position: [f32; 3],
    pub range: f32,
    pub direction: [f32; 3],
    pub kind: u32,
    pub color: [f32; 3],
    pub intensity: f32,
    pub spot_scale: f32,
    pub spot_offset: f32,
    pub shadow: u32,
    pub _pad0: f32,
}
const _: () = assert!(std::mem::size_of::<GpuLight>() == 64);

/// The shader's `LIGHT_*` of a light kind (also the order the frame's light buffer is sorted in).
pub(crate) fn shader_light_kind(kind: &LightKind) -> u32 {
    match kind {
        LightKind::Directional => si::LIGHT_DIRECTIONAL,
        LightKind::Point => si::LIGHT_POINT,
        LightKind::Spot { .. } => si::LIGHT_SPOT,
    }
}

impl From<&Light> for GpuLight {
    fn from(light: &Light) -> Self {
        let kind = shader_light_kind(&light.kind);
        let (spot_scale, spot_offset) = match light.kind {
            LightKind::Directional | LightKind::Point => (0.0, 0.0),
            LightKind::Spot { inner_cone, outer_cone } => {
                // KHR_lights_punctual: scale = 1 / max(0.001, cos inner − cos outer),
                // offset = −cos outer · scale, so that t = cos θ · scale + offset.
                let (cos_inner, cos_outer) = (inner_cone.cos() as f64, outer_cone.cos() as f64);
                let scale = 1.0 / (cos_inner - cos_outer).max(0.001);
                (scale as f32, (-cos_outer * scale) as f32)
            }
        };
        Self {
            position: light.position.to_array(),
            range: light.range.unwrap_or(0.0),
            direction: light.direction.normalize_or_zero().to_array(),
            kind,
            color: light.color.to_array(),
            intensity: light.intensity,
            spot_scale,
            spot_offset,
            shadow: si::SHADOW_NONE,
            _pad0: 0.0,
        }
    }
}

/// std430 `GpuMaterial`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuMaterial {
    pub base_color: [f32; 4],
    pub emissive: [f32; 3],
    pub metallic: f32,
    pub roughness: f32,
    pub normal_scale: f32,
    pub occlusion_strength: f32,
    pub alpha_cutoff: f32,
    pub flags: u32,
    pub dielectric_f0: f32,
    pub _pad0: u32,
    pub _pad1: u32,
    pub tex_coords: [[u32; 4]; 5],
    pub clearcoat: [f32; 4],
    pub specular: [f32; 4],
    pub sheen: [f32; 4],
    pub iridescence: [f32; 4],
    pub anisotropy: [f32; 4],
    pub transmission: [f32; 4],
    pub attenuation: [f32; 4],
    pub diffuse_transmission: [f32; 4],
    pub uv_transforms: [[f32; 4]; 2 * TextureSlot::COUNT],
    /// To `MATERIAL_ENTRY_BYTES`, so that every row starts at a valid uniform-buffer offset.
    pub _pad2: [[f32; 4]; 9],
}
const _: () = assert!(std::mem::size_of::<GpuMaterial>() == si::MATERIAL_ENTRY_BYTES as usize);

impl GpuMaterial {
    /// The `MATERIAL_FEATURE_*` bits of the extensions `m` uses (the pipeline variant it needs).
    pub fn features(m: &Material) -> u32 {
        let mut features = 0;
        if m.clearcoat.is_some() {
            features |= si::MATERIAL_FEATURE_CLEARCOAT;
        }
        if m.specular.is_some() {
            features |= si::MATERIAL_FEATURE_SPECULAR;
        }
        if m.sheen.is_some() {
            features |= si::MATERIAL_FEATURE_SHEEN;
        }
        if m.iridescence.is_some() {
            features |= si::MATERIAL_FEATURE_IRIDESCENCE;
        }
        if m.anisotropy.is_some() {
            features |= si::MATERIAL_FEATURE_ANISOTROPY;
        }
        if m.transmission.is_some() {
            features |= si::MATERIAL_FEATURE_TRANSMISSION;
            if m.dispersion > 0.0 && m.volume.is_some_and(|v| v.thickness > 0.0) {
                features |= si::MATERIAL_FEATURE_DISPERSION;
            }
        }
        if m.diffuse_transmission.is_some() {
            features |= si::MATERIAL_FEATURE_DIFFUSE_TRANSMISSION;
        }
        features
    }
}

impl From<&Material> for GpuMaterial {
    fn from(m: &Material) -> Self {
        let mut uv_transforms = [[0.0; 4]; 2 * TextureSlot::COUNT];
        let mut tex_coords = [[0u32; 4]; 5];
        for (i, (_, slot)) in m.texture_slots().iter().enumerate() {
            let matrix = slot.map(|t| t.transform.matrix()).unwrap_or(glam::Mat3::IDENTITY);
            // Rows of the 3×2 affine UV transform (the matrix is column-major).
            uv_transforms[2 * i] = [matrix.x_axis.x, matrix.y_axis.x, matrix.z_axis.x, 0.0];
            uv_transforms[2 * i + 1] = [matrix.x_axis.y, matrix.y_axis.y, matrix.z_axis.y, 0.0];
            tex_coords[i / 4][i % 4] = slot.map_or(0, |t| t.tex_coord.min(1));
        }
        let coat = m.clearcoat.unwrap_or_default();
        let specular = m.specular.unwrap_or_default();
        let sheen = m.sheen.unwrap_or_default();
        let iridescence = m.iridescence.unwrap_or_default();
        let anisotropy = m.anisotropy.unwrap_or_default();
        let transmission = m.transmission.unwrap_or_default();
        let volume = m.volume.unwrap_or_default();
        let diffuse_transmission = m.diffuse_transmission.unwrap_or_default();
        let (rotation_sin, rotation_cos) = anisotropy.rotation.sin_cos();
        // An infinite attenuation distance (no absorption) travels as 0.
        let attenuation_distance =
            if volume.attenuation_distance.is_finite() { volume.attenuation_distance } else { 0.0 };
        let mut flags = 0;
        if m.unlit {
            flags |= si::MATERIAL_UNLIT;
        }
        let alpha_cutoff = match m.alpha_mode {
            AlphaMode::Mask(cutoff) => {
                flags |= si::MATERIAL_ALPHA_MASK;
                cutoff
            }
            AlphaMode::Blend => {
                flags |= si::MATERIAL_ALPHA_BLEND;
                0.0
            }
            AlphaMode::Opaque => 0.0,
        };
        Self {
            base_color: m.base_color.to_array(),
            emissive: m.emissive.to_array(),
            metallic: m.metallic,
            roughness: m.roughness,
            normal_scale: m.normal_scale,
            occlusion_strength: m.occlusion_strength,
            alpha_cutoff,
            flags,
            dielectric_f0: m.dielectric_f0(),
            _pad0: 0,
            _pad1: 0,
            tex_coords,
            clearcoat: [coat.factor, coat.roughness, coat.normal_scale, 0.0],
            specular: [specular.color.x, specular.color.y, specular.color.z, specular.factor],
            sheen: [sheen.color.x, sheen.color.y, sheen.color.z, sheen.roughness],
            iridescence: [
                iridescence.factor,
                iridescence.ior,
                iridescence.thickness_range[0],
                iridescence.thickness_range[1],
            ],
            anisotropy: [anisotropy.strength, rotation_cos, rotation_sin, anisotropy.texture.map_or(0.0, |_| 1.0)],
            transmission: [transmission.factor, volume.thickness, attenuation_distance, m.dispersion],
            attenuation: volume.attenuation_color.extend(0.0).to_array(),
            diffuse_transmission: diffuse_transmission.color.extend(diffuse_transmission.factor).to_array(),
            uv_transforms,
            _pad2: [[0.0; 4]; 9],
        }
    }
}

/// One drawn instance: what the geometry passes' vertex stages read per instance (vertex binding
/// 1, `instance_attributes`; shaders/include/instance.glsl), so an instanced draw's
/// firstInstance selects its run of records. The normal matrix's columns are 16 bytes apart.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuInstance {
    pub model: [[f32; 4]; 4],
    pub normal_matrix: [[f32; 4]; 3],
    pub material_index: u32,
    pub _pad: [u32; 3],
}
const _: () = assert!(std::mem::size_of::<GpuInstance>() == 128);

impl GpuInstance {
    pub fn new(model: Mat4, material_index: u32) -> Self {
        let normal = Mat3::from_mat4(model).inverse().transpose();
        Self {
            model: model.to_cols_array_2d(),
            normal_matrix: [normal.x_axis.extend(0.0), normal.y_axis.extend(0.0), normal.z_axis.extend(0.0)]
                .map(|c| c.to_array()),
            material_index,
            _pad: [0; 3],
        }
    }
}

/// The vertex attributes of a `GpuInstance` record: (location, format, byte offset).
pub(crate) fn instance_attributes() -> Vec<(u32, ash::vk::Format, u32)> {
    use ash::vk::Format;
    use std::mem::offset_of;
    let model = offset_of!(GpuInstance, model) as u32;
    let normal = offset_of!(GpuInstance, normal_matrix) as u32;
    let columns = (0..4).map(|i| (si::LOCATION_INSTANCE_MODEL + i, Format::R32G32B32A32_SFLOAT, model + 16 * i));
    let normal_columns =
        (0..3).map(|i| (si::LOCATION_INSTANCE_NORMAL_MATRIX + i, Format::R32G32B32_SFLOAT, normal + 16 * i));
    let material = (si::LOCATION_INSTANCE_MATERIAL, Format::R32_UINT, offset_of!(GpuInstance, material_index) as u32);
    columns.chain(normal_columns).chain(std::iter::once(material)).collect()
}

/// Interleaved vertex (locations LOCATION_POSITION … LOCATION_COLOR).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub tangent: [f32; 4],
    pub uv0: [f32; 2],
    pub uv1: [f32; 2],
    pub color: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<Vertex>() == 72);

//! `#[repr(C)]` mirrors of the structs in `shaders/include/types.glsl` and `bindings.glsl`,
//! with the same names. Sizes are asserted at compile time; tests/layouts.rs compares member
//! offsets with those in the compiled SPIR-V.

use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4};

use crate::scene::{Light, LightKind, Material};
use crate::shader_interface as si;

/// std140 `FrameUniforms`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct FrameUniforms {
    pub view_proj: [[f32; 4]; 4],
    pub camera_position: [f32; 4],
    pub light_count: u32,
    pub exposure: f32,
    pub _pad0: u32,
    pub _pad1: u32,
}
const _: () = assert!(std::mem::size_of::<FrameUniforms>() == 96);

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
    pub _pad0: f32,
    pub _pad1: f32,
}
const _: () = assert!(std::mem::size_of::<GpuLight>() == 64);

impl From<&Light> for GpuLight {
    fn from(light: &Light) -> Self {
        let (kind, spot_scale, spot_offset) = match light.kind {
            LightKind::Directional => (si::LIGHT_DIRECTIONAL, 0.0, 0.0),
            LightKind::Point => (si::LIGHT_POINT, 0.0, 0.0),
            LightKind::Spot {
                inner_cone,
                outer_cone,
            } => {
                // KHR_lights_punctual: scale = 1 / max(0.001, cos inner − cos outer),
                // offset = −cos outer · scale, so that t = cos θ · scale + offset.
                let (cos_inner, cos_outer) = (inner_cone.cos() as f64, outer_cone.cos() as f64);
                let scale = 1.0 / (cos_inner - cos_outer).max(0.001);
                (si::LIGHT_SPOT, scale as f32, (-cos_outer * scale) as f32)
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
            _pad0: 0.0,
            _pad1: 0.0,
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
    pub _pad0: f32,
    pub _pad1: f32,
    pub _pad2: f32,
}
const _: () = assert!(std::mem::size_of::<GpuMaterial>() == 48);

impl From<&Material> for GpuMaterial {
    fn from(m: &Material) -> Self {
        Self {
            base_color: m.base_color.to_array(),
            emissive: m.emissive.to_array(),
            metallic: m.metallic,
            roughness: m.roughness,
            _pad0: 0.0,
            _pad1: 0.0,
            _pad2: 0.0,
        }
    }
}

/// Push constants `DrawConstants` (std430: a mat3 is three 16-byte columns).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct DrawConstants {
    pub model: [[f32; 4]; 4],
    pub normal_matrix: [[f32; 4]; 3],
    pub material_index: u32,
    pub _pad: [u32; 3],
}
const _: () = assert!(std::mem::size_of::<DrawConstants>() == 128);

impl DrawConstants {
    pub fn new(model: Mat4, material_index: u32) -> Self {
        let normal = Mat3::from_mat4(model).inverse().transpose();
        Self {
            model: model.to_cols_array_2d(),
            normal_matrix: [
                normal.x_axis.extend(0.0),
                normal.y_axis.extend(0.0),
                normal.z_axis.extend(0.0),
            ]
            .map(|c| c.to_array()),
            material_index,
            _pad: [0; 3],
        }
    }
}

/// Interleaved vertex (locations LOCATION_POSITION, LOCATION_NORMAL, LOCATION_UV0).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub uv0: [f32; 2],
}
const _: () = assert!(std::mem::size_of::<Vertex>() == 32);

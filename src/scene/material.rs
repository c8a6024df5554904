//! glTF metallic-roughness material factors.

use glam::{Vec3, Vec4};

#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    pub name: String,
    /// Linear RGBA.
    pub base_color: Vec4,
    pub metallic: f32,
    /// Perceptual (artist) roughness; the GGX width is its square.
    pub roughness: f32,
    /// Linear emitted radiance (factor × strength).
    pub emissive: Vec3,
}

impl Default for Material {
    /// glTF 2.0's default material (§3.9.2): white, fully metallic, fully rough.
    fn default() -> Self {
        Self {
            name: "default".into(),
            base_color: Vec4::ONE,
            metallic: 1.0,
            roughness: 1.0,
            emissive: Vec3::ZERO,
        }
    }
}

impl Material {
    pub fn new(name: impl Into<String>, base_color: Vec3, metallic: f32, roughness: f32) -> Self {
        Self {
            name: name.into(),
            base_color: base_color.extend(1.0),
            metallic,
            roughness,
            emissive: Vec3::ZERO,
        }
    }
}

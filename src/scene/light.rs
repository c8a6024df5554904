//! KHR_lights_punctual lights, in world space.

use glam::Vec3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Illuminance in lux, travelling along `Light::direction`.
    Directional,
    /// Luminous intensity in candela.
    Point,
    /// Candela; cone half-angles in radians (0 ≤ inner < outer ≤ π/2).
    Spot { inner_cone: f32, outer_cone: f32 },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub kind: LightKind,
    /// Linear Rec.709 colour.
    pub color: Vec3,
    /// Lux for directional lights, candela for point and spot lights.
    pub intensity: f32,
    /// Distance where the light's influence reaches zero; `None` is infinite.
    pub range: Option<f32>,
    pub position: Vec3,
    /// Unit direction the light travels (directional, spot).
    pub direction: Vec3,
}

impl Light {
    pub fn directional(direction: Vec3, color: Vec3, lux: f32) -> Self {
        Self {
            kind: LightKind::Directional,
            color,
            intensity: lux,
            range: None,
            position: Vec3::ZERO,
            direction: direction.normalize(),
        }
    }

    pub fn point(position: Vec3, color: Vec3, candela: f32, range: Option<f32>) -> Self {
        Self { kind: LightKind::Point, color, intensity: candela, range, position, direction: Vec3::NEG_Z }
    }

    pub fn spot(
        position: Vec3,
        direction: Vec3,
        color: Vec3,
        candela: f32,
        range: Option<f32>,
        inner_cone: f32,
        outer_cone: f32,
    ) -> Self {
        Self {
            kind: LightKind::Spot { inner_cone, outer_cone },
            color,
            intensity: candela,
            range,
            position,
            direction: direction.normalize(),
        }
    }
}

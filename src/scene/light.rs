//! KHR_lights_punctual lights, in world space.

use glam::Vec3;

/// The type of a KHR_lights_punctual light, which also sets the unit of `Light::intensity`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Illuminance in lux, travelling along `Light::direction`.
    Directional,
    /// Luminous intensity in candela.
    Point,
    /// Candela; cone half-angles in radians (0 ≤ inner < outer ≤ π/2).
    Spot {
        /// Angle from the spot direction where the falloff begins (`innerConeAngle`).
        inner_cone: f32,
        /// Angle from the spot direction where the light reaches zero (`outerConeAngle`).
        outer_cone: f32,
    },
}

/// A punctual light placed by its node (KHR_lights_punctual), in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Directional, point or spot (with the spot's cone angles).
    pub kind: LightKind,
    /// Linear Rec.709 colour.
    pub color: Vec3,
    /// Lux for directional lights, candela for point and spot lights.
    pub intensity: f32,
    /// Distance where the light's influence reaches zero; `None` is infinite.
    pub range: Option<f32>,
    /// World-space position (point and spot lights; unused by directional lights).
    pub position: Vec3,
    /// Unit direction the light travels (directional, spot).
    pub direction: Vec3,
    /// Whether it casts shadows (when the frame draws shadows at all); true by default.
    pub casts_shadows: bool,
}

impl Light {
    /// A directional light travelling along `direction` (normalised here) with illuminance `lux`.
    pub fn directional(direction: Vec3, color: Vec3, lux: f32) -> Self {
        Self {
            kind: LightKind::Directional,
            color,
            intensity: lux,
            range: None,
            position: Vec3::ZERO,
            direction: direction.normalize(),
            casts_shadows: true,
        }
    }

    /// A point light at `position` with luminous intensity `candela`; `range: None` is unlimited.
    pub fn point(position: Vec3, color: Vec3, candela: f32, range: Option<f32>) -> Self {
        Self {
            kind: LightKind::Point,
            color,
            intensity: candela,
            range,
            position,
            direction: Vec3::NEG_Z,
            casts_shadows: true,
        }
    }

    /// A spot light at `position` pointing along `direction` (normalised here); cone half-angles in radians.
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
            casts_shadows: true,
        }
    }
}

//! KHR_lights_punctual evaluation in f64 (mirrors `shaders/include/lights.glsl`), written from
//! the extension's text: inverse-square falloff with the range window, spot cone t².

use glam::DVec3;

use super::brdf::{brdf, Surface};
use crate::scene::{Light, LightKind};
use crate::settings::BrdfVariant;

/// clamp(1 − (d/range)⁴, 0, 1) / d²; no range: 1/d².
pub fn range_attenuation(range: Option<f64>, distance: f64) -> f64 {
    let inv_square = 1.0 / (distance * distance);
    match range {
        Some(range) if range > 0.0 => (1.0 - (distance / range).powi(4)).clamp(0.0, 1.0) * inv_square,
        _ => inv_square,
    }
}

/// t = clamp((cos θ − cos outer) / max(0.001, cos inner − cos outer), 0, 1); returns t².
pub fn spot_attenuation(cos_theta: f64, inner_cone: f64, outer_cone: f64) -> f64 {
    let (cos_inner, cos_outer) = (inner_cone.cos(), outer_cone.cos());
    let t = ((cos_theta - cos_outer) / (cos_inner - cos_outer).max(0.001)).clamp(0.0, 1.0);
    t * t
}

/// Incident "intensity × colour × attenuation" at `position` and the unit vector towards the
/// light.
pub fn incident(light: &Light, position: DVec3) -> (DVec3, DVec3) {
    let color = light.color.as_dvec3() * light.intensity as f64;
    let direction = light.direction.as_dvec3().normalize();
    match light.kind {
        LightKind::Directional => (color, -direction),
        LightKind::Point | LightKind::Spot { .. } => {
            let to_light = light.position.as_dvec3() - position;
            let distance = to_light.length();
            let l = to_light / distance;
            let mut attenuation = range_attenuation(light.range.map(f64::from), distance);
            if let LightKind::Spot { inner_cone, outer_cone } = light.kind {
                attenuation *= spot_attenuation(direction.dot(-l), inner_cone as f64, outer_cone as f64);
            }
            (color * attenuation, l)
        }
    }
}

/// Outgoing radiance Σ f(l, v)·E·(n·l) over the lights at a surface point.
pub fn shade(variant: BrdfVariant, surface: &Surface, position: DVec3, v: DVec3, lights: &[Light]) -> DVec3 {
    lights
        .iter()
        .map(|light| {
            let (e, l) = incident(light, position);
            let n_dot_l = surface.normal.dot(l);
            if n_dot_l > 0.0 {
                brdf(variant, surface, v, l) * e * n_dot_l
            } else {
                DVec3::ZERO
            }
        })
        .sum()
}

/// `shade` with the KHR material layers (`layers::layered_response`, cosines included).
pub fn shade_layered(
    variant: BrdfVariant,
    surface: &Surface,
    layers: &super::layers::Layers,
    position: DVec3,
    v: DVec3,
    lights: &[Light],
) -> DVec3 {
    lights
        .iter()
        .map(|light| {
            let (e, l) = incident(light, position);
            super::layers::layered_response(variant, surface, layers, v, l) * e
        })
        .sum()
}

//! Deterministic numerical integration over the hemisphere, for the oracle's self-tests.
//!
//! Integrals of GGX-shaped integrands are taken over half-vector space with the polar angle
//! split at geometric breakpoints α, 3α, 9α, … so the peak near θ = 0 (width ≈ α) and the broad
//! tail are both resolved; the azimuth uses the midpoint rule, which is spectrally accurate for
//! periodic integrands.

use std::f64::consts::{FRAC_PI_2, TAU};

use glam::DVec3;

use super::brdf::{brdf, Surface, D_GGX};
use crate::settings::BrdfVariant;

/// Midpoint-rule nodes (θ, weight) covering [0, π/2] with geometric breakpoints from `scale`.
fn polar_nodes(scale: f64, per_interval: usize) -> Vec<(f64, f64)> {
    let mut breaks = vec![0.0];
    let mut b = scale.max(1e-4);
    while b < FRAC_PI_2 {
        breaks.push(b);
        b *= 3.0;
    }
    breaks.push(FRAC_PI_2);
    let mut nodes = Vec::new();
    for pair in breaks.windows(2) {
        let h = (pair[1] - pair[0]) / per_interval as f64;
        for i in 0..per_interval {
            nodes.push((pair[0] + (i as f64 + 0.5) * h, h));
        }
    }
    nodes
}

/// ∫ D(h) (n·h) dω_h over the hemisphere — exactly 1 for a normalised NDF.
pub fn ndf_projected_area(alpha: f64) -> f64 {
    polar_nodes(alpha, 256)
        .into_iter()
        .map(|(theta, w)| D_GGX(theta.cos(), alpha) * theta.cos() * theta.sin() * w * TAU)
        .sum()
}

/// Directional albedo ∫ f(l, v) (n·l) dω_l for a view at `n_dot_v` (n = +Z). Integrated over
/// light directions in polar coordinates about the mirror direction r = reflect(−v, n), where
/// the specular peak sits, with polar breakpoints from α: both the narrow lobe and the smooth
/// diffuse remainder are resolved. (Half-vector coordinates are not used here: at grazing view
/// they fold backward-grazing light directions onto h ≈ n, next to the peak.)
pub fn directional_albedo(variant: BrdfVariant, surface: &Surface, n_dot_v: f64) -> DVec3 {
    let n = DVec3::Z;
    let s = Surface { normal: n, ..*surface };
    let v = DVec3::new((1.0 - n_dot_v * n_dot_v).max(0.0).sqrt(), 0.0, n_dot_v);
    let r = DVec3::new(-v.x, -v.y, v.z);
    let t1 = r.cross(DVec3::Y).normalize();
    let t2 = r.cross(t1);
    let alpha = s.roughness * s.roughness;
    let azimuths = 256;
    let mut sum = DVec3::ZERO;
    for (theta, w_theta) in polar_nodes(alpha, 96).into_iter().chain(polar_nodes_far(128)) {
        let (sin_t, cos_t) = theta.sin_cos();
        for j in 0..azimuths {
            let phi = (j as f64 + 0.5) * TAU / azimuths as f64;
            let l = r * cos_t + (t1 * phi.cos() + t2 * phi.sin()) * sin_t;
            let n_dot_l = n.dot(l);
            if n_dot_l <= 0.0 {
                continue;
            }
            let d_omega = sin_t * w_theta * TAU / azimuths as f64;
            sum += brdf(variant, &s, v, l) * n_dot_l * d_omega;
        }
    }
    sum
}

/// Midpoint nodes covering the far half [π/2, π] of the polar range.
fn polar_nodes_far(count: usize) -> impl Iterator<Item = (f64, f64)> {
    let h = FRAC_PI_2 / count as f64;
    (0..count).map(move |i| (FRAC_PI_2 + (i as f64 + 0.5) * h, h))
}

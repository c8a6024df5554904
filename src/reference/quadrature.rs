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

/// Directional albedo ∫ f(l, v) (n·l) dω_l for a view at `n_dot_v` (n = +Z), integrated over
/// half vectors with dω_l = 4 (v·h) dω_h.
pub fn directional_albedo(variant: BrdfVariant, surface: &Surface, n_dot_v: f64) -> DVec3 {
    let n = DVec3::Z;
    let s = Surface {
        normal: n,
        ..*surface
    };
    let v = DVec3::new((1.0 - n_dot_v * n_dot_v).max(0.0).sqrt(), 0.0, n_dot_v);
    let alpha = s.roughness * s.roughness;
    let azimuths = 192;
    let mut sum = DVec3::ZERO;
    for (theta, w_theta) in polar_nodes(alpha, 96) {
        let (sin_t, cos_t) = theta.sin_cos();
        for j in 0..azimuths {
            let phi = (j as f64 + 0.5) * TAU / azimuths as f64;
            let h = DVec3::new(sin_t * phi.cos(), sin_t * phi.sin(), cos_t);
            let v_dot_h = v.dot(h);
            if v_dot_h <= 0.0 {
                continue;
            }
            let l = 2.0 * v_dot_h * h - v;
            let n_dot_l = n.dot(l);
            if n_dot_l <= 0.0 {
                continue;
            }
            let d_omega_h = sin_t * w_theta * TAU / azimuths as f64;
            sum += brdf(variant, &s, v, l) * n_dot_l * 4.0 * v_dot_h * d_omega_h;
        }
    }
    sum
}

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

/// Midpoint-rule nodes (θ, weight) covering [0, π/2] with geometric breakpoints from `scale`,
/// no interval longer than 0.1 rad.
fn polar_nodes(scale: f64, per_interval: usize) -> Vec<(f64, f64)> {
    // Geometric steps (×3) resolve the peak; capping every interval at 0.1 rad resolves the
    // kinks a grazing view puts far from it (where reflected directions cross the horizon).
    let mut breaks = vec![0.0];
    let mut b: f64 = scale.max(1e-7);
    while b < FRAC_PI_2 {
        let last = *breaks.last().expect("starts with 0");
        let next = b.min(last + 0.1);
        breaks.push(next);
        if next == b {
            b *= 3.0;
        }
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

/// ∫ g(l) dω_l over the whole sphere in polar coordinates about the mirror direction
/// r = reflect(−v, +Z) — where a GGX specular peak of width ≈ α sits — with polar breakpoints
/// from α so the narrow lobe and the smooth remainder are both resolved. (Half-vector
/// coordinates are not used: at grazing view they fold backward-grazing light directions onto
/// h ≈ n, next to the peak.)
/// `resolution`: (midpoints per near interval, far-half midpoints, azimuths).
pub fn integrate_about_mirror(
    v: DVec3,
    alpha: f64,
    resolution: (usize, usize, usize),
    g: impl Fn(DVec3) -> DVec3,
) -> DVec3 {
    let r = DVec3::new(-v.x, -v.y, v.z);
    let t1 = r.cross(DVec3::Y).normalize();
    let t2 = r.cross(t1);
    let (near, far, azimuths) = resolution;
    let mut sum = DVec3::ZERO;
    for (theta, w_theta) in polar_nodes(alpha, near).into_iter().chain(polar_nodes_far(far)) {
        let (sin_t, cos_t) = theta.sin_cos();
        for j in 0..azimuths {
            let phi = (j as f64 + 0.5) * TAU / azimuths as f64;
            let l = r * cos_t + (t1 * phi.cos() + t2 * phi.sin()) * sin_t;
            sum += g(l) * sin_t * w_theta * TAU / azimuths as f64;
        }
    }
    sum
}

/// ∫ g(h) dω_h over the hemisphere of half vectors about n = +Z, polar breakpoints from α: the
/// natural domain for a purely specular GGX integrand, whose D(h) is isotropic about n.
/// `resolution`: (midpoints per interval, azimuths).
pub fn integrate_half_vectors(alpha: f64, resolution: (usize, usize), g: impl Fn(DVec3) -> DVec3) -> DVec3 {
    let (per_interval, azimuths) = resolution;
    let mut sum = DVec3::ZERO;
    for (theta, w_theta) in polar_nodes(alpha, per_interval) {
        let (sin_t, cos_t) = theta.sin_cos();
        for j in 0..azimuths {
            let phi = (j as f64 + 0.5) * TAU / azimuths as f64;
            let h = DVec3::new(sin_t * phi.cos(), sin_t * phi.sin(), cos_t);
            sum += g(h) * sin_t * w_theta * TAU / azimuths as f64;
        }
    }
    sum
}

/// Directional albedo ∫ f(l, v) (n·l) dω_l for a view at `n_dot_v` (n = +Z).
pub fn directional_albedo(variant: BrdfVariant, surface: &Surface, n_dot_v: f64) -> DVec3 {
    let n = DVec3::Z;
    let s = Surface { normal: n, ..*surface };
    let v = DVec3::new((1.0 - n_dot_v * n_dot_v).max(0.0).sqrt(), 0.0, n_dot_v);
    integrate_about_mirror(v, s.roughness * s.roughness, (96, 128, 256), |l| {
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 {
            DVec3::ZERO
        } else {
            brdf(variant, &s, v, l) * n_dot_l
        }
    })
}

/// Midpoint nodes covering the far half [π/2, π] of the polar range.
fn polar_nodes_far(count: usize) -> impl Iterator<Item = (f64, f64)> {
    let h = FRAC_PI_2 / count as f64;
    (0..count).map(move |i| (FRAC_PI_2 + (i as f64 + 0.5) * h, h))
}

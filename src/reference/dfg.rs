//! The split-sum DFG terms in f64 by deterministic quadrature (not by importance sampling, as
//! the GPU bake does): A = ∫ D·Vis·(1 − Fc)·(n·l) dω_l and B = ∫ D·Vis·Fc·(n·l) dω_l over light
//! directions, Fc = (1 − v·h)⁵, so that ∫ f_spec (n·l) dω = F0·A + B (Karis 2013; Filament's
//! `DFV` in CubemapIBL.cpp is the same integral).
#![allow(non_snake_case)]

use glam::DVec3;

use super::brdf::{k_ibl, G_Smith, V_SmithGGXCorrelated, D_GGX};
use super::quadrature::integrate_half_vectors;
use crate::settings::BrdfVariant;

/// The visibility Vis = G2 / (4 N·L N·V) each variant's IBL uses: height-correlated Smith
/// (khronos) or Schlick-GGX with k = α/2 (seed).
pub fn visibility_ibl(variant: BrdfVariant, NoV: f64, NoL: f64, roughness: f64) -> f64 {
    match variant {
        BrdfVariant::Khronos => V_SmithGGXCorrelated(NoV, NoL, roughness * roughness),
        BrdfVariant::Seed => G_Smith(NoV, NoL, k_ibl(roughness)) / (4.0 * NoV * NoL),
    }
}

/// (A, B) at `n_dot_v` and perceptual `roughness`, to ~1e-5.
pub fn dfg(variant: BrdfVariant, n_dot_v: f64, roughness: f64) -> (f64, f64) {
    dfg_with(variant, n_dot_v, roughness, (128, 256))
}

/// `dfg` with an explicit quadrature resolution (see `integrate_half_vectors`). Integrated over
/// half vectors with dω_l = 4 (v·h) dω_h; l = reflect(−v, h).
pub fn dfg_with(variant: BrdfVariant, n_dot_v: f64, roughness: f64, resolution: (usize, usize)) -> (f64, f64) {
    let alpha = roughness * roughness;
    let v = DVec3::new((1.0 - n_dot_v * n_dot_v).max(0.0).sqrt(), 0.0, n_dot_v);
    let sum = integrate_half_vectors(alpha, resolution, |h| {
        let VoH = v.dot(h);
        if VoH <= 0.0 {
            return DVec3::ZERO;
        }
        let l = 2.0 * VoH * h - v;
        let NoL = l.z;
        if NoL <= 0.0 {
            return DVec3::ZERO;
        }
        let fc = (1.0 - VoH).powi(5);
        let common = D_GGX(h.z, alpha) * visibility_ibl(variant, n_dot_v, NoL, roughness) * NoL * 4.0 * VoH;
        DVec3::new((1.0 - fc) * common, fc * common, 0.0)
    });
    (sum.x, sum.y)
}

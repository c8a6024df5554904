//! The KHR material layers in f64, from the extensions' texts (not from the shaders):
//! - KHR_materials_specular, "Implementation": the dielectric Fresnel becomes
//!   `mix(min(F0_ior·specularColor, 1)·specular, specular, (1 − V·H)⁵)` and the diffuse keeps
//!   `1 − max(fresnel)`; metals are unchanged.
//! - KHR_materials_clearcoat, "Clearcoat": `blend = clearcoat · fresnel(0.04, N_c·V)`,
//!   `f = f_base·(1 − blend) + f_coat·blend`, the coat a GGX lobe `D·V` at the coat normal and
//!   roughness. Each lobe carries its own cosine (the coat's N_c·L, the base's N·L).
//! - KHR_materials_sheen: `f = sheenColor·D_Charlie·V_sheen + f_base·min(1 − max(sheenColor)·E(N·V),
//!   1 − max(sheenColor)·E(N·L))`, D_Charlie from Estevez & Kulla 2017, V_sheen the
//!   Neubelt–Pettineo visibility, E the sheen lobe's directional albedo (integrated here). The
//!   order from the top: coat, sheen, base.

#![allow(non_snake_case)] // names follow the specifications' notation

use glam::DVec3;

use super::brdf::{brdf, Fd_Lambert, Surface, V_SmithGGXCorrelated, D_GGX};
use crate::settings::BrdfVariant;

/// KHR_materials_clearcoat inputs at a surface point.
#[derive(Clone, Copy, Debug)]
pub struct Coat {
    /// clearcoatFactor × texture.
    pub factor: f64,
    /// Perceptual roughness (α = roughness²), already clamped like the base's.
    pub roughness: f64,
    /// The coat's unit normal.
    pub normal: DVec3,
}

/// KHR_materials_specular inputs at a surface point.
#[derive(Clone, Copy, Debug)]
pub struct SpecularLayer {
    /// specularFactor × texture alpha.
    pub weight: f64,
    /// specularColorFactor × texture (linear).
    pub color: DVec3,
}

/// KHR_materials_sheen inputs at a surface point.
#[derive(Clone, Copy, Debug)]
pub struct SheenLayer {
    /// sheenColorFactor × texture (linear).
    pub color: DVec3,
    /// Perceptual sheen roughness, clamped to [MIN_SHEEN_ROUGHNESS, 1].
    pub roughness: f64,
}

/// The extensions present at a surface point.
#[derive(Clone, Copy, Debug, Default)]
pub struct Layers {
    pub coat: Option<Coat>,
    pub specular: Option<SpecularLayer>,
    pub sheen: Option<SheenLayer>,
}

/// Estevez & Kulla 2017: D = (2 + 1/α)·sin(θh)^(1/α) / 2π.
pub fn D_Charlie(NoH: f64, alpha: f64) -> f64 {
    let inv = 1.0 / alpha;
    (2.0 + inv) * (1.0 - NoH * NoH).max(0.0).powf(0.5 * inv) / (2.0 * std::f64::consts::PI)
}

/// Neubelt & Pettineo 2013: 1 / (4 (N·L + N·V − N·L·N·V)).
pub fn V_Neubelt(NoV: f64, NoL: f64) -> f64 {
    1.0 / (4.0 * (NoL + NoV - NoL * NoV))
}

/// E(μ): ∫ D_Charlie·V_Neubelt·(n·l) dω over the hemisphere for a view at n·v = μ, by a
/// midpoint rule (256 × 128 over θ and half the azimuths, the integrand being even in φ).
pub fn sheen_albedo(mu: f64, roughness: f64) -> f64 {
    sheen_albedo_with(mu, roughness, (256, 128))
}

/// `sheen_albedo` from a table of 1,025 values of μ per roughness, integrated once each
/// (128 × 64 nodes) and interpolated linearly: what the per-pixel oracle uses.
pub fn sheen_albedo_tabulated(mu: f64, roughness: f64) -> f64 {
    use std::cell::RefCell;
    use std::collections::HashMap;
    const POINTS: usize = 1025;
    thread_local!(static TABLES: RefCell<HashMap<u64, Vec<f64>>> = RefCell::new(HashMap::new()));
    TABLES.with(|tables| {
        let mut tables = tables.borrow_mut();
        let table = tables.entry(roughness.to_bits()).or_insert_with(|| {
            (0..POINTS)
                .map(|i| sheen_albedo_with((i as f64 / (POINTS - 1) as f64).max(1e-4), roughness, (128, 64)))
                .collect()
        });
        let x = mu.clamp(0.0, 1.0) * (POINTS - 1) as f64;
        let i = (x.floor() as usize).min(POINTS - 2);
        let t = x - i as f64;
        table[i] * (1.0 - t) + table[i + 1] * t
    })
}

fn sheen_albedo_with(mu: f64, roughness: f64, (nt, np): (usize, usize)) -> f64 {
    use std::f64::consts::PI;
    let alpha = roughness * roughness;
    let v = DVec3::new((1.0 - mu * mu).max(0.0).sqrt(), 0.0, mu);
    let (dt, dp) = (0.5 * PI / nt as f64, PI / np as f64);
    let mut sum = 0.0;
    for i in 0..nt {
        let theta = (i as f64 + 0.5) * dt;
        for j in 0..np {
            let phi = (j as f64 + 0.5) * dp;
            let l = DVec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
            let h = (v + l).normalize();
            sum += D_Charlie(h.z, alpha) * V_Neubelt(mu.max(1e-4), l.z) * l.z * theta.sin();
        }
    }
    2.0 * sum * dt * dp
}

fn max3(v: DVec3) -> f64 {
    v.x.max(v.y).max(v.z)
}

/// The base BRDF with KHR_materials_specular's dielectric Fresnel (glTF 2.0 Appendix B's
/// metal/dielectric mix otherwise unchanged).
pub fn brdf_specular(s: &Surface, layer: &SpecularLayer, v: DVec3, l: DVec3) -> DVec3 {
    let h = (v + l).normalize();
    let n = s.normal;
    let NoV = n.dot(v).max(1e-4);
    let NoL = n.dot(l).clamp(0.0, 1.0);
    let NoH = n.dot(h).clamp(0.0, 1.0);
    let VoH = v.dot(h).clamp(0.0, 1.0);
    let alpha = s.roughness * s.roughness;
    let specular = D_GGX(NoH, alpha) * V_SmithGGXCorrelated(NoV, NoL, alpha);
    let w = (1.0 - VoH).powi(5);
    let f0 = (s.f0 * layer.color).min(DVec3::ONE) * layer.weight;
    let f90 = DVec3::splat(layer.weight);
    let dielectric_fresnel = f0 + (f90 - f0) * w;
    let dielectric = dielectric_fresnel * specular + (1.0 - max3(dielectric_fresnel)) * s.base_color * Fd_Lambert();
    let metal_fresnel = s.base_color + (DVec3::ONE - s.base_color) * w;
    let metal = metal_fresnel * specular;
    dielectric.lerp(metal, s.metallic)
}

/// The coat's share of the outgoing light: clearcoat · Schlick(0.04, N_c·V).
pub fn coat_blend(coat: &Coat, v: DVec3) -> f64 {
    let f0 = 0.04;
    coat.factor * (f0 + (1.0 - f0) * (1.0 - coat.normal.dot(v).clamp(0.0, 1.0)).powi(5))
}

/// Outgoing radiance per unit irradiance from `l` (normal incidence), cosines included:
/// (1 − blend)·f_base·(N·L) + blend·D_c·V_c·(N_c·L). `variant` picks the base BRDF
/// (KHR_materials_specular applies to the Khronos one).
pub fn layered_response(variant: BrdfVariant, s: &Surface, layers: &Layers, v: DVec3, l: DVec3) -> DVec3 {
    let n_dot_l = s.normal.dot(l);
    let mut base = if n_dot_l <= 0.0 {
        DVec3::ZERO
    } else {
        let f = match (layers.specular, variant) {
            (Some(layer), BrdfVariant::Khronos) => brdf_specular(s, &layer, v, l),
            _ => brdf(variant, s, v, l),
        };
        f * n_dot_l
    };
    if let Some(sheen) = layers.sheen {
        if n_dot_l > 0.0 {
            let n_dot_v = s.normal.dot(v).max(1e-4);
            let m = max3(sheen.color);
            let scaling = (1.0 - m * sheen_albedo_tabulated(n_dot_v, sheen.roughness))
                .min(1.0 - m * sheen_albedo_tabulated(n_dot_l, sheen.roughness));
            let h = (v + l).normalize();
            let lobe = D_Charlie(s.normal.dot(h).clamp(0.0, 1.0), sheen.roughness * sheen.roughness)
                * V_Neubelt(n_dot_v, n_dot_l)
                * n_dot_l;
            base = base * scaling + sheen.color * lobe;
        }
    }
    let Some(coat) = layers.coat else { return base };
    let blend = coat_blend(&coat, v);
    let nc_dot_l = coat.normal.dot(l);
    let coat_lobe = if nc_dot_l <= 0.0 {
        0.0
    } else {
        let h = (v + l).normalize();
        let alpha = coat.roughness * coat.roughness;
        let NoV = coat.normal.dot(v).max(1e-4);
        D_GGX(coat.normal.dot(h).clamp(0.0, 1.0), alpha) * V_SmithGGXCorrelated(NoV, nc_dot_l, alpha) * nc_dot_l
    };
    base * (1.0 - blend) + DVec3::splat(coat_lobe * blend)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn surface() -> Surface {
        Surface { normal: DVec3::Z, base_color: DVec3::new(0.8, 0.3, 0.2), metallic: 0.0, roughness: 0.5, f0: 0.04 }
    }

    #[test]
    fn neutral_layers_leave_the_core_brdf() {
        let s = surface();
        let v = DVec3::new(0.3, 0.1, 0.9).normalize();
        let l = DVec3::new(-0.4, 0.2, 0.8).normalize();
        let core = brdf(BrdfVariant::Khronos, &s, v, l) * s.normal.dot(l);
        let neutral = Layers {
            coat: Some(Coat { factor: 0.0, roughness: 0.3, normal: DVec3::Z }),
            specular: Some(SpecularLayer { weight: 1.0, color: DVec3::ONE }),
            sheen: Some(SheenLayer { color: DVec3::ZERO, roughness: 0.5 }),
        };
        let layered = layered_response(BrdfVariant::Khronos, &s, &neutral, v, l);
        assert!((layered - core).abs().max_element() < 1e-12, "{layered} vs {core}");
        // specular weight 0: no dielectric reflection at all, the full diffuse.
        let none = Layers { specular: Some(SpecularLayer { weight: 0.0, color: DVec3::ONE }), ..Default::default() };
        let diffuse = s.base_color * Fd_Lambert() * s.normal.dot(l);
        let got = layered_response(BrdfVariant::Khronos, &s, &none, v, l);
        assert!((got - diffuse).abs().max_element() < 1e-12);
    }

    #[test]
    fn charlie_is_a_normalised_distribution_and_the_sheen_albedo_is_below_one() {
        use std::f64::consts::PI;
        // ∫ D(h)(n·h) dω_h = 1 (Estevez & Kulla's normalisation), by a midpoint rule in θ.
        for roughness in [0.07f64, 0.3, 0.6, 1.0] {
            let alpha = roughness * roughness;
            let n = 20_000;
            let dt = 0.5 * PI / n as f64;
            let integral: f64 = (0..n)
                .map(|i| {
                    let t = (i as f64 + 0.5) * dt;
                    D_Charlie(t.cos(), alpha) * t.cos() * t.sin() * dt * 2.0 * PI
                })
                .sum();
            assert!((integral - 1.0).abs() < 1e-3, "roughness {roughness}: {integral}");
            for mu in [0.1, 0.5, 1.0] {
                let e = sheen_albedo(mu, roughness);
                assert!(e > 0.0 && e < 1.0, "E({mu}, {roughness}) = {e}");
            }
        }
    }
}

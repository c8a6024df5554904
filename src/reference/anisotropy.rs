//! KHR_materials_anisotropy in f64, from the extension's text ("BRDF"): the roughness along
//! the anisotropy direction t is `mix(α, 1, strength²)`, across it (b) the material's `α`;
//! Burley's anisotropic GGX distribution
//!   D(h) = 1 / (π α_t α_b ((h·t)²/α_t² + (h·b)²/α_b² + (h·n)²)²)
//! and the height-correlated Smith visibility of the same widths
//!   V = 1 / (2 (n·l |(α_t t·v, α_b b·v, n·v)| + n·v |(α_t t·l, α_b b·l, n·l)|)).
//! The lobe replaces D·V of the core BRDF; the Fresnel and the metal/dielectric mix are the
//! core's (with KHR_materials_specular's F0/F90 when present).

#![allow(non_snake_case)] // names follow the specification's notation

use std::f64::consts::PI;

use glam::DVec3;

use super::brdf::{Fd_Lambert, Surface};
use super::layers::SpecularLayer;

/// KHR_materials_anisotropy inputs at a surface point.
#[derive(Clone, Copy, Debug)]
pub struct AnisotropyLayer {
    /// anisotropyStrength × texture blue, in [0, 1].
    pub strength: f64,
    /// Unit direction along which the roughness grows (the rotated tangent).
    pub t: DVec3,
    /// Unit direction across it: normalize(n_geometric × t).
    pub b: DVec3,
}

/// The roughness widths (α_t, α_b) for perceptual roughness `roughness`.
pub fn widths(roughness: f64, strength: f64) -> (f64, f64) {
    let alpha = roughness * roughness;
    (alpha + (1.0 - alpha) * strength * strength, alpha)
}

pub fn D_GGX_anisotropic(n: DVec3, a: &AnisotropyLayer, h: DVec3, at: f64, ab: f64) -> f64 {
    let (th, bh, nh) = (h.dot(a.t), h.dot(a.b), h.dot(n));
    if nh <= 0.0 {
        return 0.0;
    }
    let s = th * th / (at * at) + bh * bh / (ab * ab) + nh * nh;
    1.0 / (PI * at * ab * s * s)
}

pub fn V_GGX_anisotropic(n: DVec3, a: &AnisotropyLayer, v: DVec3, l: DVec3, at: f64, ab: f64) -> f64 {
    let (nv, nl) = (n.dot(v).max(1e-4), n.dot(l).max(0.0));
    let along_v = DVec3::new(at * a.t.dot(v), ab * a.b.dot(v), nv).length();
    let along_l = DVec3::new(at * a.t.dot(l), ab * a.b.dot(l), nl).length();
    0.5 / (nl * along_v + nv * along_l)
}

/// The core BRDF (glTF 2.0 Appendix B) with the anisotropic lobe, without the N·L factor.
pub fn brdf_anisotropic(
    s: &Surface,
    a: &AnisotropyLayer,
    specular: Option<&SpecularLayer>,
    v: DVec3,
    l: DVec3,
) -> DVec3 {
    let h = (v + l).normalize();
    let (at, ab) = widths(s.roughness, a.strength);
    let lobe = D_GGX_anisotropic(s.normal, a, h, at, ab) * V_GGX_anisotropic(s.normal, a, v, l, at, ab);
    let w = (1.0 - v.dot(h).clamp(0.0, 1.0)).powi(5);
    let dielectric_fresnel = super::layers::dielectric_fresnel(s, specular, v.dot(h));
    let max_f = dielectric_fresnel.max_element();
    let dielectric = dielectric_fresnel * lobe + (1.0 - max_f) * s.base_color * Fd_Lambert();
    let metal = (s.base_color + (DVec3::ONE - s.base_color) * w) * lobe;
    dielectric.lerp(metal, s.metallic)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::brdf::{brdf, V_SmithGGXCorrelated, D_GGX};
    use crate::settings::BrdfVariant;

    fn frame() -> AnisotropyLayer {
        AnisotropyLayer { strength: 0.0, t: DVec3::X, b: DVec3::Y }
    }

    #[test]
    fn strength_zero_is_isotropic_ggx() {
        let s = Surface {
            normal: DVec3::Z,
            base_color: DVec3::new(0.8, 0.3, 0.2),
            metallic: 0.3,
            roughness: 0.4,
            f0: 0.04,
        };
        let v = DVec3::new(0.3, -0.2, 0.9).normalize();
        for l in [DVec3::new(-0.4, 0.2, 0.8), DVec3::new(0.1, 0.7, 0.3), DVec3::new(0.0, 0.0, 1.0)] {
            let l = l.normalize();
            let h = (v + l).normalize();
            let alpha = s.roughness * s.roughness;
            let d = D_GGX_anisotropic(s.normal, &frame(), h, alpha, alpha);
            assert!((d / D_GGX(h.z, alpha) - 1.0).abs() < 1e-12);
            let vis = V_GGX_anisotropic(s.normal, &frame(), v, l, alpha, alpha);
            assert!((vis / V_SmithGGXCorrelated(v.z, l.z, alpha) - 1.0).abs() < 1e-12);
            let a = brdf_anisotropic(&s, &frame(), None, v, l);
            let core = brdf(BrdfVariant::Khronos, &s, v, l);
            assert!((a - core).abs().max_element() < 1e-12, "{a} vs {core}");
        }
    }

    #[test]
    fn the_distribution_stays_normalised_when_stretched() {
        // ∫ D(h) (n·h) dω_h = 1 for any widths. In slope space (h ∝ (−x, −y, 1)) the measure
        // (n·h) dω_h is (n·h)⁴ dx dy; slopes are scaled by the widths, x = α_t·u, y = α_b·w.
        for strength in [0.3, 0.7, 1.0] {
            let (at, ab) = widths(0.3, strength);
            let (n, a) = (DVec3::Z, AnisotropyLayer { strength, ..frame() });
            let (steps, extent) = (1200, 40.0);
            let du = 2.0 * extent / steps as f64;
            let mut sum = 0.0;
            for i in 0..steps {
                for j in 0..steps {
                    let u = (i as f64 + 0.5) * du - extent;
                    let w = (j as f64 + 0.5) * du - extent;
                    let h = DVec3::new(-at * u, -ab * w, 1.0).normalize();
                    sum += D_GGX_anisotropic(n, &a, h, at, ab) * h.z.powi(4) * at * ab * du * du;
                }
            }
            assert!((sum - 1.0).abs() < 2e-3, "strength {strength}: ∫D cos = {sum}");
        }
    }
}

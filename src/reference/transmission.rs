//! KHR_materials_transmission and KHR_materials_diffuse_transmission for punctual light in
//! f64, from the extensions' texts: the dielectric is
//!   fresnel_mix(ior, base = mix(mix(diffuse_brdf(baseColor), diffuse_btdf(dtColor), dt),
//!                               specular_btdf(α)·baseColor, transmission),
//!               layer = specular_brdf(α)),
//! the thin-walled specular BTDF being the GGX microfacet BTDF of the transmission extension's
//! "Implementation" notes for a surface with no net refraction: D_T and the Smith G_T at
//! H_T = normalize(v − 2(n·l)n + l), divided by 4|n·l||n·v|; diffuse_btdf = dtColor/π on the
//! far side. fresnel_mix weights the base by 1 − F at the direction's half vector (H_T through
//! the surface). The extension leaves the IOR's effect on the blur open ("modulated by the
//! IOR"): α × clamp(2·ior − 2, 0, 1), as the Khronos Sample Viewer has it.

#![allow(non_snake_case)] // names follow the specifications' notation

use std::f64::consts::PI;

use glam::DVec3;

use super::brdf::{clamp_roughness, Surface};
use super::layers::SpecularLayer;

/// KHR_materials_transmission / _diffuse_transmission inputs at a surface point (thin-walled).
#[derive(Clone, Copy, Debug)]
pub struct TransmissionLayer {
    /// transmissionFactor × texture red.
    pub factor: f64,
    /// The material's index of refraction (KHR_materials_ior).
    pub ior: f64,
    /// diffuseTransmissionFactor × texture alpha.
    pub diffuse: f64,
    /// diffuseTransmissionColorFactor × texture (linear).
    pub diffuse_color: DVec3,
}

/// GGX D of the transmission extension's notes: α² / (π ((n·h)²(α² − 1) + 1)²).
fn D_T(NoH: f64, alpha: f64) -> f64 {
    if NoH <= 0.0 {
        return 0.0;
    }
    let a2 = alpha * alpha;
    a2 / (PI * (NoH * NoH * (a2 - 1.0) + 1.0).powi(2))
}

/// The notes' separable Smith G_T factor for one direction: 2|n·x| / (|n·x| + sqrt(α² + (1 − α²)(n·x)²)).
fn G1_T(NoX: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    2.0 * NoX / (NoX + (a2 + (1.0 - a2) * NoX * NoX).sqrt())
}

/// Outgoing radiance towards `v` per unit irradiance from `l` (normal incidence), cosine
/// included, for a thin-walled transmissive dielectric-or-metal with optional
/// KHR_materials_specular; `l` on either side. Returns `None` on the lit side without
/// transmission (the core response applies there).
pub fn transmission_response(
    s: &Surface,
    layer: &TransmissionLayer,
    specular: Option<&SpecularLayer>,
    v: DVec3,
    l: DVec3,
) -> DVec3 {
    let n = s.normal;
    let nl = n.dot(l);
    let nv = n.dot(v).max(1e-4);
    let fresnel = |VoH: f64| super::layers::dielectric_fresnel(s, specular, VoH);
    if nl > 0.0 {
        // The near side: reflection, and the diffuse that neither transmission takes.
        let h = (v + l).normalize();
        let alpha = s.roughness * s.roughness;
        let lobe =
            super::brdf::D_GGX(n.dot(h).clamp(0.0, 1.0), alpha) * super::brdf::V_SmithGGXCorrelated(nv, nl, alpha);
        let f = fresnel(v.dot(h));
        let diffuse = (1.0 - layer.factor) * (1.0 - layer.diffuse) * s.base_color / PI;
        let dielectric = f * lobe + (1.0 - f.max_element()) * diffuse;
        let metal = (s.base_color + (DVec3::ONE - s.base_color) * (1.0 - v.dot(h).clamp(0.0, 1.0)).powi(5)) * lobe;
        return dielectric.lerp(metal, s.metallic) * nl;
    }
    // The far side: only the dielectric transmits.
    let l_mirror = l - 2.0 * n.dot(l) * n;
    let h_t = (v + l_mirror).normalize();
    let abs_nl = -nl;
    let min_alpha = clamp_roughness(0.0).powi(2);
    let alpha = (s.roughness * s.roughness * (2.0 * layer.ior - 2.0).clamp(0.0, 1.0)).max(min_alpha);
    let btdf = D_T(n.dot(h_t), alpha) * G1_T(abs_nl, alpha) * G1_T(nv, alpha) / (4.0 * abs_nl * nv);
    let keep = 1.0 - fresnel(v.dot(h_t)).max_element();
    let base = layer.factor * btdf * s.base_color + (1.0 - layer.factor) * layer.diffuse * layer.diffuse_color / PI;
    (1.0 - s.metallic) * keep * base * abs_nl
}

#[cfg(test)]
mod tests {
    use super::*;

    fn glass() -> (Surface, TransmissionLayer) {
        let s = Surface { normal: DVec3::Z, base_color: DVec3::ONE, metallic: 0.0, roughness: 0.3, f0: 0.04 };
        (s, TransmissionLayer { factor: 1.0, ior: 1.5, diffuse: 0.0, diffuse_color: DVec3::ONE })
    }

    #[test]
    fn the_thin_btdf_peaks_where_the_light_passes_straight_through() {
        let (s, layer) = glass();
        let v = DVec3::new(0.3, 0.0, 1.0).normalize();
        let straight = transmission_response(&s, &layer, None, v, -v);
        let off = transmission_response(&s, &layer, None, v, DVec3::new(0.6, 0.3, -1.0).normalize());
        assert!(straight.x > 10.0 * off.x, "{straight} vs {off}");
        // Nothing is transmitted by a metal or without transmission.
        let metal = Surface { metallic: 1.0, ..s };
        assert_eq!(transmission_response(&metal, &layer, None, v, -v), DVec3::ZERO);
        let opaque = TransmissionLayer { factor: 0.0, ..layer };
        assert_eq!(transmission_response(&s, &opaque, None, v, -v), DVec3::ZERO);
    }

    #[test]
    fn transmission_and_reflection_together_stay_within_energy() {
        // The thin slab's directional albedo (reflected + transmitted, by midpoint quadrature
        // over the whole sphere of light directions) at a few views: ≤ 1 (+ the Lambert bound
        // the core already allows), and the transmitted share dominates for clear glass.
        let (s, layer) = glass();
        for nv in [0.2, 0.6, 1.0] {
            let v = DVec3::new((1.0f64 - nv * nv).sqrt(), 0.0, nv);
            let (steps_theta, steps_phi) = (720, 720);
            let (mut total, mut through) = (0.0, 0.0);
            for i in 0..steps_theta {
                let theta = (i as f64 + 0.5) * PI / steps_theta as f64;
                for j in 0..steps_phi {
                    let phi = (j as f64 + 0.5) * 2.0 * PI / steps_phi as f64;
                    let l = DVec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
                    let dw = theta.sin() * (PI / steps_theta as f64) * (2.0 * PI / steps_phi as f64);
                    let e = transmission_response(&s, &layer, None, v, l).x * dw;
                    total += e;
                    if l.z < 0.0 {
                        through += e;
                    }
                }
            }
            assert!(total <= 1.0 + 0.04 + 2e-3, "N·V {nv}: albedo {total}");
            println!("N·V {nv}: albedo {total:.4}, transmitted {through:.4}");
            assert!(through > 0.6, "N·V {nv}: transmitted {through}");
        }
    }
}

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
//! - KHR_materials_iridescence, "Implementation Notes": the film's Fresnel `F_irid` (air |
//!   film | base, Belcour & Barla's two interfaces with Schlick, phase shifts of 0 or π, and the
//!   Fourier-space spectral integration with its XYZ Gaussian fits) replaces the base's by
//!   `mix(F, F_irid, iridescence)`, the dielectric through `rgb_mix`. F_irid is taken at the view
//!   angle; films under 30 nm fade to no film (Glint's reading: a missing film reflects as none).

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

/// KHR_materials_iridescence inputs at a surface point.
#[derive(Clone, Copy, Debug)]
pub struct IridescenceLayer {
    /// iridescenceFactor × texture.
    pub factor: f64,
    /// The film's index of refraction.
    pub ior: f64,
    /// Film thickness, nanometres.
    pub thickness: f64,
}

/// The extensions present at a surface point.
#[derive(Clone, Copy, Debug, Default)]
pub struct Layers {
    pub coat: Option<Coat>,
    pub specular: Option<SpecularLayer>,
    pub sheen: Option<SheenLayer>,
    pub iridescence: Option<IridescenceLayer>,
    pub anisotropy: Option<super::anisotropy::AnisotropyLayer>,
    pub transmission: Option<super::transmission::TransmissionLayer>,
}

fn schlick(f0: f64, cos: f64) -> f64 {
    f0 + (1.0 - f0) * (1.0 - cos).powi(5)
}

fn ior_to_f0(transmitted: f64, incident: f64) -> f64 {
    ((transmitted - incident) / (transmitted + incident)).powi(2)
}

/// The film's reflectance for one channel's base F0 at cos θ1 (air outside).
#[cfg(test)]
fn iridescent_fresnel_channel(film_ior: f64, base_f0: f64, thickness: f64, cos1: f64, channel: usize) -> f64 {
    iridescent_fresnel(film_ior, DVec3::splat(base_f0), thickness, cos1)[channel]
}

/// KHR_materials_iridescence's `iridescent_fresnel`: air | film | base at cos θ1.
pub fn iridescent_fresnel(film_ior: f64, base_f0: DVec3, thickness: f64, cos1: f64) -> DVec3 {
    use std::f64::consts::PI;
    let outside = 1.0;
    let sin2_sq = (outside / film_ior).powi(2) * (1.0 - cos1 * cos1);
    let cos2_sq = 1.0 - sin2_sq;
    if cos2_sq < 0.0 {
        return DVec3::ONE;
    }
    let cos2 = cos2_sq.sqrt();
    let r12 = schlick(ior_to_f0(film_ior, outside), cos1);
    let t121 = 1.0 - r12;
    let phi12 = if film_ior < outside { PI } else { 0.0 };
    let phi21 = PI - phi12;
    let opd = 2.0 * film_ior * thickness * cos2;
    // Per channel: the film–base interface and its phase shift (0, or π where the base's IOR
    // is below the film's).
    let mut r23 = [0.0; 3];
    let mut phi = [0.0; 3];
    for c in 0..3 {
        let f0 = (base_f0[c] + 0.0001).min(0.9999);
        let base_ior = (1.0 + f0.sqrt()) / (1.0 - f0.sqrt());
        r23[c] = schlick(ior_to_f0(base_ior, film_ior), cos2);
        phi[c] = phi21 + if base_ior < film_ior { PI } else { 0.0 };
    }
    let r23 = DVec3::from_array(r23);
    let r123 = (r12 * r23).clamp(DVec3::splat(1e-5), DVec3::splat(0.9999));
    let rs = t121 * t121 * r23 / (DVec3::ONE - r123);
    let mut reflectance = r12 + rs;
    let mut cm = rs - DVec3::splat(t121);
    for m in 1..=2 {
        cm *= DVec3::new(r123.x.sqrt(), r123.y.sqrt(), r123.z.sqrt());
        // The extension applies channel c's shift to the c-th XYZ Gaussian, then converts.
        let shift = DVec3::from_array(phi) * m as f64;
        reflectance += cm * 2.0 * sensitivity(m as f64 * opd, shift);
    }
    reflectance.max(DVec3::ZERO)
}

/// Belcour & Barla 2017 §4: the XYZ colour-matching functions as Gaussians, integrated against
/// the interference term in Fourier space, converted to linear Rec. 709.
fn sensitivity(opd_nm: f64, shift: DVec3) -> DVec3 {
    use std::f64::consts::PI;
    let phase = 2.0 * PI * opd_nm * 1.0e-9;
    let val = [5.4856e-13, 4.4201e-13, 5.2481e-13];
    let pos = [1.6810e+06, 1.7953e+06, 2.2084e+06];
    let var = [4.3278e+09, 9.3046e+09, 6.6121e+09];
    let mut xyz = [0.0; 3];
    for c in 0..3 {
        xyz[c] =
            val[c] * (2.0 * PI * var[c]).sqrt() * (pos[c] * phase + shift[c]).cos() * (-phase * phase * var[c]).exp();
    }
    xyz[0] += 9.7470e-14
        * (2.0 * PI * 4.5282e+09f64).sqrt()
        * (2.2399e+06 * phase + shift.x).cos()
        * (-4.5282e+09 * phase * phase).exp();
    let [x, y, z] = xyz.map(|v| v / 1.0685e-7);
    DVec3::new(
        3.2404542 * x - 1.5371385 * y - 0.4985314 * z,
        -0.9692660 * x + 1.8760108 * y + 0.0415560 * z,
        0.0556434 * x - 0.2040259 * y + 1.0572252 * z,
    )
}

/// The base BRDF with the film (and KHR_materials_specular's Fresnel when `specular` is set).
pub fn brdf_iridescent(
    s: &Surface,
    layer: &IridescenceLayer,
    specular: Option<&SpecularLayer>,
    v: DVec3,
    l: DVec3,
) -> DVec3 {
    let h = (v + l).normalize();
    let n = s.normal;
    let NoV = n.dot(v).max(1e-4);
    let NoL = n.dot(l).clamp(0.0, 1.0);
    let VoH = v.dot(h).clamp(0.0, 1.0);
    let alpha = s.roughness * s.roughness;
    let lobe = D_GGX(n.dot(h).clamp(0.0, 1.0), alpha) * V_SmithGGXCorrelated(NoV, NoL, alpha);
    let (weight, color) = specular.map_or((1.0, DVec3::ONE), |sp| (sp.weight, sp.color));
    let f0 = (s.f0 * color).min(DVec3::ONE) * weight;
    let w = (1.0 - VoH).powi(5);
    let strength = layer.factor * smoothstep(0.0, 30.0, layer.thickness);
    let film_d = iridescent_fresnel(layer.ior, f0, layer.thickness, NoV);
    let film_m = iridescent_fresnel(layer.ior, s.base_color, layer.thickness, NoV);
    let f_dielectric = (f0 + (DVec3::splat(weight) - f0) * w).lerp(film_d, strength);
    let f_metal = (s.base_color + (DVec3::ONE - s.base_color) * w).lerp(film_m, strength);
    let dielectric = (1.0 - max3(f_dielectric)) * s.base_color * Fd_Lambert() + f_dielectric * lobe;
    dielectric.lerp(f_metal * lobe, s.metallic)
}

fn smoothstep(edge0: f64, edge1: f64, x: f64) -> f64 {
    let t = ((x - edge0) / (edge1 - edge0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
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

/// KHR_materials_specular's dielectric Fresnel at V·H: mix(min(F0·color, 1)·weight, weight,
/// (1 − V·H)⁵); the core's Schlick F0 without the extension.
pub fn dielectric_fresnel(s: &Surface, layer: Option<&SpecularLayer>, VoH: f64) -> DVec3 {
    let layer = layer.copied().unwrap_or(SpecularLayer { weight: 1.0, color: DVec3::ONE });
    let f0 = (s.f0 * layer.color).min(DVec3::ONE) * layer.weight;
    f0 + (DVec3::splat(layer.weight) - f0) * (1.0 - VoH.clamp(0.0, 1.0)).powi(5)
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
    let dielectric_fresnel = dielectric_fresnel(s, Some(layer), VoH);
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
    if let (Some(t), BrdfVariant::Khronos) = (layers.transmission, variant) {
        // Transmission with the core and specular lobes only (the other layers are not combined).
        return super::transmission::transmission_response(s, &t, layers.specular.as_ref(), v, l);
    }
    let mut base = if n_dot_l <= 0.0 {
        DVec3::ZERO
    } else {
        let f = match (layers.iridescence, layers.specular, variant) {
            (None, specular, BrdfVariant::Khronos) if layers.anisotropy.is_some_and(|a| a.strength > 0.0) => {
                let a = layers.anisotropy.expect("matched");
                super::anisotropy::brdf_anisotropic(s, &a, specular.as_ref(), v, l)
            }
            (Some(film), specular, BrdfVariant::Khronos) => brdf_iridescent(s, &film, specular.as_ref(), v, l),
            (None, Some(layer), BrdfVariant::Khronos) => brdf_specular(s, &layer, v, l),
            _ => brdf(variant, s, v, l),
        };
        f * n_dot_l
    };
    if let Some(sheen) = layers.sheen {
        if n_dot_l > 0.0 {
            let n_dot_v = s.normal.dot(v).max(1e-4);
            let m = max3(sheen.color);
            // Kept from going negative where E > 1 (grazing; the visibility is not energy
            // conserving, as the extension notes).
            let scaling = (1.0 - m * sheen_albedo_tabulated(n_dot_v, sheen.roughness))
                .min(1.0 - m * sheen_albedo_tabulated(n_dot_l, sheen.roughness))
                .max(0.0);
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
            iridescence: Some(IridescenceLayer { factor: 0.0, ior: 1.3, thickness: 300.0 }),
            anisotropy: None,
            transmission: None,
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
        // At grazing view E exceeds 1 (the Neubelt–Pettineo visibility is not energy
        // conserving); the layered response must still never be negative there.
        assert!(sheen_albedo(0.01, 0.07) > 1.0);
        let s = Surface { normal: DVec3::Z, base_color: DVec3::splat(0.5), metallic: 0.0, roughness: 0.5, f0: 0.04 };
        let layers = Layers { sheen: Some(SheenLayer { color: DVec3::ONE, roughness: 0.07 }), ..Default::default() };
        let v = DVec3::new((1.0f64 - 0.01 * 0.01).sqrt(), 0.0, 0.01);
        for k in 0..16 {
            let phi = k as f64 * 0.4;
            let l = DVec3::new(0.6 * phi.cos(), 0.6 * phi.sin(), 0.8);
            let r = layered_response(BrdfVariant::Khronos, &s, &layers, v, l);
            assert!(r.min_element() >= 0.0, "negative response {r} at grazing view");
        }
    }

    #[test]
    fn a_film_of_no_thickness_reflects_like_none_and_a_thin_one_tints() {
        let s = Surface {
            normal: DVec3::Z,
            base_color: DVec3::new(0.8, 0.3, 0.2),
            metallic: 0.3,
            roughness: 0.4,
            f0: 0.04,
        };
        let v = DVec3::new(0.3, 0.1, 0.9).normalize();
        let l = DVec3::new(-0.4, 0.2, 0.8).normalize();
        let plain = layered_response(BrdfVariant::Khronos, &s, &Layers::default(), v, l);
        let film = |thickness| Layers {
            iridescence: Some(IridescenceLayer { factor: 1.0, ior: 1.3, thickness }),
            ..Default::default()
        };
        let none = layered_response(BrdfVariant::Khronos, &s, &film(0.0), v, l);
        assert!((none - plain).abs().max_element() < 1e-12, "{none} vs {plain}");
        let tinted = layered_response(BrdfVariant::Khronos, &s, &film(400.0), v, l);
        assert!((tinted - plain).abs().max_element() > 1e-3, "a 400 nm film must change the reflection");
        // Per channel, the film's reflectance is a reflectance.
        for c in 0..3 {
            for k in 0..20 {
                let cos = 0.05 + 0.95 * k as f64 / 19.0;
                let r = iridescent_fresnel_channel(1.3, 0.04, 400.0, cos, c);
                assert!((0.0..=1.0).contains(&r), "channel {c} at cos {cos}: {r}");
            }
        }
    }
}

//! Self-tests of the CPU oracle (`glint::reference`), with no GPU: the NDF is normalised, the
//! BRDFs are reciprocal and lose energy, and the seed variant equals the design notes' listing.
#![allow(non_snake_case)]

mod common;

use glam::DVec3;
use glint::reference::brdf::{brdf, brdf_seed, Surface, D_GGX};
use glint::reference::quadrature::{directional_albedo, ndf_projected_area};
use glint::BrdfVariant;

use common::Rng;

#[test]
fn ggx_ndf_projected_area_is_one() {
    // ∫ D(h) (n·h) dω_h = 1 (Walter et al. 2007, eq. 4) for roughness 0.05 … 1.
    for i in 0..=19 {
        let roughness = 0.05 + 0.95 * i as f64 / 19.0;
        let area = ndf_projected_area(roughness * roughness);
        assert!((area - 1.0).abs() <= 1e-3, "roughness {roughness:.3}: ∫D(n·h)dω = {area:.6}");
    }
}

fn random_unit_upper(rng: &mut Rng, min_cos: f64) -> DVec3 {
    loop {
        let v = DVec3::new(rng.next_f64() * 2.0 - 1.0, rng.next_f64() * 2.0 - 1.0, rng.next_f64());
        let len = v.length();
        if len > 1e-3 && len <= 1.0 && v.z / len >= min_cos {
            return v / len;
        }
    }
}

fn random_surface(rng: &mut Rng) -> Surface {
    Surface {
        normal: DVec3::Z,
        base_color: DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()),
        metallic: rng.next_f64(),
        roughness: 0.05 + 0.95 * rng.next_f64(),
        f0: 0.04,
    }
}

#[test]
fn brdfs_are_reciprocal() {
    let mut rng = Rng::new(7);
    for variant in [BrdfVariant::Khronos, BrdfVariant::Seed] {
        for _ in 0..1000 {
            let s = random_surface(&mut rng);
            let (l, v) = (random_unit_upper(&mut rng, 0.01), random_unit_upper(&mut rng, 0.01));
            let (a, b) = (brdf(variant, &s, v, l), brdf(variant, &s, l, v));
            let err = (a - b).abs().max_element() / a.abs().max_element().max(1e-12);
            assert!(err < 1e-12, "{variant:?}: f(l,v)={a:?} f(v,l)={b:?}");
        }
    }
}

/// N·V × roughness grid of the energy tests.
fn albedo_grid() -> impl Iterator<Item = (f64, f64)> {
    (0..8).flat_map(|i| (0..8).map(move |j| (0.05 + 0.95 * i as f64 / 7.0, 0.05 + 0.95 * j as f64 / 7.0)))
}

fn white(metallic: f64, roughness: f64) -> Surface {
    Surface { normal: DVec3::Z, base_color: DVec3::ONE, metallic, roughness, f0: 0.04 }
}

#[test]
fn specular_lobes_never_create_energy() {
    // The microfacet lobe alone (a white metal: F = 1) reflects at most what arrives:
    // E(v) = ∫ f(l,v)(n·l) dω_l ≤ 1 on the whole grid, both variants. 1e-3 is the
    // quadrature's own error (the NDF test above checks it).
    for variant in [BrdfVariant::Khronos, BrdfVariant::Seed] {
        let mut worst: f64 = 0.0;
        for (n_dot_v, roughness) in albedo_grid() {
            let e = directional_albedo(variant, &white(1.0, roughness), n_dot_v).max_element();
            worst = worst.max(e);
            assert!(e <= 1.0 + 1e-3, "{variant:?} N·V {n_dot_v:.3} roughness {roughness:.3}: albedo {e:.5}");
        }
        println!("{variant:?} white metal: largest directional albedo {worst:.5}");
    }
}

#[test]
fn dielectric_energy_gain_is_bounded_by_view_fresnel() {
    // Both prescribed BRDFs weight the Lambert lobe by 1 − F(v·h) per light direction rather
    // than by what the specular layer actually reflects, so a white dielectric gains energy
    // away from normal incidence (glTF 2.0 Appendix B calls fresnel_mix an approximation).
    // This pins the size of that gain: 1 < E(v) ≤ 1 + F(0.04, N·V) where it occurs, and
    // E ≤ 1 (within quadrature error) at normal incidence.
    for variant in [BrdfVariant::Khronos, BrdfVariant::Seed] {
        let mut worst = (0.0, 0.0, 0.0);
        for (n_dot_v, roughness) in albedo_grid() {
            let e = directional_albedo(variant, &white(0.0, roughness), n_dot_v).max_element();
            let bound = 1.0 + glint::reference::brdf::F_Schlick_scalar(0.04, n_dot_v);
            assert!(e <= bound, "{variant:?} N·V {n_dot_v:.3} roughness {roughness:.3}: albedo {e:.5} > {bound:.5}");
            if e > worst.0 {
                worst = (e, n_dot_v, roughness);
            }
        }
        for j in 0..8 {
            let roughness = 0.05 + 0.95 * j as f64 / 7.0;
            let e = directional_albedo(variant, &white(0.0, roughness), 1.0).max_element();
            assert!(e <= 1.0 + 1e-3, "{variant:?} normal incidence, roughness {roughness:.3}: albedo {e:.5}");
        }
        println!(
            "{variant:?} white dielectric: largest directional albedo {:.4} at N·V {:.3}, roughness {:.3}",
            worst.0, worst.1, worst.2
        );
    }
}

/// The design notes' `PBR()` listing, transcribed literally (f64), including its N·L factor.
fn design_notes_pbr(N: DVec3, V: DVec3, L: DVec3, albedo: DVec3, roughness: f64, metalness: f64) -> DVec3 {
    #[allow(clippy::approx_constant)] // the listing's own constant, transcribed as printed
    const PI: f64 = 3.14159265359;
    let d_ggx = |NdotH: f64, roughness: f64| {
        let a = roughness * roughness;
        let a2 = a * a;
        let d = (NdotH * NdotH) * (a2 - 1.0) + 1.0;
        a2 / (PI * d * d)
    };
    let g_schlick = |NdotV: f64, roughness: f64| {
        let r = roughness + 1.0;
        let k = (r * r) / 8.0;
        NdotV / (NdotV * (1.0 - k) + k)
    };
    let f_schlick = |cos: f64, f0: DVec3| f0 + (DVec3::ONE - f0) * (1.0 - cos).powf(5.0);
    let H = (V + L).normalize();
    let NdotV = N.dot(V).max(0.0001);
    let NdotL = N.dot(L).max(0.0);
    let NdotH = N.dot(H).max(0.0);
    let VdotH = V.dot(H).max(0.0);
    let F0 = DVec3::splat(0.04).lerp(albedo, metalness);
    let D = d_ggx(NdotH, roughness);
    let G = g_schlick(NdotV, roughness) * g_schlick(NdotL, roughness);
    let F = f_schlick(VdotH, F0);
    let specular = (D * G * F) / (4.0 * NdotV * NdotL + 0.001);
    let kD = (DVec3::ONE - F) * (1.0 - metalness);
    let diffuse = kD * albedo / PI;
    (diffuse + specular) * NdotL
}

#[test]
fn seed_variant_equals_design_notes_listing() {
    let mut rng = Rng::new(2024);
    for _ in 0..20 {
        let s = random_surface(&mut rng);
        let (l, v) = (random_unit_upper(&mut rng, 0.0), random_unit_upper(&mut rng, 0.0));
        let ours = brdf_seed(&s, v, l) * s.normal.dot(l).max(0.0);
        let listing = design_notes_pbr(s.normal, v, l, s.base_color, s.roughness, s.metallic);
        let err = (ours - listing).abs().max_element();
        assert!(err <= 1e-6 * listing.max_element().max(1.0), "ours {ours:?} listing {listing:?}");
    }
}

#[test]
fn ggx_peak_matches_closed_form() {
    // D at N·H = 1 is 1/(π α²): an analytic spot value.
    for alpha in [0.01, 0.1, 0.5, 1.0] {
        let d = D_GGX(1.0, alpha);
        assert!((d - 1.0 / (std::f64::consts::PI * alpha * alpha)).abs() < 1e-9 * d);
    }
}

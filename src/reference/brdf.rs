//! BRDF terms and the two full BRDFs in f64, mirroring `shaders/include/brdf.glsl` and
//! `surface_shading.glsl`. Filament casing for the terms, as in the shaders.
#![allow(non_snake_case)]

use std::f64::consts::PI;

use glam::DVec3;

use crate::settings::BrdfVariant;
use crate::shader_interface::MIN_ROUGHNESS;

/// Smallest N·V used in shading (as the design notes clamp it).
pub const MIN_N_DOT_V: f64 = 1e-4;

pub fn clamp_roughness(roughness: f64) -> f64 {
    roughness.clamp(MIN_ROUGHNESS as f64, 1.0)
}

/// GGX normal distribution, Walter et al. 2007 eq. 33; α = roughness².
pub fn D_GGX(NoH: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    let d = NoH * NoH * (a2 - 1.0) + 1.0;
    a2 / (PI * d * d)
}

/// Height-correlated Smith visibility G2 / (4 N·L N·V), Heitz 2014 eq. 99.
pub fn V_SmithGGXCorrelated(NoV: f64, NoL: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    let lambda_v = NoL * (NoV * NoV * (1.0 - a2) + a2).sqrt();
    let lambda_l = NoV * (NoL * NoL * (1.0 - a2) + a2).sqrt();
    0.5 / (lambda_v + lambda_l)
}

/// Schlick-GGX single-direction masking with Karis 2013's k.
pub fn G_SchlickGGX(NoX: f64, k: f64) -> f64 {
    NoX / (NoX * (1.0 - k) + k)
}

pub fn G_Smith(NoV: f64, NoL: f64, k: f64) -> f64 {
    G_SchlickGGX(NoV, k) * G_SchlickGGX(NoL, k)
}

/// k for punctual lights: (roughness + 1)² / 8 (Karis 2013).
pub fn k_punctual(roughness: f64) -> f64 {
    (roughness + 1.0).powi(2) / 8.0
}

/// k for image-based lighting: α / 2 with α = roughness² (Karis 2013).
pub fn k_ibl(roughness: f64) -> f64 {
    roughness * roughness / 2.0
}

/// Schlick 1994 Fresnel with f90 = 1.
pub fn F_Schlick(f0: DVec3, VoH: f64) -> DVec3 {
    f0 + (DVec3::ONE - f0) * (1.0 - VoH).powi(5)
}

pub fn F_Schlick_scalar(f0: f64, VoH: f64) -> f64 {
    f0 + (1.0 - f0) * (1.0 - VoH).powi(5)
}

pub fn Fd_Lambert() -> f64 {
    1.0 / PI
}

/// What the BRDF needs to know about a surface point.
#[derive(Clone, Copy, Debug)]
pub struct Surface {
    pub normal: DVec3,
    pub base_color: DVec3,
    pub metallic: f64,
    /// Perceptual roughness, already passed through `clamp_roughness` by callers that shade.
    pub roughness: f64,
    /// Dielectric F0 (0.04 at IOR 1.5; KHR_materials_ior changes it).
    pub f0: f64,
}

/// glTF 2.0 Appendix B (DESIGN.md): (1−m)·[(1−F_d)·c/π + F_d·D·V] + m·F_m·D·V.
pub fn brdf_khronos(s: &Surface, v: DVec3, l: DVec3) -> DVec3 {
    let h = (v + l).normalize();
    let NoV = s.normal.dot(v).max(MIN_N_DOT_V);
    let NoL = s.normal.dot(l).clamp(0.0, 1.0);
    let NoH = s.normal.dot(h).clamp(0.0, 1.0);
    let VoH = v.dot(h).clamp(0.0, 1.0);
    let alpha = s.roughness * s.roughness;
    let specular = D_GGX(NoH, alpha) * V_SmithGGXCorrelated(NoV, NoL, alpha);
    let f_d = F_Schlick_scalar(s.f0, VoH);
    let f_m = F_Schlick(s.base_color, VoH);
    let dielectric = (1.0 - f_d) * s.base_color * Fd_Lambert() + DVec3::splat(f_d * specular);
    let metal = f_m * specular;
    dielectric * (1.0 - s.metallic) + metal * s.metallic
}

/// The design notes' BRDF (without its trailing N·L).
pub fn brdf_seed(s: &Surface, v: DVec3, l: DVec3) -> DVec3 {
    let h = (v + l).normalize();
    let NoV = s.normal.dot(v).max(MIN_N_DOT_V);
    let NoL = s.normal.dot(l).max(0.0);
    let NoH = s.normal.dot(h).max(0.0);
    let VoH = v.dot(h).max(0.0);
    let alpha = s.roughness * s.roughness;
    let f0 = DVec3::splat(s.f0).lerp(s.base_color, s.metallic);
    let f = F_Schlick(f0, VoH);
    let g = G_Smith(NoV, NoL, k_punctual(s.roughness));
    let specular = D_GGX(NoH, alpha) * g * f / (4.0 * NoV * NoL + 0.001);
    let kd = (DVec3::ONE - f) * (1.0 - s.metallic);
    kd * s.base_color * Fd_Lambert() + specular
}

pub fn brdf(variant: BrdfVariant, s: &Surface, v: DVec3, l: DVec3) -> DVec3 {
    match variant {
        BrdfVariant::Khronos => brdf_khronos(s, v, l),
        BrdfVariant::Seed => brdf_seed(s, v, l),
    }
}

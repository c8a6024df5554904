#ifndef BRDF_GLSL
#define BRDF_GLSL

// BRDF terms, each defined exactly once and mirrored in src/reference/brdf.rs (f64).
// alpha is always the GGX width α = roughness², roughness being the artist value.

#include "common.glsl"

// Perceptual roughness clamped to where fp32 GGX stays finite (see MIN_ROUGHNESS).
float clamp_roughness(float roughness) { return clamp(roughness, MIN_ROUGHNESS, 1.0); }

// GGX / Trowbridge-Reitz normal distribution. Walter et al. 2007, "Microfacet Models for
// Refraction through Rough Surfaces", eq. 33.
float D_GGX(float NoH, float alpha) {
    float a2 = alpha * alpha;
    float d = NoH * NoH * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Height-correlated Smith visibility V = G2 / (4 N·L N·V). Heitz 2014, "Understanding the
// Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 99; glTF 2.0 Appendix B.
float V_SmithGGXCorrelated(float NoV, float NoL, float alpha) {
    float a2 = alpha * alpha;
    float ggx_v = NoL * sqrt(NoV * NoV * (1.0 - a2) + a2);
    float ggx_l = NoV * sqrt(NoL * NoL * (1.0 - a2) + a2);
    return 0.5 / (ggx_v + ggx_l);
}

// Schlick-GGX single-direction masking. Schlick 1994 with Karis 2013's k ("Real Shading in
// Unreal Engine 4"): k = (roughness + 1)² / 8 for punctual lights, k = α / 2 for IBL.
float G_SchlickGGX(float NoX, float k) {
    return NoX / (NoX * (1.0 - k) + k);
}

// Separable Smith G2 built from G_SchlickGGX (the design notes' G_Smith).
float G_Smith(float NoV, float NoL, float k) {
    return G_SchlickGGX(NoV, k) * G_SchlickGGX(NoL, k);
}

float k_punctual(float roughness) { float r = roughness + 1.0; return r * r / 8.0; }
float k_ibl(float roughness) { return roughness * roughness / 2.0; }

// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", with f90 = 1.
vec3 F_Schlick(vec3 f0, float VoH) {
    return f0 + (1.0 - f0) * pow5(1.0 - VoH);
}
float F_Schlick(float f0, float VoH) {
    return f0 + (1.0 - f0) * pow5(1.0 - VoH);
}

// Lambertian diffuse, 1/π (albedo applied by the caller).
float Fd_Lambert() { return 1.0 / PI; }

// KHR_materials_sheen's distribution. Estevez & Kulla 2017, "Production Friendly Microfacet
// Sheen BRDF": D = (2 + 1/α)·sin(θh)^(1/α) / 2π.
float D_Charlie(float NoH, float alpha) {
    float inv_alpha = 1.0 / alpha;
    return (2.0 + inv_alpha) * pow(max(1.0 - NoH * NoH, 0.0), 0.5 * inv_alpha) / (2.0 * PI);
}

// The sheen visibility of Neubelt & Pettineo 2013 ("Crafting a Next-Gen Material Pipeline for
// The Order: 1886"): 1 / (4 (N·L + N·V − N·L N·V)).
float V_Neubelt(float NoV, float NoL) {
    return 1.0 / (4.0 * (NoL + NoV - NoL * NoV));
}

#endif

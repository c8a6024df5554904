#ifndef SURFACE_SHADING_GLSL
#define SURFACE_SHADING_GLSL

// Lobes combined into the two full BRDF variants (DESIGN.md, "Shading"). Each returns f(l, v)
// without the N·L factor; src/reference/brdf.rs mirrors both.

#include "brdf.glsl"

// Smallest N·V used in shading: keeps the specular denominator finite at the silhouette
// (the design notes clamp N·V to 1e-4 the same way).
const float MIN_N_DOT_V = 0.0001;

struct Surface {
    vec3 normal;        // unit shading normal
    vec3 base_color;    // linear
    float metallic;
    float roughness;    // perceptual, already clamped with clamp_roughness
    float f0;           // dielectric reflectance at normal incidence (0.04 for IOR 1.5)
    // The share of the dielectric's diffuse that is reflected, (1 − transmission)(1 − diffuse
    // transmission); read by the extensions' BRDFs only (1 without them).
    float diffuse_scale;
};

// glTF 2.0 Appendix B: f = (1-m)·mix(diffuse, spec, F_d) + m·F_m·spec, where F_d is the
// dielectric Fresnel (F0 = s.f0, 0.04 unless KHR_materials_ior says otherwise) and F_m the
// base-colour-tinted metal Fresnel.
vec3 brdf_khronos(Surface s, vec3 V, vec3 L) {
    vec3 H = normalize(V + L);
    float NoV = max(dot(s.normal, V), MIN_N_DOT_V);
    float NoL = saturate(dot(s.normal, L));
    float NoH = saturate(dot(s.normal, H));
    float VoH = saturate(dot(V, H));
    float alpha = s.roughness * s.roughness;
    float specular = D_GGX(NoH, alpha) * V_SmithGGXCorrelated(NoV, NoL, alpha);
    float f_dielectric = F_Schlick(s.f0, VoH);
    vec3 f_metal = F_Schlick(s.base_color, VoH);
    vec3 dielectric = (1.0 - f_dielectric) * s.base_color * Fd_Lambert() + f_dielectric * specular;
    vec3 metal = f_metal * specular;
    return mix(dielectric, metal, s.metallic);
}

// The design notes' listing: F0 = mix(0.04, albedo, m), kD = (1 - F)(1 - m),
// specular = D·G·F / (4 N·V N·L + 0.001) with Schlick-GGX k = (roughness + 1)² / 8.
vec3 brdf_seed(Surface s, vec3 V, vec3 L) {
    vec3 H = normalize(V + L);
    float NoV = max(dot(s.normal, V), MIN_N_DOT_V);
    float NoL = max(dot(s.normal, L), 0.0);
    float NoH = max(dot(s.normal, H), 0.0);
    float VoH = max(dot(V, H), 0.0);
    float alpha = s.roughness * s.roughness;
    vec3 f0 = mix(vec3(s.f0), s.base_color, s.metallic);
    vec3 F = F_Schlick(f0, VoH);
    float G = G_Smith(NoV, NoL, k_punctual(s.roughness));
    vec3 specular = D_GGX(NoH, alpha) * G * F / (4.0 * NoV * NoL + 0.001);
    vec3 kd = (1.0 - F) * (1.0 - s.metallic);
    return kd * s.base_color * Fd_Lambert() + specular;
}

vec3 evaluate_brdf(uint variant, Surface s, vec3 V, vec3 L) {
    return variant == BRDF_SEED ? brdf_seed(s, V, L) : brdf_khronos(s, V, L);
}

#endif

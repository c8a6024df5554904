#ifndef BAKE_GLSL
#define BAKE_GLSL

// Push constants shared by the IBL bakes (mirrored by render::ibl::bake_pass::BakeConstants).
layout(push_constant, std430) uniform BakeConstants {
    float source_texel_solid_angle;  // one texel of the source cube's level 0
    float roughness;                 // of the prefiltered level being written
    uint samples;
    uint _pad;
} bake;

// Mip level whose texels cover the solid angle one sample stands for (Colbert & Křivánek 2007,
// "GPU-Based Importance Sampling", GPU Gems 3 ch. 20): ½·log2(Ω_s / Ω_p) with
// Ω_s = 1 / (N·pdf), plus one level of bias for the box filter's footprint.
float sample_lod(float pdf, uint sample_count) {
    float omega_s = 1.0 / (float(sample_count) * max(pdf, 1e-8));
    return max(0.5 * log2(omega_s / bake.source_texel_solid_angle) + 1.0, 0.0);
}

// An orthonormal basis around n (Frisvad-style, robust at the poles via the branch).
mat3 tangent_frame(vec3 n) {
    vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(up, n));
    return mat3(t, cross(n, t), n);
}

#endif

#ifndef SHEEN_GLSL
#define SHEEN_GLSL

// KHR_materials_sheen: a Charlie sheen lobe over the base, which keeps what the sheen does not
// reflect. From the extension's text:
//   sheen_brdf = sheenColor · D_Charlie(α, N·H) · V_sheen(N·V, N·L),   α = sheenRoughness²
//   sheen_albedo_scaling = min(1 − max(sheenColor)·E(N·V), 1 − max(sheenColor)·E(N·L))
//   f = sheen_brdf + f_base · sheen_albedo_scaling
// with the Neubelt–Pettineo visibility ("Crafting a Next-Gen Material Pipeline for The Order:
// 1886", 2013), Filament's choice, for V_sheen. E is the sheen lobe's directional albedo, baked
// into a LUT (shaders/ibl/sheen_lut.comp). Under the environment: the Charlie-prefiltered cube
// about n times sheenColor · E(N·V). Mirrored in src/reference/layers.rs.

#include "ibl.glsl"

struct Sheen {
    vec3 color;       // sheenColorFactor × texture
    float roughness;  // perceptual, clamped to [MIN_SHEEN_ROUGHNESS, 1]
};

// E(μ): the sheen lobe's directional albedo at cos θ = μ (sheenColor = 1).
float sheen_albedo(float mu, float roughness) {
    return texture(sheen_lut, vec2(mu, roughness)).r;
}

// The sheen lobe under one light, cosine included.
vec3 sheen_punctual(Sheen sh, vec3 n, vec3 V, vec3 L) {
    float NoL = dot(n, L);
    if (NoL <= 0.0) {
        return vec3(0.0);
    }
    vec3 H = normalize(V + L);
    float NoV = max(dot(n, V), MIN_N_DOT_V);
    float alpha = sh.roughness * sh.roughness;
    return sh.color * D_Charlie(saturate(dot(n, H)), alpha) * V_Neubelt(NoV, NoL) * NoL;
}

// What the base keeps under the sheen for this view and light. With the Neubelt–Pettineo
// visibility E exceeds 1 at grazing angles (4.5 at N·V = 0.008, roughness 0.07; the extension
// warns this visibility is not energy conserving), so the scaling is kept from going negative.
float sheen_scaling(Sheen sh, float albedo_v, float albedo_l) {
    float m = max3(sh.color);
    return max(min(1.0 - m * albedo_v, 1.0 - m * albedo_l), 0.0);
}

vec3 sheen_ibl(Sheen sh, vec3 n, float albedo_v) {
    float max_lod = float(textureQueryLevels(sheen_map) - 1);
    vec3 light = textureLod(sheen_map, environment_direction(n), sh.roughness * max_lod).rgb;
    return light * sh.color * albedo_v * frame.environment_intensity;
}

#endif

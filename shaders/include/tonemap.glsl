#ifndef TONEMAP_GLSL
#define TONEMAP_GLSL

// Display transforms applied to radiance × exposure. Mirrored by src/reference/tonemap.rs;
// tests/tonemap.rs checks the GPU output against it.

#include "common.glsl"

// Stephen Hill's fit of the ACES RRT+ODT, as three.js / model-viewer apply it
// (https://github.com/selfshadow/ltc_code/blob/master/webgl/shaders/ltc/ltc_blit.fs), including
// three.js's 1/0.6 exposure scale. GLSL matrices are column-major: each vec3 is a column.
vec3 tonemap_aces(vec3 color) {
    const mat3 input_mat = mat3(
        vec3(0.59719, 0.07600, 0.02840),
        vec3(0.35458, 0.90834, 0.13383),
        vec3(0.04823, 0.01566, 0.83777));
    const mat3 output_mat = mat3(
        vec3(1.60475, -0.10208, -0.00327),
        vec3(-0.53108, 1.10813, -0.07276),
        vec3(-0.07367, -0.00605, 1.07602));
    vec3 v = input_mat * (color / 0.6);
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return saturate(output_mat * (a / b));
}

// Khronos PBR Neutral tone mapper
// (https://github.com/KhronosGroup/ToneMapping/tree/main/PBR_Neutral).
vec3 tonemap_neutral(vec3 color) {
    const float start_compression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < start_compression) {
        return saturate(color);
    }
    const float d = 1.0 - start_compression;
    float new_peak = 1.0 - d * d / (peak + d - start_compression);
    color *= new_peak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return saturate(mix(color, vec3(new_peak), g));
}

// Blender's AgX as three.js implements it (minimal AgX by iolite-engine.com with the Filament
// inset/outset matrices, in linear Rec.2020), followed by a gamut clamp.
vec3 agx_contrast(vec3 x) {
    vec3 x2 = x * x;
    vec3 x4 = x2 * x2;
    return 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2
        + 0.1191 * x - 0.00232;
}

vec3 tonemap_agx(vec3 color) {
    // ITU-R BT.2407 matrix, given row-major, hence the transpose.
    const mat3 rec2020_to_srgb = transpose(mat3(
        vec3(1.6605, -0.5876, -0.0728),
        vec3(-0.1246, 1.1329, -0.0083),
        vec3(-0.0182, -0.1006, 1.1187)));
    const mat3 inset = mat3(
        vec3(0.856627153315983, 0.137318972929847, 0.11189821299995),
        vec3(0.0951212405381588, 0.761241990602591, 0.0767994186031903),
        vec3(0.0482516061458583, 0.101439036467562, 0.811302368396859));
    const mat3 outset_inv = mat3(
        vec3(0.899796955911611, 0.11142098895748, 0.11142098895748),
        vec3(0.0871996192028351, 0.875575586156966, 0.0871996192028349),
        vec3(0.013003424885555, 0.0130034248855548, 0.801379391839686));
    const float min_ev = -12.47393;  // log2(2^-10 · 0.18)
    const float max_ev = 4.026069;   // log2(2^6.5 · 0.18)

    vec3 v = max(inverse(rec2020_to_srgb) * color, vec3(0.0));
    v = inset * v;
    v = (log2(max(v, vec3(1e-10))) - min_ev) / (max_ev - min_ev);
    v = agx_contrast(saturate(v));
    v = inverse(outset_inv) * v;
    v = pow(max(v, vec3(0.0)), vec3(2.2));
    return saturate(rec2020_to_srgb * v);
}

vec3 apply_tonemap(uint op, vec3 color) {
    if (op == TONEMAP_ACES) return tonemap_aces(color);
    if (op == TONEMAP_NEUTRAL) return tonemap_neutral(color);
    if (op == TONEMAP_AGX) return tonemap_agx(color);
    return saturate(color);
}

#endif

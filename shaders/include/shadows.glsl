#ifndef SHADOWS_GLSL
#define SHADOWS_GLSL

// Shadow-map lookups for the punctual lights (layers and matrices: src/render/shadows/views.rs).
// Filtering: percentage-closer filtering (Reeves et al. 1987) with four hardware-bilinear
// comparisons half a texel off the centre, together a 3×3-texel tent (weights 1-2-1 per
// axis), a soft edge about two texels wide; one lookup per light and pixel (two in a cascade
// blend band), since llvmpipe runs every branch a light's kind could take. Bias: the receiver is pushed along its
// geometric normal by its texel footprint, more the more grazing the light (normal offset,
// Holbert 2011), and casters are drawn with a slope-scaled depth bias.

#include "bindings.glsl"
#include "common.glsl"

layout(set = SET_FRAME, binding = BINDING_SHADOW_MAPS) uniform sampler2DArrayShadow shadow_maps;
// A uniform block for the same reason as the lights' (bindings.glsl).
layout(set = SET_FRAME, binding = BINDING_SHADOWS, std140) uniform ShadowBlock {
    GpuShadow shadows[MAX_SHADOW_LAYERS];
};

// Texels of normal offset: at normal incidence, and added towards grazing incidence.
const float SHADOW_NORMAL_OFFSET = 0.6;
const float SHADOW_GRAZING_OFFSET = 1.8;

// The fraction of the filtered comparisons that see `position` lit in `layer` (1 outside the
// map), the receiver first moved off its surface along the geometric normal by its footprint in
// the layer's texels, more the more grazing the light.
// `orthographic`: the layer is a directional light's cascade (a constant where the light's kind
// is), whose texel footprint does not grow with distance and whose clip w is exactly 1, so that
// neither the distance nor the division is computed.
float shadow_pcf(uint layer, vec3 position, vec3 geometric, float NoL, vec3 light_position, bool orthographic) {
    GpuShadow s = shadows[layer];
    float texel = orthographic ? s.params.x : s.params.x * (s.params.y > 0.5 ? distance(position, light_position) : 1.0);
    float sine = sqrt(saturate(1.0 - NoL * NoL));
    vec3 receiver = position + geometric * texel * (SHADOW_NORMAL_OFFSET + SHADOW_GRAZING_OFFSET * sine);
    vec4 clip = s.view_proj * vec4(receiver, 1.0);
    vec3 ndc = orthographic ? clip.xyz : clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (clip.w <= 0.0 || any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z >= 1.0) {
        return 1.0;
    }
    vec2 half_texel = 0.5 / vec2(textureSize(shadow_maps, 0).xy);
    float lit = 0.0;
    for (int y = -1; y <= 1; y += 2) {
        for (int x = -1; x <= 1; x += 2) {
            lit += texture(shadow_maps, vec4(uv + vec2(x, y) * half_texel, float(layer), ndc.z));
        }
    }
    return lit * 0.25;
}

// The cascade a view depth falls in (cascade_count when beyond the last).
uint cascade_at(float depth) {
    uint i = 0u;
    while (i < frame.cascade_count && depth > frame.cascade_splits[i]) {
        ++i;
    }
    return i;
}

// How much of light `light`, of kind `kind` (a constant, as for light_incident), reaches
// `position` (1 lit, 0 in shadow).
float shadow_visibility(uint kind, GpuLight light, vec3 position, vec3 geometric, vec3 L) {
    if (light.shadow == SHADOW_NONE) {
        return 1.0;
    }
    float NoL = dot(geometric, L);
    uint layer = light.shadow;
    // Weight of this layer against the next cascade's (1: no blend).
    float keep = 1.0;
    if (kind == LIGHT_DIRECTIONAL) {
        float depth = dot(position - frame.camera_position.xyz, frame.camera_forward.xyz);
        uint i = cascade_at(depth);
        if (i >= frame.cascade_count) {
            return 1.0;
        }
        layer += i;
        // Blended into the next cascade over the last `cascade_blend` of this one.
        float start = i == 0u ? 0.0 : frame.cascade_splits[i - 1u];
        float end = frame.cascade_splits[i];
        keep = i + 1u < frame.cascade_count ? saturate((end - depth) / max((end - start) * frame.cascade_blend, 1e-6)) : 1.0;
    } else if (kind == LIGHT_POINT) {
        // The cube face of the light-to-point direction's major axis: +X, −X, +Y, −Y, +Z, −Z.
        vec3 d = position - light.position;
        vec3 a = abs(d);
        layer += a.x >= a.y && a.x >= a.z ? (d.x > 0.0 ? 0u : 1u) : a.y >= a.z ? (d.y > 0.0 ? 2u : 3u) : (d.z > 0.0 ? 4u : 5u);
    }
    bool orthographic = kind == LIGHT_DIRECTIONAL;
    float lit = shadow_pcf(layer, position, geometric, NoL, light.position, orthographic);
    if (keep < 1.0) {
        lit = mix(shadow_pcf(layer + 1u, position, geometric, NoL, light.position, orthographic), lit, keep);
    }
    return lit;
}

// DEBUG_VIEW_SHADOWS' tint of a directional cascade.
vec3 cascade_tint(vec3 position) {
    float depth = dot(position - frame.camera_position.xyz, frame.camera_forward.xyz);
    uint i = cascade_at(depth);
    const vec3 tints[5] = vec3[5](vec3(1.0, 0.45, 0.45), vec3(0.45, 1.0, 0.45), vec3(0.45, 0.55, 1.0), vec3(1.0, 1.0, 0.4), vec3(1.0));
    return frame.cascade_count > 0u ? tints[min(i, 4u)] : vec3(1.0);
}

#endif

#ifndef SHADOWS_GLSL
#define SHADOWS_GLSL

// Shadow-map lookups for the punctual lights (layers and matrices: src/render/shadows/views.rs).
// Filtering: percentage-closer filtering (Reeves et al. 1987) over a 3×3 grid of hardware 2×2
// comparisons, a soft edge about three texels wide. Bias: the receiver is pushed along its
// geometric normal by its texel footprint, more the more grazing the light (normal offset,
// Holbert 2011), and casters are drawn with a slope-scaled depth bias.

#include "bindings.glsl"
#include "common.glsl"

layout(set = SET_FRAME, binding = BINDING_SHADOW_MAPS) uniform sampler2DArrayShadow shadow_maps;
layout(set = SET_FRAME, binding = BINDING_SHADOWS, std430) readonly buffer ShadowBlock {
    GpuShadow shadows[];
};

// Texels of normal offset: at normal incidence, and added towards grazing incidence.
const float SHADOW_NORMAL_OFFSET = 0.6;
const float SHADOW_GRAZING_OFFSET = 1.8;

// The fraction of 3×3 filtered comparisons that see `position` lit in `layer` (1 outside the map).
float shadow_pcf(uint layer, vec3 position) {
    vec4 clip = shadows[layer].view_proj * vec4(position, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (clip.w <= 0.0 || any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z >= 1.0) {
        return 1.0;
    }
    vec2 texel = 1.0 / vec2(textureSize(shadow_maps, 0).xy);
    float lit = 0.0;
    for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
            lit += texture(shadow_maps, vec4(uv + vec2(x, y) * texel, float(layer), ndc.z));
        }
    }
    return lit / 9.0;
}

// The receiver moved off its surface by its footprint in `layer`'s texels.
vec3 shadow_receiver(uint layer, vec3 position, vec3 geometric, float NoL, vec3 light_position) {
    GpuShadow s = shadows[layer];
    float texel = s.params.x * (s.params.y > 0.5 ? distance(position, light_position) : 1.0);
    float sine = sqrt(saturate(1.0 - NoL * NoL));
    return position + geometric * texel * (SHADOW_NORMAL_OFFSET + SHADOW_GRAZING_OFFSET * sine);
}

// The cascade a view depth falls in (cascade_count when beyond the last).
uint cascade_at(float depth) {
    uint i = 0u;
    while (i < frame.cascade_count && depth > frame.cascade_splits[i]) {
        ++i;
    }
    return i;
}

// How much of light `light` reaches `position` (1 lit, 0 in shadow).
float shadow_visibility(GpuLight light, vec3 position, vec3 geometric, vec3 L) {
    if (light.shadow == SHADOW_NONE) {
        return 1.0;
    }
    float NoL = dot(geometric, L);
    if (light.kind == LIGHT_DIRECTIONAL) {
        float depth = dot(position - frame.camera_position.xyz, frame.camera_forward.xyz);
        uint i = cascade_at(depth);
        if (i >= frame.cascade_count) {
            return 1.0;
        }
        uint layer = light.shadow + i;
        float lit = shadow_pcf(layer, shadow_receiver(layer, position, geometric, NoL, vec3(0.0)));
        // Blend into the next cascade over the last `cascade_blend` of this one.
        float start = i == 0u ? 0.0 : frame.cascade_splits[i - 1u];
        float end = frame.cascade_splits[i];
        float t = (end - depth) / max((end - start) * frame.cascade_blend, 1e-6);
        if (t < 1.0 && i + 1u < frame.cascade_count) {
            uint next = layer + 1u;
            float lit_next = shadow_pcf(next, shadow_receiver(next, position, geometric, NoL, vec3(0.0)));
            lit = mix(lit_next, lit, t);
        }
        return lit;
    }
    uint layer = light.shadow;
    if (light.kind == LIGHT_POINT) {
        // The cube face of the light-to-point direction's major axis: +X, −X, +Y, −Y, +Z, −Z.
        vec3 d = position - light.position;
        vec3 a = abs(d);
        layer += a.x >= a.y && a.x >= a.z ? (d.x > 0.0 ? 0u : 1u) : a.y >= a.z ? (d.y > 0.0 ? 2u : 3u) : (d.z > 0.0 ? 4u : 5u);
    }
    return shadow_pcf(layer, shadow_receiver(layer, position, geometric, NoL, light.position));
}

// DEBUG_VIEW_SHADOWS' tint of a directional cascade.
vec3 cascade_tint(vec3 position) {
    float depth = dot(position - frame.camera_position.xyz, frame.camera_forward.xyz);
    uint i = cascade_at(depth);
    const vec3 tints[5] = vec3[5](vec3(1.0, 0.45, 0.45), vec3(0.45, 1.0, 0.45), vec3(0.45, 0.55, 1.0), vec3(1.0, 1.0, 0.4), vec3(1.0));
    return frame.cascade_count > 0u ? tints[min(i, 4u)] : vec3(1.0);
}

#endif

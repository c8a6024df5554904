#ifndef LIGHTS_GLSL
#define LIGHTS_GLSL

// KHR_lights_punctual evaluation: attenuation and the sum over the frame's lights.
// Mirrored by src/reference/lights.rs.

#include "common.glsl"
#include "types.glsl"
#include "surface_shading.glsl"

// Inverse-square falloff with the smooth range window recommended by KHR_lights_punctual:
// clamp(1 - (d / range)^4, 0, 1) / d². range <= 0 means infinite.
float range_attenuation(float range, float distance) {
    float inv_square = 1.0 / max(distance * distance, 1e-8);
    if (range <= 0.0) {
        return inv_square;
    }
    float ratio = distance / range;
    float ratio2 = ratio * ratio;
    return saturate(1.0 - ratio2 * ratio2) * inv_square;
}

// KHR_lights_punctual spot cone: t = saturate(cos θ · scale + offset), attenuation t².
float spot_attenuation(GpuLight light, vec3 to_light) {
    float cd = dot(light.direction, -to_light);
    float t = saturate(cd * light.spot_scale + light.spot_offset);
    return t * t;
}

// Incident radiance scale (intensity × colour × attenuation) and the unit direction towards
// the light, for a surface point. `kind` (LIGHT_*) is the light's, given by the caller as a
// constant: the shader loops over each kind's lights apart, so that this folds to one kind's
// arithmetic (llvmpipe would run every kind's under an execution mask).
vec3 light_incident(uint kind, GpuLight light, vec3 position, out vec3 L) {
    if (kind == LIGHT_DIRECTIONAL) {
        L = -light.direction;
        return light.color * light.intensity;
    }
    vec3 to_light = light.position - position;
    float distance = length(to_light);
    L = to_light / max(distance, 1e-8);
    float attenuation = range_attenuation(light.range, distance);
    if (kind == LIGHT_SPOT) {
        attenuation *= spot_attenuation(light, L);
    }
    return light.color * light.intensity * attenuation;
}

#endif

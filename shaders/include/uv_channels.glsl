#ifndef UV_CHANNELS_GLSL
#define UV_CHANNELS_GLSL

// A texture slot's UV (its set through its KHR_texture_transform), and a material's UV
// channels: up to two (UV set, transform) pairs that its texture slots read, applied per vertex so that the fragment stage samples the interpolated result
// with implicit derivatives (see SPEC_UV_CHANNEL_A_SLOTS). Each channel is computed from the
// lowest slot of its bit mask; every slot of the mask has the same set and transform.

#include "bindings.glsl"

layout(constant_id = SPEC_UV_CHANNEL_A_SLOTS) const uint UV_CHANNEL_A_SLOTS = 0u;
layout(constant_id = SPEC_UV_CHANNEL_B_SLOTS) const uint UV_CHANNEL_B_SLOTS = 0u;

// Texture slot `slot`'s UV set (0 or 1) and its 3×2 KHR_texture_transform, applied as
// vec3(uv, 1) · row for rows r0 and r1.
struct SlotUv {
    uint set;
    vec3 r0;
    vec3 r1;
};

SlotUv slot_uv(GpuMaterial m, uint slot) {
    return SlotUv(min(m.tex_coords[slot / 4u][slot % 4u], 1u), m.uv_transforms[2u * slot].xyz,
        m.uv_transforms[2u * slot + 1u].xyz);
}

// A UV through the transform.
vec2 transform_uv(SlotUv t, vec2 uv) {
    return vec2(dot(t.r0.xy, uv) + t.r0.z, dot(t.r1.xy, uv) + t.r1.z);
}

// A UV derivative through the transform's linear part.
vec2 transform_uv_derivative(SlotUv t, vec2 d) {
    return vec2(dot(t.r0.xy, d), dot(t.r1.xy, d));
}

// Slot `slot`'s UV set through its transform.
vec2 transformed_uv(GpuMaterial m, uint slot, vec2 uv0, vec2 uv1) {
    SlotUv t = slot_uv(m, slot);
    return transform_uv(t, t.set == 0u ? uv0 : uv1);
}

// Channel A in xy, B in zw (0 where the pipeline has no such channel).
vec4 uv_channels(GpuMaterial m, vec2 uv0, vec2 uv1) {
    vec4 channels = vec4(0.0);
    if (UV_CHANNEL_A_SLOTS != 0u) {
        channels.xy = transformed_uv(m, uint(findLSB(UV_CHANNEL_A_SLOTS)), uv0, uv1);
    }
    if (UV_CHANNEL_B_SLOTS != 0u) {
        channels.zw = transformed_uv(m, uint(findLSB(UV_CHANNEL_B_SLOTS)), uv0, uv1);
    }
    return channels;
}

#endif

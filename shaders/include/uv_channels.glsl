#ifndef UV_CHANNELS_GLSL
#define UV_CHANNELS_GLSL

// A material's UV channels: up to two (UV set, KHR_texture_transform) pairs that its texture
// slots read, applied per vertex so that the fragment stage samples the interpolated result
// with implicit derivatives (see SPEC_UV_CHANNEL_A_SLOTS). Each channel is computed from the
// lowest slot of its bit mask; every slot of the mask has the same set and transform.

#include "bindings.glsl"

layout(constant_id = SPEC_UV_CHANNEL_A_SLOTS) const uint UV_CHANNEL_A_SLOTS = 0u;
layout(constant_id = SPEC_UV_CHANNEL_B_SLOTS) const uint UV_CHANNEL_B_SLOTS = 0u;

// Slot `slot`'s UV set through its 3×2 transform (rows r0, r1: vec3(uv, 1) · row).
vec2 transformed_uv(GpuMaterial m, uint slot, vec2 uv0, vec2 uv1) {
    vec2 uv = m.tex_coords[slot / 4u][slot % 4u] == 0u ? uv0 : uv1;
    vec3 r0 = m.uv_transforms[2u * slot].xyz;
    vec3 r1 = m.uv_transforms[2u * slot + 1u].xyz;
    return vec2(dot(r0.xy, uv) + r0.z, dot(r1.xy, uv) + r1.z);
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

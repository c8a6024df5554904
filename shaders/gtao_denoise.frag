#version 450
// Ambient-occlusion denoise: over the 4×4 box that holds each of gtao.frag's 16 slice patterns
// once, the sum of the slices' visibility over the sum of what it would be unoccluded (a ratio
// estimator, exactly 1 on an open surface), neighbours at another depth (more than a tenth of
// the view distance away) weighted down so that occlusion does not bleed across silhouettes.
// Clamped to [0, 1].

#include "gtao.glsl"

layout(set = 0, binding = BINDING_AO_INPUT) uniform sampler2D raw_visibility;
layout(location = 0) out float visibility_out;

void main() {
    ivec2 size = textureSize(depth_map, 0);
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec2 fsize = vec2(size);
    float depth = depth_at(pixel);
    if (depth <= 0.0) {
        visibility_out = 1.0;
        return;
    }
    float distance_here = length(view_position(pixel, depth, fsize));
    vec2 sum = vec2(0.0);
    for (int y = -2; y <= 1; ++y) {
        for (int x = -2; x <= 1; ++x) {
            ivec2 q = clamp(pixel + ivec2(x, y), ivec2(0), size - 1);
            float d = depth_at(q);
            if (d <= 0.0) {
                continue;
            }
            float there = length(view_position(q, d, fsize));
            float w = saturate(1.0 - abs(there - distance_here) / (0.1 * distance_here));
            sum += w * texelFetch(raw_visibility, q, 0).rg;
        }
    }
    visibility_out = saturate(sum.x / max(sum.y, 1e-6));
}

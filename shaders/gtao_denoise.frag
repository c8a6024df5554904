#version 450
// Ambient-occlusion denoise: over the 4×4 box that holds each of gtao.frag's 16 slice patterns
// once, the sum of the slices' visibility over the sum of what it would be unoccluded (a ratio
// estimator, exactly 1 on an open surface), neighbours at another depth (more than a tenth of
// the view depth away) weighted down so that occlusion does not bleed across silhouettes.
// Clamped to [0, 1].

#include "gtao.glsl"

layout(set = 0, binding = BINDING_AO_INPUT) uniform sampler2D raw_visibility;
layout(location = 0) out float visibility_out;

void main() {
    ivec2 size = textureSize(raw_visibility, 0);
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 here = texelFetch(raw_visibility, pixel, 0);
    if (here.w == 0.0) {
        visibility_out = 1.0;  // background
        return;
    }
    vec2 sum = vec2(0.0);
    for (int y = -2; y <= 1; ++y) {
        for (int x = -2; x <= 1; ++x) {
            vec4 there = texelFetch(raw_visibility, clamp(pixel + ivec2(x, y), ivec2(0), size - 1), 0);
            // The neighbour's view depth over this one's, from their log2 (w: 0 on the background).
            float ratio = exp2(there.z - here.z);
            float w = there.w * saturate(1.0 - abs(ratio - 1.0) / 0.1);
            sum += w * there.xy;
        }
    }
    visibility_out = saturate(sum.x / max(sum.y, 1e-6));
}

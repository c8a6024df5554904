#version 450
// Ambient-occlusion denoise (and upsample, when GTAO ran at half resolution): each pixel takes,
// over the 4×4 box of GTAO texels nearest it (which holds each of gtao.frag's 16 slice patterns
// once), the sum of the slices' visibility over the sum of what it would be unoccluded (a ratio
// estimator, exactly 1 on an open surface). Texels at another depth than this pixel's own (more
// than a tenth of its view depth away) are weighted down, so that occlusion does not bleed
// across silhouettes (at half resolution: a joint bilateral upsample). Where no texel of the
// box lies at this pixel's depth (a feature thinner than a texel), the nearest in depth stands
// in. Clamped to [0, 1].

#include "gtao.glsl"

layout(set = 0, binding = BINDING_AO_INPUT) uniform sampler2D raw_visibility;
layout(location = 0) out float visibility_out;

void main() {
    ivec2 raw_size = textureSize(raw_visibility, 0);
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = depth_at(pixel);
    if (depth <= 0.0) {
        visibility_out = 1.0;  // background
        return;
    }
    // As gtao.frag stores it, rounded to half precision like the stored values, so that a
    // texel at this very depth weighs fully.
    float here = unpackHalf2x16(packHalf2x16(vec2(log2(max(view_depth(depth), 1e-30)), 0.0))).x;
    // The box whose centre is nearest this pixel's centre, in GTAO texels (at full resolution
    // two texels before the pixel's own and one after, in each axis).
    float scale = float(ao_scale());
    vec2 at = (vec2(pixel) + 0.5) / scale;
    ivec2 base = ivec2(floor(at - 1.5 - 0.5 / scale));
    vec2 sum = vec2(0.0);
    vec2 nearest = vec2(1.0);
    float nearest_gap = 1e30;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            vec4 there = texelFetch(raw_visibility, clamp(base + ivec2(x, y), ivec2(0), raw_size - 1), 0);
            // The texel's view depth over this pixel's, from their log2 (w: 0 on the background).
            float gap = abs(exp2(there.z - here) - 1.0);
            sum += there.w * saturate(1.0 - gap / 0.1) * there.xy;
            if (there.w > 0.0 && gap < nearest_gap) {
                nearest_gap = gap;
                nearest = there.xy;
            }
        }
    }
    vec2 estimate = sum.y > 1e-6 ? sum : nearest;
    visibility_out = saturate(estimate.x / max(estimate.y, 1e-6));
}

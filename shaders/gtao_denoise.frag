#version 450
// Ambient-occlusion denoise (and upsample, when GTAO ran at half resolution): each pixel takes,
// over the 4×4 box of GTAO texels nearest it (which holds each of gtao.frag's 16 slice patterns
// once), the sum of the slices' visibility over the sum of what it would be unoccluded (a ratio
// estimator, exactly 1 on an open surface). Texels at another depth than this pixel's own (more
// than a tenth of its view depth away) are weighted down, so that occlusion does not bleed
// across silhouettes (at half resolution: a joint bilateral upsample). Where no texel of the
// box lies at this pixel's depth (a feature thinner than a texel), the nearest in depth stands
// in. Clamped to [0, 1]. Drawn only where the pre-pass drew a surface (a depth test against
// it); the background keeps the target's clear value, 1.

#include "gtao.glsl"

// The depth test that skips the background runs before shading (nothing here writes depth
// or discards).
layout(early_fragment_tests) in;

layout(set = 0, binding = BINDING_AO_INPUT) uniform usampler2D raw_visibility;
layout(location = 0) out float visibility_out;

void main() {
    ivec2 raw_size = textureSize(raw_visibility, 0);
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = depth_at(pixel);
    // As gtao.frag stores it, so that a texel at this very depth weighs fully.
    float inverse_here = 1.0 / surface_view_depth(depth);
    // The box whose centre is nearest this pixel's centre, in GTAO texels (at full resolution
    // two texels before the pixel's own and one after, in each axis).
    float scale = float(ao_scale());
    vec2 at = (vec2(pixel) + 0.5) / scale;
    ivec2 base = ivec2(floor(at - 1.5 - 0.5 / scale));
    vec2 sum = vec2(0.0);
    vec2 nearest = vec2(1.0);
    float nearest_gap = 1e30;
    // The box as four 2×2 footprints, each gathered once per channel (clamped at the edges like
    // the sampler): on llvmpipe a gather costs about what one texel fetch does.
    vec2 texel = 1.0 / vec2(raw_size);
    for (int y = 0; y < 4; y += 2) {
        for (int x = 0; x < 4; x += 2) {
            vec2 centre = vec2(base + ivec2(x + 1, y + 1)) * texel;
            uvec4 packed = textureGather(raw_visibility, centre, 0);
            vec4 there_z = uintBitsToFloat(textureGather(raw_visibility, centre, 1));
            for (int i = 0; i < 4; ++i) {
                vec2 integrals = unpackHalf2x16(packed[i]);
                // The texel's view depth over this pixel's (the background, at 0, weighs nothing).
                float gap = abs(there_z[i] * inverse_here - 1.0);
                sum += saturate(1.0 - 10.0 * gap) * integrals;  // 0 from a tenth apart
                if (there_z[i] > 0.0 && gap < nearest_gap) {
                    nearest_gap = gap;
                    nearest = integrals;
                }
            }
        }
    }
    vec2 estimate = sum.y > 1e-6 ? sum : nearest;
    visibility_out = saturate(estimate.x / max(estimate.y, 1e-6));
}

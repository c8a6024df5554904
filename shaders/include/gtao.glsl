#ifndef GTAO_GLSL
#define GTAO_GLSL

// What both ambient-occlusion passes (full-screen fragment passes) share: the camera's depth pre-pass (reverse-Z, 0 at
// infinity) and how a pixel's view-space position is rebuilt from it.

#include "common.glsl"

layout(set = 0, binding = BINDING_AO_DEPTH) uniform sampler2D depth_map;

layout(push_constant) uniform AoParams {
    mat4 inverse_projection;  // clip → view space
    // x: radius (world units), y: pixels per world unit at view distance 1 (perspective) or
    // at any distance (orthographic), z: 1 orthographic, w: fraction of the radius where the
    // occluders start to fade out
    vec4 params;
    // x: output pixels per GTAO texel along each axis (1, or 2 at half resolution)
    uvec4 layout_;
} ao;

int ao_scale() { return int(ao.layout_.x); }

bool orthographic() { return ao.params.z > 0.5; }

// The view-space point at image position `at` (pixel centres at +0.5) and `depth`; `texel`:
// one over the depth's size. Row 0 is the top of the image (the forward pass's viewport is
// flipped: NDC +Y up). The inverse projection's z and w rows do not depend on the image
// position (see view_depth), so that this is the matrix product with the terms known to be 0
// left out and one division instead of three (llvmpipe divides exactly, lane by lane).
vec3 view_position_at(vec2 at, float depth, vec2 texel) {
    vec2 ndc = at * texel * vec2(2.0, -2.0) + vec2(-1.0, 1.0);
    mat4 m = ao.inverse_projection;
    vec2 xy = m[0].xy * ndc.x + m[1].xy * ndc.y + m[2].xy * depth + m[3].xy;
    float z = m[2].z * depth + m[3].z;
    return vec3(xy, z) * (1.0 / (m[2].w * depth + m[3].w));
}

// The view-space point a pixel (its centre) shows at `depth`.
vec3 view_position(ivec2 pixel, float depth, vec2 texel) {
    return view_position_at(vec2(pixel) + 0.5, depth, texel);
}

// The view-space distance in front of the camera (−z) at `depth`. Glint's perspective and
// orthographic projections (symmetric or not) leave view z and w independent of the image
// position, so two rows of the inverse projection give it: far cheaper than view_position.
float view_depth(float depth) {
    mat4 m = ao.inverse_projection;
    return -(m[2].z * depth + m[3].z) / (m[2].w * depth + m[3].w);
}

// The view depth of a surface, above 0 (an orthographic near plane is at 0), where 0 marks the
// background in what gtao.frag writes.
float surface_view_depth(float depth) {
    return max(view_depth(depth), 1e-30);
}

float depth_at(ivec2 pixel) {
    return texelFetch(depth_map, pixel, 0).r;
}

// The depth interpolated bilinearly at image position `at` (four texels gathered: depth formats
// need not filter). Reverse-Z depth is proportional to 1/z, which is affine in image space over
// a plane, so that an interpolated sample lies exactly on the plane. 0 (background) when any of
// the four is background.
float depth_between(vec2 at, vec2 texel) {
    // Gathered at the corner the four texels share, so that the texels the sampler picks are
    // exactly the ones the weights below are for (at `at` itself its rounding could pick the
    // next texel when the weight is near 0 or 1).
    vec2 corner = floor(at - 0.5) + 1.0;
    vec4 d = textureGather(depth_map, corner * texel, 0);  // (0,1), (1,1), (1,0), (0,0)
    if (min(min(d.x, d.y), min(d.z, d.w)) <= 0.0) {
        return 0.0;
    }
    vec2 f = at - 0.5 - (corner - 1.0);
    return mix(mix(d.w, d.z, f.x), mix(d.x, d.y, f.x), f.y);
}

// Spatial noise repeating every 4×4 pixels (a Bayer matrix, 0..15), so that a 4×4 box sees
// each of its values once.
uint bayer4(ivec2 pixel) {
    const uint m[16] = uint[16](0u, 8u, 2u, 10u, 12u, 4u, 14u, 6u, 3u, 11u, 1u, 9u, 15u, 7u, 13u, 5u);
    return m[(pixel.y & 3) * 4 + (pixel.x & 3)];
}

#endif

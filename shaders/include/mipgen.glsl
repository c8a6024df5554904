#ifndef MIPGEN_GLSL
#define MIPGEN_GLSL

// One mip level of an 8-bit texture from the level above: a 2×2 box filter, done as one
// bilinear tap at the corner shared by the four source texels. The source view decodes sRGB,
// so the average is taken in linear light; the destination is the image's UNORM view, so the
// result is re-encoded when the texture is sRGB. The including shader defines
// MIP_DESTINATION_FORMAT, the storage format qualifier of its images (rgba8, r8 or rg8).

#include "common.glsl"
#include "color.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(constant_id = SPEC_MIP_ENCODE_SRGB) const uint ENCODE_SRGB = 0u;

layout(set = 0, binding = BINDING_MIP_SOURCE) uniform sampler2D source;
layout(set = 0, binding = BINDING_MIP_DESTINATION, MIP_DESTINATION_FORMAT) uniform writeonly image2D destination;

void main() {
    ivec2 size = imageSize(destination);
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, size))) {
        return;
    }
    vec4 c = textureLod(source, (vec2(texel) + 0.5) / vec2(size), 0.0);
    if (ENCODE_SRGB != 0u) {
        c.rgb = srgb_encode(c.rgb);
    }
    imageStore(destination, texel, c);
}

#endif

#version 450
// One mip level of a cube map from the level above: per face, the mean of each 2×2 block
// weighted by the texels' solid angles, so that every level holds the true average radiance
// over the solid angle its texel covers. A plain box mean over-weights texels near the face
// corners (their solid angle is up to 3^1.5 ≈ 5× smaller than at the centre); the coarse
// levels the irradiance and prefilter bakes read (Colbert & Křivánek's mip-filtered samples)
// then move light towards the corners: up to 10 % error in irradiance with an indoor
// panorama (lightroom_14b) before this weighting.

#include "common.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform sampler2DArray source;   // level N − 1
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba16f) uniform writeonly image2DArray destination;

// Solid angle of a texel at face coordinates st ∈ [−1, 1]², up to the constant (2/size)²:
// dω = dA / (1 + s² + t²)^{3/2}.
float texel_weight(ivec2 texel, float source_size) {
    vec2 st = (vec2(texel) + 0.5) / source_size * 2.0 - 1.0;
    float r2 = 1.0 + dot(st, st);
    return 1.0 / (r2 * sqrt(r2));
}

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    ivec2 size = imageSize(destination).xy;
    if (any(greaterThanEqual(id.xy, size))) {
        return;
    }
    float source_size = float(size.x * 2);
    vec4 sum = vec4(0.0);
    float weight = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 texel = id.xy * 2 + ivec2(i & 1, i >> 1);
        float w = texel_weight(texel, source_size);
        sum += w * texelFetch(source, ivec3(texel, id.z), 0);
        weight += w;
    }
    imageStore(destination, id, sum / weight);
}

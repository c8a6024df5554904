#version 450
// One mip level of a cube map from the level above: per face, the 2×2 box average.

#include "common.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform sampler2DArray source;   // level N − 1
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba16f) uniform writeonly image2DArray destination;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    ivec2 size = imageSize(destination).xy;
    if (any(greaterThanEqual(id.xy, size))) {
        return;
    }
    ivec2 s = id.xy * 2;
    vec4 sum = texelFetch(source, ivec3(s, id.z), 0) + texelFetch(source, ivec3(s + ivec2(1, 0), id.z), 0)
        + texelFetch(source, ivec3(s + ivec2(0, 1), id.z), 0) + texelFetch(source, ivec3(s + ivec2(1, 1), id.z), 0);
    imageStore(destination, id, sum * 0.25);
}

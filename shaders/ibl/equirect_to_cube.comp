#version 450
// Level 0 of the environment cube from the equirect panorama (bilinear lookups).

#include "cubemap.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform sampler2D equirect;
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba16f) uniform writeonly image2DArray cube;

void main() {
    uint size = uint(imageSize(cube).x);
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= int(size) || id.y >= int(size)) {
        return;
    }
    vec3 d = cube_direction(uint(id.z), id.xy, size);
    imageStore(cube, id, vec4(textureLod(equirect, equirect_uv(d), 0.0).rgb, 1.0));
}

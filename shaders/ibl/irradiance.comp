#version 450
// Diffuse irradiance cube: E(n)/π = (1/π) ∫ L(l) max(0, n·l) dω, stored divided by π so a
// white Lambert surface renders L in a uniform environment L (DESIGN.md). A small cube rather
// than 9 SH coefficients: it keeps sharp lighting (a sun) without SH ringing.
//
// The integral is a quadrature over every texel of the environment's mip level with
// IRRADIANCE_SOURCE_SIZE² faces (the quadrature table), each weighted by its exact solid angle
// and the clamped cosine at its centre. That level's texels are solid-angle-weighted means of
// level 0 (cube_downsample.comp), so the sum is the integral up to the variation of the cosine
// across one texel (2.8° at 32²). Mip-filtered Monte Carlo samples (Colbert & Křivánek) were
// used before: their coarse lookups near the horizon (lod 6–8) blurred light across it, 8–10 %
// error in E for an indoor panorama with bright windows at low elevation.

#include "common.glsl"
#include "cubemap.glsl"
#include "bake.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform sampler2DArray table;
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba16f) uniform writeonly image2DArray irradiance;

void main() {
    uint size = uint(imageSize(irradiance).x);
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= int(size) || id.y >= int(size)) {
        return;
    }
    vec3 n = cube_direction(uint(id.z), id.xy, size);
    uint source = uint(textureSize(table, 0).x);
    vec3 sum = vec3(0.0);
    for (uint face = 0u; face < 6u; ++face) {
        mat3 axes = cube_face_axes(face);
        for (int y = 0; y < int(source); ++y) {
            vec3 row = axes[2] + axes[1] * cube_face_coordinate(y, source);
            for (int x = 0; x < int(source); ++x) {
                vec3 l = normalize(row + axes[0] * cube_face_coordinate(x, source));
                vec3 weighted_radiance = texelFetch(table, ivec3(x, y, face), 0).rgb;  // L·Ω
                sum += weighted_radiance * max(dot(n, l), 0.0);
            }
        }
    }
    imageStore(irradiance, id, vec4(sum / PI, 1.0));
}

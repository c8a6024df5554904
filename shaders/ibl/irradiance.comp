#version 450
// Diffuse irradiance cube: E(n)/π = (1/π) ∫ L(l) max(0, n·l) dω, stored divided by π so a
// white Lambert surface renders L in a uniform environment L (DESIGN.md). A small cube rather
// than 9 SH coefficients: it keeps sharp lighting (a sun) without SH ringing, and the
// convolution is a one-pass compute job. Estimated with cosine-weighted Hammersley samples
// (pdf = cos/π, so the estimator is the mean radiance), each from the mip level matching its
// solid angle (mip-filtered samples: no fireflies from small bright sources).

#include "common.glsl"
#include "cubemap.glsl"
#include "sampling.glsl"
#include "bake.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform samplerCube environment;
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba16f) uniform writeonly image2DArray irradiance;

void main() {
    uint size = uint(imageSize(irradiance).x);
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= int(size) || id.y >= int(size)) {
        return;
    }
    vec3 n = cube_direction(uint(id.z), id.xy, size);
    mat3 frame = tangent_frame(n);
    vec3 sum = vec3(0.0);
    for (uint i = 0u; i < bake.samples; ++i) {
        vec2 xi = hammersley(i, bake.samples);
        // Cosine-weighted hemisphere direction (Malley's method).
        float r = sqrt(xi.y);
        float phi = 2.0 * PI * xi.x;
        vec3 local = vec3(r * cos(phi), r * sin(phi), sqrt(max(1.0 - xi.y, 0.0)));
        float pdf = local.z / PI;
        sum += textureLod(environment, frame * local, sample_lod(pdf, bake.samples)).rgb;
    }
    imageStore(irradiance, id, vec4(sum / float(bake.samples), 1.0));
}

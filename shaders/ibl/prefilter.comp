#version 450
// One level of the GGX-prefiltered specular cube: roughness = level / (levels − 1). With the
// split-sum assumption n = v = r (Karis 2013), each texel is Σ L(l)·(n·l) / Σ (n·l) over
// GGX-importance-sampled half vectors, each sample read from the mip level matching its pdf
// (pdf(l) = D(h)·(n·h) / (4 v·h) = D/4 here) — Colbert & Křivánek's mip-filtered sampling, so a
// sun-like source spreads smoothly instead of producing fireflies. The sampler takes the
// nearest level (render/ibl/prefilter.rs: a sample's level is the same for every texel).
//
// Levels from PREFILTER_QUADRATURE_ROUGHNESS up are integrated by prefilter_quadrature.comp.

#include "common.glsl"
#include "brdf.glsl"
#include "cubemap.glsl"
#include "sampling.glsl"
#include "bake.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform samplerCube environment;
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba16f) uniform writeonly image2DArray prefiltered;

void main() {
    uint size = uint(imageSize(prefiltered).x);
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= int(size) || id.y >= int(size)) {
        return;
    }
    vec3 n = cube_direction(uint(id.z), id.xy, size);
    if (bake.roughness <= 0.0) {
        // The mirror level: the environment itself, from the level of matching resolution.
        float lod = max(0.5 * log2((4.0 * PI / (6.0 * float(size * size))) / bake.source_texel_solid_angle), 0.0);
        imageStore(prefiltered, id, vec4(textureLod(environment, n, lod).rgb, 1.0));
        return;
    }
    float alpha = bake.roughness * bake.roughness;
    mat3 frame = tangent_frame(n);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < bake.samples; ++i) {
        vec3 h = importance_sample_ggx(hammersley(i, bake.samples), alpha);
        vec3 l = 2.0 * h.z * h - vec3(0.0, 0.0, 1.0);  // reflect v = n = +Z about h
        float NoL = l.z;
        if (NoL > 0.0) {
            float pdf = D_GGX(h.z, alpha) / 4.0;
            sum += textureLod(environment, frame * l, sample_lod(pdf, bake.samples)).rgb * NoL;
            weight += NoL;
        }
    }
    imageStore(prefiltered, id, vec4(sum / max(weight, 1e-6), 1.0));
}

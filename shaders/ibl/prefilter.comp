#version 450
// One level of the GGX-prefiltered specular cube: roughness = level / (levels − 1). With the
// split-sum assumption n = v = r (Karis 2013), each texel is Σ L(l)·(n·l) / Σ (n·l) over
// GGX-importance-sampled half vectors, each sample read from the mip level matching its pdf
// (pdf(l) = D(h)·(n·h) / (4 v·h) = D/4 here) — Colbert & Křivánek's mip-filtered sampling, so a
// sun-like source spreads smoothly instead of producing fireflies.
//
// Rough levels (the QUADRATURE specialization) compute the same ratio of integrals,
// ∫ L(l)·D(h)·(n·l) dω / ∫ D(h)·(n·l) dω, as a sum over every texel of the environment level
// with IRRADIANCE_SOURCE_SIZE² faces (exact texel solid angles). Their wide lobes made the
// sampled estimate read very coarse mips (lod 6–8), which blurred light across the lobe's
// edge: 4 % RMS, 9 % worst error at roughness 1 against an f64 quadrature of lightroom_14b.

#include "common.glsl"
#include "brdf.glsl"
#include "cubemap.glsl"
#include "sampling.glsl"
#include "bake.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform samplerCube environment;
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba16f) uniform writeonly image2DArray prefiltered;

layout(constant_id = SPEC_PREFILTER_QUADRATURE) const bool QUADRATURE = false;
// KHR_materials_sheen's cube: the same quadrature weighted by the Charlie distribution
// (Estevez & Kulla 2017) at every level; its lobe is never a mirror.
layout(constant_id = SPEC_PREFILTER_CHARLIE) const bool CHARLIE = false;

vec3 prefilter_quadrature(vec3 n, float alpha) {
    uint source = CHARLIE ? uint(SHEEN_SOURCE_SIZE) : uint(IRRADIANCE_SOURCE_SIZE);
    float lod = log2(float(textureSize(environment, 0).x) / float(source));
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint face = 0u; face < 6u; ++face) {
        for (int y = 0; y < int(source); ++y) {
            for (int x = 0; x < int(source); ++x) {
                vec3 l = cube_direction(face, ivec2(x, y), source);
                float NoL = dot(n, l);
                if (NoL > 0.0) {
                    vec3 h = normalize(n + l);
                    float d = CHARLIE ? D_Charlie(dot(n, h), alpha) : D_GGX(dot(n, h), alpha);
                    float w = d * NoL * cube_texel_solid_angle(ivec2(x, y), source);
                    sum += textureLod(environment, l, lod).rgb * w;
                    weight += w;
                }
            }
        }
    }
    return sum / max(weight, 1e-12);
}

void main() {
    uint size = uint(imageSize(prefiltered).x);
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= int(size) || id.y >= int(size)) {
        return;
    }
    vec3 n = cube_direction(uint(id.z), id.xy, size);
    if (CHARLIE) {
        float roughness = max(bake.roughness, MIN_SHEEN_ROUGHNESS);
        imageStore(prefiltered, id, vec4(prefilter_quadrature(n, roughness * roughness), 1.0));
        return;
    }
    if (bake.roughness <= 0.0) {
        // The mirror level: the environment itself, from the level of matching resolution.
        float lod = max(0.5 * log2((4.0 * PI / (6.0 * float(size * size))) / bake.source_texel_solid_angle), 0.0);
        imageStore(prefiltered, id, vec4(textureLod(environment, n, lod).rgb, 1.0));
        return;
    }
    float alpha = bake.roughness * bake.roughness;
    if (QUADRATURE) {
        imageStore(prefiltered, id, vec4(prefilter_quadrature(n, alpha), 1.0));
        return;
    }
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

#version 450
// One rough level of the prefiltered specular cube, or any level of the sheen cube: with the
// split-sum assumption n = v = r (Karis 2013), ∫ L(l)·D(h)·(n·l) dω / ∫ D(h)·(n·l) dω as a sum
// over every texel of one environment level (the quadrature table: exact texel solid angles).
// Levels from PREFILTER_QUADRATURE_ROUGHNESS up take this path rather than prefilter.comp's
// importance sampling: their wide lobes made the sampled estimate read very coarse mips
// (lod 6–8), which blurred light across the lobe's edge: 4 % RMS, 9 % worst error at
// roughness 1 against an f64 quadrature of lightroom_14b.

#include "common.glsl"
#include "brdf.glsl"
#include "cubemap.glsl"
#include "bake.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform sampler2DArray table;
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba16f) uniform writeonly image2DArray prefiltered;

// KHR_materials_sheen's cube: weighted by the Charlie distribution (Estevez & Kulla 2017) at
// every level; its lobe is never a mirror.
layout(constant_id = SPEC_PREFILTER_CHARLIE) const bool CHARLIE = false;

void main() {
    uint size = uint(imageSize(prefiltered).x);
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= int(size) || id.y >= int(size)) {
        return;
    }
    vec3 n = cube_direction(uint(id.z), id.xy, size);
    float roughness = CHARLIE ? max(bake.roughness, MIN_SHEEN_ROUGHNESS) : bake.roughness;
    float alpha = roughness * roughness;
    uint source = uint(textureSize(table, 0).x);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint face = 0u; face < 6u; ++face) {
        mat3 axes = cube_face_axes(face);
        for (int y = 0; y < int(source); ++y) {
            vec3 row = axes[2] + axes[1] * cube_face_coordinate(y, source);
            for (int x = 0; x < int(source); ++x) {
                vec3 l = normalize(row + axes[0] * cube_face_coordinate(x, source));
                float NoL = dot(n, l);
                if (NoL > 0.0) {
                    vec4 term = texelFetch(table, ivec3(x, y, face), 0);  // (L·Ω, Ω)
                    float NoH = dot(n, normalize(n + l));
                    float k = (CHARLIE ? D_Charlie(NoH, alpha) : D_GGX(NoH, alpha)) * NoL;
                    sum += term.rgb * k;
                    weight += term.a * k;
                }
            }
        }
    }
    imageStore(prefiltered, id, vec4(sum / max(weight, 1e-12), 1.0));
}

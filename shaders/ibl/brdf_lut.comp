#version 450
// The split-sum BRDF LUT (Karis 2013): for N·V (x, texel centres) and perceptual roughness
// (y, texel centres), A = ∫ D·Vis·(1 − Fc)·(n·l) dω and B = ∫ D·Vis·Fc·(n·l) dω with
// Fc = (1 − v·h)⁵, so that ∫ f_spec (n·l) dω = F0·A + B. Estimated by sampling visible
// normals (Heitz 2018): pdf(l) = G1(v)·D·(v·h) / (4 (n·v)(v·h)), so each sample contributes
// D·Vis·(n·l)/pdf = 4·Vis·(n·l)·(n·v) / G1(v).
// Vis is the very visibility term the forward pass evaluates for the chosen variant (from
// brdf.glsl): height-correlated Smith for khronos, Schlick-GGX with k = α/2 for seed.

#include "common.glsl"
#include "brdf.glsl"
#include "sampling.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(constant_id = SPEC_BRDF_VARIANT) const uint BRDF_VARIANT = BRDF_KHRONOS;

layout(set = 0, binding = BINDING_LUT_OUTPUT, rg16f) uniform writeonly image2D lut;

float visibility(float NoV, float NoL, float roughness) {
    float alpha = roughness * roughness;
    if (BRDF_VARIANT == BRDF_SEED) {
        return G_Smith(NoV, NoL, k_ibl(roughness)) / (4.0 * NoV * NoL);
    }
    return V_SmithGGXCorrelated(NoV, NoL, alpha);
}

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, ivec2(BRDF_LUT_SIZE)))) {
        return;
    }
    float NoV = (float(texel.x) + 0.5) / float(BRDF_LUT_SIZE);
    float roughness = (float(texel.y) + 0.5) / float(BRDF_LUT_SIZE);
    vec3 V = vec3(sqrt(1.0 - NoV * NoV), 0.0, NoV);
    float alpha = roughness * roughness;
    vec2 sum = vec2(0.0);
    float g1 = G1_SmithGGX(NoV, alpha);
    for (uint i = 0u; i < BRDF_LUT_SAMPLES; ++i) {
        vec3 H = importance_sample_ggx_vndf(hammersley(i, BRDF_LUT_SAMPLES), V, alpha);
        float VoH = dot(V, H);
        vec3 L = 2.0 * VoH * H - V;
        float NoL = L.z;
        if (NoL > 0.0 && VoH > 0.0) {
            float weight = 4.0 * visibility(NoV, NoL, roughness) * NoL * NoV / g1;
            float fc = pow5(1.0 - VoH);
            sum += vec2((1.0 - fc) * weight, fc * weight);
        }
    }
    imageStore(lut, texel, vec4(sum / float(BRDF_LUT_SAMPLES), 0.0, 0.0));
}

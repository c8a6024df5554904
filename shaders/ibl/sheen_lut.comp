#version 450
// The sheen albedo LUT: E(μ, r) = ∫ D_Charlie(α, n·h)·V_Neubelt(n·v, n·l)·(n·l) dω_l, α = r²,
// for μ = n·v (x) and perceptual sheen roughness r (y) at texel centres (r clamped like the
// forward pass). The lobe is smooth and wide, so a midpoint rule in (θ_l, φ_l) over the
// hemisphere converges fast; φ runs over [0, π] and doubles (the integrand is even in φ).

#include "common.glsl"
#include "brdf.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_LUT_OUTPUT, rg16f) uniform writeonly image2D lut;

const uint THETA_STEPS = 64u;
const uint PHI_STEPS = 32u;

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, ivec2(SHEEN_LUT_SIZE)))) {
        return;
    }
    float NoV = (float(texel.x) + 0.5) / float(SHEEN_LUT_SIZE);
    float roughness = max((float(texel.y) + 0.5) / float(SHEEN_LUT_SIZE), MIN_SHEEN_ROUGHNESS);
    float alpha = roughness * roughness;
    vec3 V = vec3(sqrt(1.0 - NoV * NoV), 0.0, NoV);
    float d_theta = 0.5 * PI / float(THETA_STEPS);
    float d_phi = PI / float(PHI_STEPS);
    float sum = 0.0;
    for (uint i = 0u; i < THETA_STEPS; ++i) {
        float theta = (float(i) + 0.5) * d_theta;
        float NoL = cos(theta);
        for (uint j = 0u; j < PHI_STEPS; ++j) {
            float phi = (float(j) + 0.5) * d_phi;
            vec3 L = vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), NoL);
            vec3 H = normalize(V + L);
            sum += D_Charlie(H.z, alpha) * V_Neubelt(NoV, NoL) * NoL * sin(theta);
        }
    }
    imageStore(lut, texel, vec4(2.0 * sum * d_theta * d_phi, 0.0, 0.0, 0.0));
}

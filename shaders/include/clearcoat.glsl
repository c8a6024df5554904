#ifndef CLEARCOAT_GLSL
#define CLEARCOAT_GLSL

// KHR_materials_clearcoat: a GGX coat of IOR 1.5 (F0 = 0.04) over the whole material, emission
// included. From the extension's text:
//   clearcoat_brdf = specular_brdf(normal = clearcoatNormal, α = clearcoatRoughness²)   (D·V)
//   coated = mix(material, clearcoat_brdf, clearcoat · fresnel(0.04, N_c·V))
// The blend depends on the view only, so it scales the base's total radiance (punctual + IBL
// + emission) and the coat's. Mirrored in src/reference/layers.rs.

#include "ibl.glsl"

struct Clearcoat {
    float factor;     // clearcoatFactor × texture red
    float roughness;  // perceptual, clamped like the base's
    vec3 normal;      // the coat's shading normal (the geometric normal without a coat normal map)
};

const float CLEARCOAT_F0 = 0.04;

// The coat's share of what leaves the surface towards V: clearcoat · F_Schlick(0.04, N_c·V).
float clearcoat_blend(Clearcoat c, vec3 V) {
    float NoV = saturate(dot(c.normal, V));
    return c.factor * F_Schlick(CLEARCOAT_F0, NoV);
}

// The coat lobe under one light, with its own cosine: D·V · (N_c·L), no Fresnel (the blend has it).
float clearcoat_punctual(Clearcoat c, vec3 V, vec3 L) {
    float NoL = dot(c.normal, L);
    if (NoL <= 0.0) {
        return 0.0;
    }
    vec3 H = normalize(V + L);
    float NoV = max(dot(c.normal, V), MIN_N_DOT_V);
    float NoH = saturate(dot(c.normal, H));
    float alpha = c.roughness * c.roughness;
    return D_GGX(NoH, alpha) * V_SmithGGXCorrelated(NoV, NoL, alpha) * NoL;
}

// The coat lobe under the environment: prefiltered radiance at the coat's roughness and normal,
// times the lobe's directional albedo without Fresnel (split-sum A + B).
vec3 clearcoat_ibl(Clearcoat c, vec3 V) {
    IblSamples l = ibl_samples(c.normal, V, c.roughness);
    return l.specular_light * (l.ab.x + l.ab.y) * frame.environment_intensity;
}

#endif

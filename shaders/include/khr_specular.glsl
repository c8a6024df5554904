#ifndef KHR_SPECULAR_GLSL
#define KHR_SPECULAR_GLSL

// KHR_materials_specular: the dielectric lobe's Fresnel gets a colour and a weight. From the
// extension's Implementation section ("fresnel_mix" with f0_color and weight), flattened:
//   dielectric_f0      = min(F0_ior · specularColor, 1) · specular
//   dielectric_f90     = specular
//   dielectric_fresnel = mix(dielectric_f0, dielectric_f90, (1 − V·H)⁵)
//   dielectric_brdf    = dielectric_fresnel · specular_brdf + (1 − max(dielectric_fresnel)) · diffuse_brdf
// The max keeps a coloured F0 from tinting the diffuse with its complement. Metals are
// unchanged. Mirrored in src/reference/layers.rs.

#include "ibl.glsl"

struct DielectricSpecular {
    vec3 f0;      // min(F0_ior · specularColor, 1) · specular
    float f90;    // specular
};

DielectricSpecular dielectric_specular(float f0_ior, vec3 color, float weight) {
    return DielectricSpecular(min(f0_ior * color, vec3(1.0)) * weight, weight);
}

// The GGX specular lobe D·Vis of brdf_khronos for one light, and the V·H its Fresnel reads.
struct GgxLobe {
    float specular;
    float VoH;
};

GgxLobe ggx_lobe(Surface s, vec3 V, vec3 L) {
    vec3 H = normalize(V + L);
    float NoV = max(dot(s.normal, V), MIN_N_DOT_V);
    float NoL = saturate(dot(s.normal, L));
    float alpha = s.roughness * s.roughness;
    return GgxLobe(D_GGX(saturate(dot(s.normal, H)), alpha) * V_SmithGGXCorrelated(NoV, NoL, alpha), saturate(dot(V, H)));
}

// brdf_khronos with given Fresnel terms: the dielectric keeps 1 − max(F) of its diffuse (the
// extensions' rgb_mix), the metal reflects F_metal.
vec3 brdf_khronos_fresnel(Surface s, vec3 f_dielectric, vec3 f_metal, float specular) {
    vec3 dielectric = (1.0 - max3(f_dielectric)) * s.base_color * Fd_Lambert() * s.diffuse_scale + f_dielectric * specular;
    return mix(dielectric, f_metal * specular, s.metallic);
}

// brdf_khronos with the extension's dielectric Fresnel, over an isotropic (ggx_lobe) or
// anisotropic (ggx_lobe_anisotropic) lobe.
vec3 brdf_khronos_specular(Surface s, DielectricSpecular d, GgxLobe lobe) {
    vec3 f_dielectric = mix(d.f0, vec3(d.f90), pow5(1.0 - lobe.VoH));
    return brdf_khronos_fresnel(s, f_dielectric, F_Schlick(s.base_color, lobe.VoH), lobe.specular);
}

// The IBL terms from a split-sum single-scatter albedo `single` of a lobe with Fresnel F0/F90:
// multiple scattering (Fdez-Agüera 2019) and a diffuse that keeps 1 − max(E).
IblTerms ibl_terms(Surface s, IblSamples l, vec3 single, vec3 f0, vec3 f90, vec2 occlusion) {
    vec3 multiple = vec3(0.0);
    if ((frame.ibl_flags & IBL_MULTISCATTER) != 0u) {
        float ess = l.ab.x + l.ab.y;
        float ems = 1.0 - ess;
        vec3 f_avg = f0 + (f90 - f0) / 21.0;
        multiple = single * f_avg / (1.0 - ems * f_avg) * ems;
    }
    vec3 diffuse_color = s.base_color * (1.0 - s.metallic);
    vec2 scale = occlusion * frame.environment_intensity;
    IblTerms t;
    t.below = (1.0 - s.metallic) * (1.0 - max3(single + multiple));
    t.diffuse = diffuse_color * (1.0 - max3(single + multiple)) * l.irradiance * scale.x * s.diffuse_scale;
    t.specular = (single * l.specular_light + multiple * l.irradiance) * scale.y;
    t.lambert = diffuse_color * l.irradiance * scale.x;
    return t;
}

// The split sum with F0 = mix(dielectric_f0, base colour, metallic) and F90 = mix(specular, 1,
// metallic) (Karis 2013: E = F0·A + F90·B).
IblTerms evaluate_ibl_specular(Surface s, DielectricSpecular d, IblSamples l, vec2 occlusion) {
    vec3 f0 = mix(d.f0, s.base_color, s.metallic);
    vec3 f90 = vec3(mix(d.f90, 1.0, s.metallic));
    return ibl_terms(s, l, f0 * l.ab.x + f90 * l.ab.y, f0, f90, occlusion);
}

#endif

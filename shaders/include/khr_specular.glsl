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

// brdf_khronos with the extension's dielectric Fresnel.
vec3 brdf_khronos_specular(Surface s, DielectricSpecular d, vec3 V, vec3 L) {
    vec3 H = normalize(V + L);
    float NoV = max(dot(s.normal, V), MIN_N_DOT_V);
    float NoL = saturate(dot(s.normal, L));
    float NoH = saturate(dot(s.normal, H));
    float VoH = saturate(dot(V, H));
    float alpha = s.roughness * s.roughness;
    float specular = D_GGX(NoH, alpha) * V_SmithGGXCorrelated(NoV, NoL, alpha);
    vec3 f_dielectric = mix(d.f0, vec3(d.f90), pow5(1.0 - VoH));
    vec3 f_metal = F_Schlick(s.base_color, VoH);
    vec3 dielectric = (1.0 - max3(f_dielectric)) * s.base_color * Fd_Lambert() + f_dielectric * specular;
    vec3 metal = f_metal * specular;
    return mix(dielectric, metal, s.metallic);
}

// The split sum with F0 = mix(dielectric_f0, base colour, metallic) and F90 = mix(specular, 1,
// metallic) (Karis 2013: E = F0·A + F90·B); the diffuse keeps 1 − max(E) of the dielectric.
IblTerms evaluate_ibl_specular(Surface s, DielectricSpecular d, vec3 V, float occlusion) {
    IblSamples l = ibl_samples(s.normal, V, s.roughness);
    vec3 f0 = mix(d.f0, s.base_color, s.metallic);
    vec3 f90 = vec3(mix(d.f90, 1.0, s.metallic));
    vec3 single = f0 * l.ab.x + f90 * l.ab.y;
    vec3 multiple = vec3(0.0);
    if ((frame.ibl_flags & IBL_MULTISCATTER) != 0u) {
        float ess = l.ab.x + l.ab.y;
        float ems = 1.0 - ess;
        vec3 f_avg = f0 + (f90 - f0) / 21.0;
        multiple = single * f_avg / (1.0 - ems * f_avg) * ems;
    }
    vec3 diffuse_color = s.base_color * (1.0 - s.metallic);
    float scale = occlusion * frame.environment_intensity;
    IblTerms t;
    t.diffuse = diffuse_color * (1.0 - max3(single + multiple)) * l.irradiance * scale;
    t.specular = (single * l.specular_light + multiple * l.irradiance) * scale;
    t.lambert = diffuse_color * l.irradiance * scale;
    return t;
}

#endif

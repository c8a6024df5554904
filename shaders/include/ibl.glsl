#ifndef IBL_GLSL
#define IBL_GLSL

// Image-based lighting with the split sum (Karis 2013) and multiple-scattering energy
// compensation (Fdez-Agüera 2019, "A Multiple-Scattering Microfacet Model for Real-Time
// Image-based Lighting"). Occlusion applies here only (glTF: it scales indirect light).

#include "bindings.glsl"
#include "surface_shading.glsl"

// A world direction in the environment's frame. --env-rotation θ turns the environment about
// +Y in the orbit angle's sense (+Z towards +X), R_y(θ); lookups apply R_y(−θ).
vec3 environment_direction(vec3 d) {
    float c = frame.environment_rotation.x;
    float s = frame.environment_rotation.y;
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

// The IBL terms of one surface point (radiance, before exposure).
struct IblTerms {
    vec3 diffuse;    // Fresnel-weighted Lambert part
    vec3 specular;   // single + multiple scattering
    vec3 lambert;    // irradiance × diffuse colour, unweighted (DEBUG_VIEW_DIFFUSE)
    float below;     // what the dielectric lets past its specular lobe: (1 − metallic)(1 − max E)
};

// Where the prefiltered cube is read. The split sum prefilters with n = v = r, but the true
// specular lobe of a rough surface leans from r towards n (the Smith and n·l factors damp its
// grazing side): Lagarde & de Rousiers 2014, "Moving Frostbite to PBR" §4.9.3, in Filament's
// form mix(r, n, α²). Measured against an f64 integral of this BRDF over lightroom_14b on
// random normals, the single-scatter specular's mean error at roughness 1 goes from −21 % (r)
// to +4 %, RMS 34 % → 20 %; at roughness 0.75 −11 % → −6 %.
vec3 specular_dominant_direction(vec3 n, vec3 V, float roughness) {
    vec3 r = reflect(-V, n);
    float alpha = roughness * roughness;
    return normalize(mix(r, n, alpha * alpha));
}

// The environment as one surface point sees it: the split-sum LUT at (N·V, roughness), the
// prefiltered radiance along the lobe's dominant direction and the irradiance about n.
struct IblSamples {
    vec2 ab;
    vec3 specular_light;
    vec3 irradiance;
};

// `lobe_normal` picks where the prefiltered cube is read (the shading normal, or
// KHR_materials_anisotropy's bent normal); the LUT and the irradiance stay with n.
IblSamples ibl_samples_bent(vec3 n, vec3 lobe_normal, vec3 V, float roughness) {
    float NoV = max(dot(n, V), MIN_N_DOT_V);
    IblSamples t;
    // LUT texel centres: x = N·V, y = roughness (shaders/ibl/brdf_lut.comp).
    t.ab = texture(brdf_lut, vec2(NoV, roughness)).rg;
    float max_lod = float(textureQueryLevels(prefiltered_map) - 1);
    t.specular_light = textureLod(prefiltered_map, environment_direction(specular_dominant_direction(lobe_normal, V, roughness)), roughness * max_lod).rgb;
    t.irradiance = texture(irradiance_map, environment_direction(n)).rgb;
    return t;
}

IblSamples ibl_samples(vec3 n, vec3 V, float roughness) {
    return ibl_samples_bent(n, n, V, roughness);
}

// `occlusion`: what reaches the point of the diffuse (x) and the specular (y) environment light.
IblTerms evaluate_ibl(Surface s, vec3 V, vec2 occlusion) {
    IblSamples l = ibl_samples(s.normal, V, s.roughness);
    vec2 ab = l.ab;
    vec3 specular_light = l.specular_light;
    vec3 irradiance = l.irradiance;

    vec3 f0 = mix(vec3(s.f0), s.base_color, s.metallic);
    vec3 single = f0 * ab.x + ab.y;                      // single-scatter directional albedo
    vec3 multiple = vec3(0.0);
    if ((frame.ibl_flags & IBL_MULTISCATTER) != 0u) {
        float ess = ab.x + ab.y;
        float ems = 1.0 - ess;
        vec3 f_avg = f0 + (1.0 - f0) / 21.0;
        multiple = single * f_avg / (1.0 - ems * f_avg) * ems;
    }
    vec3 diffuse_color = s.base_color * (1.0 - s.metallic);
    vec2 scale = occlusion * frame.environment_intensity;
    IblTerms t;
    // Diffuse gets what neither scattering order reflected (dielectric part only).
    t.diffuse = diffuse_color * (1.0 - (single + multiple)) * irradiance * scale.x;
    t.specular = (single * specular_light + multiple * irradiance) * scale.y;
    t.lambert = diffuse_color * irradiance * scale.x;
    t.below = (1.0 - s.metallic) * (1.0 - max3(single + multiple));
    return t;
}

#endif

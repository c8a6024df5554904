#ifndef TRANSMISSION_GLSL
#define TRANSMISSION_GLSL

// KHR_materials_transmission, KHR_materials_volume, KHR_materials_dispersion and
// KHR_materials_diffuse_transmission: light that passes through the dielectric. From the
// extensions' texts:
//   dielectric_brdf = fresnel_mix(ior, base = mix(mix(diffuse_brdf(baseColor),
//                                                     diffuse_btdf(diffuseTransmissionColor), dt),
//                                                 specular_btdf(α) · baseColor, transmission),
//                                 layer = specular_brdf(α))
// Thin-walled (thickness 0): specular_btdf is GGX at the light mirrored through the surface,
// H_T = normalize(v + l − 2(n·l)n), so there is no net refraction, only the blur of rough
// microfacet pairs, "modulated by the IOR" (the extension gives no formula; the Khronos Sample
// Viewer's: α × clamp(2·ior − 2, 0, 1) for punctual light, the perceptual roughness × the same
// for the blur of what is behind). With a volume the view ray is
// refracted once at entry and runs `thickness` (in world units) straight through; the medium
// attenuates by Beer–Lambert, T = attenuationColor^(distance / attenuationDistance).
// Dispersion spreads the IOR over the three channels by the extension's real-time recipe,
// (ior − 1)·0.025·dispersion either side of green. What lies behind is the opaque draws' colour
// (`scene_color`, mip-mapped: the blur is a level, log2(width) × the scaled roughness, the
// Sample Viewer's mapping), and the environment where the ray leaves the screen or meets the
// background. Mirrored in src/reference/transmission.rs.

#include "ibl.glsl"

struct Transmission {
    float factor;              // transmissionFactor × texture red (0 without the extension)
    float thickness;           // world units along the normal (0: thin-walled)
    vec3 attenuation_color;
    float attenuation_distance; // 0: no attenuation
    float dispersion;          // 20 / Abbe number
    float ior;
    float diffuse;             // diffuseTransmissionFactor × texture alpha
    vec3 diffuse_color;        // diffuseTransmissionColorFactor × texture
};

float ior_from_f0(float f0) {
    float r = sqrt(clamp(f0, 0.0, 0.99));
    return (1.0 + r) / (1.0 - r);
}

// The IOR's scale of the transmitted lobe's width.
float ior_blur(float ior) {
    return saturate(ior * 2.0 - 2.0);
}

// The perceptual roughness the transmitted image is blurred with at this IOR.
float transmission_roughness(float roughness, float ior) {
    return roughness * ior_blur(ior);
}

// The path through the volume from the entry point (zero when thin-walled).
vec3 volume_ray(vec3 n, vec3 V, Transmission t, float ior) {
    if (t.thickness <= 0.0) {
        return vec3(0.0);
    }
    return normalize(refract(-V, n, 1.0 / ior)) * t.thickness;
}

vec3 volume_attenuation(Transmission t, float distance) {
    if (t.attenuation_distance <= 0.0 || distance <= 0.0) {
        return vec3(1.0);
    }
    return pow(t.attenuation_color, vec3(distance / t.attenuation_distance));
}

// The thin-walled specular BTDF times |n·l| for a light behind the surface: D·Vis (width α)
// at the mirrored light, and the V·H_T its Fresnel reads.
GgxLobe btdf_thin(vec3 n, vec3 V, vec3 L, float alpha) {
    vec3 l_mirror = L - 2.0 * dot(n, L) * n;
    vec3 H = normalize(l_mirror + V);
    float NoL = saturate(dot(n, l_mirror));
    float NoV = max(dot(n, V), MIN_N_DOT_V);
    float lobe = D_GGX(saturate(dot(n, H)), alpha) * V_SmithGGXCorrelated(NoV, NoL, alpha) * NoL;
    return GgxLobe(lobe, saturate(dot(V, H)));
}

// What one punctual light sends through the surface towards V (incident scale and direction
// given for the point the light is seen from), Fresnel and metalness included.
vec3 transmitted_punctual(Surface s, Transmission t, DielectricSpecular d, vec3 V, vec3 L, vec3 incident) {
    float NoL = dot(s.normal, L);
    if (NoL >= 0.0) {
        return vec3(0.0);
    }
    // α ≥ MIN_ROUGHNESS² keeps D finite where the IOR narrows the lobe to nothing.
    float alpha = max(s.roughness * s.roughness * ior_blur(t.ior), MIN_ROUGHNESS * MIN_ROUGHNESS);
    GgxLobe lobe = btdf_thin(s.normal, V, L, alpha);
    float keep = 1.0 - max3(mix(d.f0, vec3(d.f90), pow5(1.0 - lobe.VoH)));
    vec3 specular = t.factor * s.base_color * lobe.specular;
    vec3 diffuse = (1.0 - t.factor) * t.diffuse * t.diffuse_color * Fd_Lambert() * -NoL;
    return (1.0 - s.metallic) * keep * (specular + diffuse) * incident;
}

// Radiance arriving from behind along one channel's refracted path (before exposure).
vec3 background_through(Transmission t, vec3 n, vec3 V, vec3 position, float roughness, float ior, bool environment_on, out float path) {
    vec3 ray = volume_ray(n, V, t, ior);
    path = length(ray);
    vec4 clip = frame.view_proj * vec4(position + ray, 1.0);
    vec2 ndc = clip.xy / clip.w;
    // The forward pass's viewport is flipped: NDC +Y is the top row.
    vec2 uv = vec2(ndc.x * 0.5 + 0.5, 0.5 - 0.5 * ndc.y);
    bool on_screen = clip.w > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
    float blur = transmission_roughness(roughness, ior);
    vec4 behind = vec4(0.0);
    if (on_screen) {
        float lod = log2(float(textureSize(scene_color, 0).x)) * blur;
        behind = textureLod(scene_color, uv, lod);
        behind.rgb /= frame.exposure;
    }
    vec3 environment = vec3(0.0);
    if (environment_on) {
        vec3 direction = path > 0.0 ? ray / path : -V;
        float max_lod = float(textureQueryLevels(prefiltered_map) - 1);
        environment = textureLod(prefiltered_map, environment_direction(direction), blur * max_lod).rgb
            * frame.environment_intensity;
    }
    // The opaque pass's colour is premultiplied by coverage: the background shows through the rest.
    return behind.rgb + (1.0 - behind.a) * environment;
}

// The image-based part of the specular transmission: what is behind, attenuated and tinted
// by the base colour (the Fresnel weight is the caller's).
vec3 transmitted_background(Surface s, Transmission t, vec3 V, vec3 position, bool dispersive, bool environment_on) {
    float path;
    if (!dispersive || t.dispersion <= 0.0) {
        vec3 behind = background_through(t, s.normal, V, position, s.roughness, t.ior, environment_on, path);
        return behind * volume_attenuation(t, path) * s.base_color;
    }
    float half_spread = (t.ior - 1.0) * 0.025 * t.dispersion;
    vec3 iors = vec3(max(t.ior - half_spread, 1.0), t.ior, t.ior + half_spread);
    vec3 result;
    for (int i = 0; i < 3; ++i) {
        vec3 behind = background_through(t, s.normal, V, position, s.roughness, iors[i], environment_on, path);
        result[i] = behind[i] * volume_attenuation(t, path)[i];
    }
    return result * s.base_color;
}

#endif

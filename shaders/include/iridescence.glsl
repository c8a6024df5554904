#ifndef IRIDESCENCE_GLSL
#define IRIDESCENCE_GLSL

// KHR_materials_iridescence: a thin dielectric film whose interference tints the Fresnel
// reflectance, the extension's approximation of Belcour & Barla 2017 ("A Practical Extension
// to Microfacet Theory for the Modeling of Varying Iridescence"), from its Implementation Notes:
//   metal:      mix(F_Schlick(baseColor)·spec, F_irid(baseColor)·spec, iridescence)
//   dielectric: rgb_mix(base, spec, mix(F_dielectric, F_irid(F0), iridescence)),
//               rgb_mix(b, s, F) = (1 − max(F))·b + F·s
// F_irid is evaluated once per pixel at the view angle (θ1 = acos N·V), as the extension's
// "iridescent_fresnel(..., cosTheta1)" is. Films thinner than IRIDESCENCE_FADE_NM fade to the
// plain Fresnel (the model's phase terms do not vanish with the thickness; a missing film must
// reflect like no film). Mirrored in src/reference/layers.rs.

#include "khr_specular.glsl"

const float IRIDESCENCE_FADE_NM = 30.0;

// Rec. 709 primaries from CIE XYZ (the extension's XYZ_TO_REC709, column-major).
const mat3 XYZ_TO_REC709 = mat3(
    3.2404542, -0.9692660, 0.0556434,
    -1.5371385, 1.8760108, -0.2040259,
    -0.4985314, 0.0415560, 1.0572252);

float ior_to_f0(float transmitted, float incident) {
    float r = (transmitted - incident) / (transmitted + incident);
    return r * r;
}

vec3 f0_to_ior(vec3 f0) {
    vec3 s = sqrt(f0);
    return (1.0 + s) / (1.0 - s);
}

// The spectral sensitivity integrated in Fourier space: Gaussian fits of the CIE XYZ curves
// (Belcour & Barla 2017 §4), phase for an optical path difference in nanometres.
vec3 iridescence_sensitivity(float opd, vec3 shift) {
    float phase = 2.0 * PI * opd * 1.0e-9;
    vec3 val = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
    vec3 pos = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
    vec3 var = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
    vec3 xyz = val * sqrt(2.0 * PI * var) * cos(pos * phase + shift) * exp(-phase * phase * var);
    xyz.x += 9.7470e-14 * sqrt(2.0 * PI * 4.5282e+09) * cos(2.2399e+06 * phase + shift.x) * exp(-4.5282e+09 * phase * phase);
    return XYZ_TO_REC709 * (xyz / 1.0685e-7);
}

// Reflectance of air | film (film_ior, thickness nm) | base (F0 per channel) at cos θ1.
vec3 iridescent_fresnel(float film_ior, vec3 base_f0, float thickness, float cos1) {
    const float outside_ior = 1.0;
    float sin2_sq = (outside_ior / film_ior) * (outside_ior / film_ior) * (1.0 - cos1 * cos1);
    float cos2_sq = 1.0 - sin2_sq;
    if (cos2_sq < 0.0) {
        return vec3(1.0);  // total internal reflection
    }
    float cos2 = sqrt(cos2_sq);
    // Air–film interface.
    float r12 = F_Schlick(ior_to_f0(film_ior, outside_ior), cos1);
    float t121 = 1.0 - r12;
    float phi12 = film_ior < outside_ior ? PI : 0.0;
    float phi21 = PI - phi12;
    // Film–base interface (a metal's complex IOR approximated by the real one its F0 implies).
    vec3 base_ior = f0_to_ior(min(base_f0 + 0.0001, vec3(0.9999)));
    vec3 r1 = vec3(ior_to_f0(base_ior.x, film_ior), ior_to_f0(base_ior.y, film_ior), ior_to_f0(base_ior.z, film_ior));
    vec3 r23 = F_Schlick(r1, cos2);
    vec3 phi23 = vec3(base_ior.x < film_ior ? PI : 0.0, base_ior.y < film_ior ? PI : 0.0, base_ior.z < film_ior ? PI : 0.0);
    float opd = 2.0 * film_ior * thickness * cos2;
    vec3 phi = vec3(phi21) + phi23;
    vec3 r123 = clamp(r12 * r23, 1e-5, 0.9999);
    vec3 sqrt_r123 = sqrt(r123);
    vec3 rs = t121 * t121 * r23 / (1.0 - r123);
    vec3 reflectance = r12 + rs;
    vec3 cm = rs - t121;
    for (int m = 1; m <= 2; ++m) {
        cm *= sqrt_r123;
        reflectance += cm * 2.0 * iridescence_sensitivity(float(m) * opd, float(m) * phi);
    }
    return max(reflectance, vec3(0.0));
}

struct Iridescence {
    float strength;     // iridescenceFactor × texture red, faded below IRIDESCENCE_FADE_NM
    vec3 f_dielectric;  // F_irid over the dielectric's F0 (KHR_materials_specular's included)
    vec3 f_metal;       // F_irid over the base colour
};

Iridescence iridescence_at(float factor, float film_ior, float thickness, DielectricSpecular d, vec3 base_color, float NoV) {
    Iridescence ir;
    ir.strength = factor * smoothstep(0.0, IRIDESCENCE_FADE_NM, thickness);
    ir.f_dielectric = iridescent_fresnel(film_ior, d.f0, thickness, NoV);
    ir.f_metal = iridescent_fresnel(film_ior, base_color, thickness, NoV);
    return ir;
}

vec3 brdf_khronos_iridescent(Surface s, DielectricSpecular d, Iridescence ir, GgxLobe lobe) {
    float w = pow5(1.0 - lobe.VoH);
    vec3 f_dielectric = mix(mix(d.f0, vec3(d.f90), w), ir.f_dielectric, ir.strength);
    vec3 f_metal = mix(F_Schlick(s.base_color, lobe.VoH), ir.f_metal, ir.strength);
    return brdf_khronos_fresnel(s, f_dielectric, f_metal, lobe.specular);
}

// The split sum with the film: mix(F0·A + F90·B, F_irid·(A + B), strength), F_irid being
// constant over the lobe (taken at the view angle).
IblTerms evaluate_ibl_iridescent(Surface s, DielectricSpecular d, Iridescence ir, IblSamples l, vec2 occlusion) {
    vec3 f0 = mix(d.f0, s.base_color, s.metallic);
    vec3 f90 = vec3(mix(d.f90, 1.0, s.metallic));
    vec3 film = mix(ir.f_dielectric, ir.f_metal, s.metallic) * (l.ab.x + l.ab.y);
    return ibl_terms(s, l, mix(f0 * l.ab.x + f90 * l.ab.y, film, ir.strength), f0, f90, occlusion);
}

#endif

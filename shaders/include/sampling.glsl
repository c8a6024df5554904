#ifndef SAMPLING_GLSL
#define SAMPLING_GLSL

// Low-discrepancy sampling for the IBL integrals. Mirrored by src/reference (which integrates
// the same quantities by deterministic quadrature instead, as an independent check).

#include "common.glsl"

// Van der Corput radical inverse in base 2 (bit reversal).
float radical_inverse_vdc(uint bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10;
}

// Point i of an n-point Hammersley set in [0, 1)².
vec2 hammersley(uint i, uint n) {
    return vec2(float(i) / float(n), radical_inverse_vdc(i));
}

// A half vector distributed as D_GGX(h)·(n·h) around +Z (Karis 2013, "Real Shading in Unreal
// Engine 4", ImportanceSampleGGX), alpha = roughness².
vec3 importance_sample_ggx(vec2 xi, float alpha) {
    float phi = 2.0 * PI * xi.x;
    float cos_theta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
    float sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    return vec3(sin_theta * cos(phi), sin_theta * sin(phi), cos_theta);
}

// A half vector distributed as the GGX distribution of normals visible from v (v in the
// tangent frame, +Z = n): D_v(h) = G1(v)·max(0, v·h)·D(h) / (n·v). Heitz 2018, "Sampling the
// GGX Distribution of Visible Normals" (JCGT 7(4)), isotropic case. Far lower variance than
// sampling D(h)(n·h) at grazing view, where most such samples leave the hemisphere.
vec3 importance_sample_ggx_vndf(vec2 xi, vec3 v, float alpha) {
    vec3 vh = normalize(vec3(alpha * v.x, alpha * v.y, v.z));   // view in the hemisphere config
    float len2 = vh.x * vh.x + vh.y * vh.y;
    vec3 t1 = len2 > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(len2) : vec3(1.0, 0.0, 0.0);
    vec3 t2 = cross(vh, t1);
    float r = sqrt(xi.x);
    float phi = 2.0 * PI * xi.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * sqrt(max(1.0 - p1 * p1, 0.0)) + s * p2;      // warp to the visible half disc
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return normalize(vec3(alpha * nh.x, alpha * nh.y, max(0.0, nh.z)));  // back to the ellipsoid
}

// Smith masking of the GGX distribution for one direction (the normaliser of D_v).
float G1_SmithGGX(float NoX, float alpha) {
    float a2 = alpha * alpha;
    return 2.0 * NoX / (NoX + sqrt(a2 + (1.0 - a2) * NoX * NoX));
}

#endif

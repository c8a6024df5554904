#ifndef ANISOTROPY_GLSL
#define ANISOTROPY_GLSL

// KHR_materials_anisotropy: GGX with different widths along and across a direction on the
// surface. From the extension's text:
//   direction  = rotate(texture.rg · 2 − 1, anisotropyRotation)   ((1, 0) without a texture)
//   strength   = anisotropyStrength · texture.b
//   t          = normalize(TBN · (direction, 0)),  b = normalize(cross(n_geometric, t))
//   α_t        = mix(α, 1, strength²),  α_b = α           (α = roughness²)
//   D          = 1 / (π α_t α_b ((t·h)²/α_t² + (b·h)²/α_b² + (n·h)²)²)          (Burley 2012)
//   V          = 0.5 / (n·l |(α_t t·v, α_b b·v, n·v)| + n·v |(α_t t·l, α_b b·l, n·l)|)
// and, for image-based lighting, the bent normal its "Implementation" section gives: v with its
// component along b removed, mixed back to n by (1 − strength·(1 − roughness))⁴. Mirrored in
// src/reference/anisotropy.rs.

#include "khr_specular.glsl"

struct Anisotropy {
    float strength;   // anisotropyStrength × texture blue
    vec3 t;           // unit direction the highlight stretches along
    vec3 b;           // unit direction across it
};

Anisotropy anisotropy_at(GpuMaterial m, vec3 texel, mat3 tbn) {
    Anisotropy a;
    bool textured = m.anisotropy.w > 0.0;
    vec2 direction = textured ? texel.rg * 2.0 - 1.0 : vec2(1.0, 0.0);
    float len = length(direction);
    direction = len > 1e-6 ? direction / len : vec2(1.0, 0.0);
    // Counter-clockwise from the tangent by anisotropyRotation (y = cos, z = sin).
    vec2 c_s = m.anisotropy.yz;
    direction = vec2(c_s.x * direction.x - c_s.y * direction.y, c_s.y * direction.x + c_s.x * direction.y);
    a.strength = saturate(m.anisotropy.x * (textured ? texel.b : 1.0));
    a.t = normalize(tbn * vec3(direction, 0.0));
    a.b = normalize(cross(tbn[2], a.t));
    return a;
}

// Burley's anisotropic GGX in the extension's form: a2 = α_t α_b, f = (α_b t·h, α_t b·h, a2 n·h),
// D = a2 (a2 / f·f)² / π.
float D_GGX_anisotropic(float NoH, float ToH, float BoH, float at, float ab) {
    float a2 = at * ab;
    vec3 f = vec3(ab * ToH, at * BoH, a2 * NoH);
    float w2 = a2 / dot(f, f);
    return a2 * w2 * w2 / PI;
}

float V_GGX_anisotropic(float NoL, float NoV, float ToV, float BoV, float ToL, float BoL, float at, float ab) {
    float ggx_v = NoL * length(vec3(at * ToV, ab * BoV, NoV));
    float ggx_l = NoV * length(vec3(at * ToL, ab * BoL, NoL));
    return 0.5 / (ggx_v + ggx_l);
}

GgxLobe ggx_lobe_anisotropic(Surface s, Anisotropy a, vec3 V, vec3 L) {
    vec3 H = normalize(V + L);
    float NoV = max(dot(s.normal, V), MIN_N_DOT_V);
    float NoL = saturate(dot(s.normal, L));
    float ab = s.roughness * s.roughness;
    float at = mix(ab, 1.0, a.strength * a.strength);
    float d = D_GGX_anisotropic(saturate(dot(s.normal, H)), dot(a.t, H), dot(a.b, H), at, ab);
    float vis = V_GGX_anisotropic(NoL, NoV, dot(a.t, V), dot(a.b, V), dot(a.t, L), dot(a.b, L), at, ab);
    return GgxLobe(d * vis, saturate(dot(V, H)));
}

// The normal the prefiltered cube is read about: the extension's bent normal.
vec3 anisotropic_bent_normal(Surface s, Anisotropy a, vec3 V) {
    vec3 along = cross(cross(a.b, V), a.b);
    // V along b (a measure-zero set of views): nothing to bend towards.
    along = dot(along, along) > 1e-12 ? normalize(along) : s.normal;
    float k = 1.0 - a.strength * (1.0 - s.roughness);
    float k2 = k * k;
    return normalize(mix(along, s.normal, k2 * k2));
}

// The prefiltered radiance of the stretched lobe. The extension reads the cube once, along the
// bent normal's reflection at the base roughness, and suggests further samples along t spaced by
// α_t: one read draws a lobe that is a line at low roughness (α_b → 0) as a sharp, distorted
// mirror where the BRDF smears the environment along t. Seven reads at steps of a third of the
// extra width (α_t − α_b) of the half vector along t, Gaussian weights, each read at the
// roughness whose lobe bridges one step.
vec3 anisotropic_specular_light(Surface s, Anisotropy a, vec3 V, vec3 bent) {
    float ab = s.roughness * s.roughness;
    float at = mix(ab, 1.0, a.strength * a.strength);
    float spread = at - ab;
    float lookup_roughness = sqrt(max(ab, spread / 3.0));
    float lod = lookup_roughness * float(textureQueryLevels(prefiltered_map) - 1);
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int k = -3; k <= 3; ++k) {
        float u = float(k) / 3.0;
        vec3 h = normalize(bent + a.t * (u * spread));
        vec3 r = specular_dominant_direction(h, V, lookup_roughness);
        float w = exp(-2.0 * u * u);
        sum += w * textureLod(prefiltered_map, environment_direction(r), lod).rgb;
        weights += w;
    }
    return sum / weights;
}

#endif

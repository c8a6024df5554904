#ifndef CUBEMAP_GLSL
#define CUBEMAP_GLSL

// Cube-map texel ↔ direction (Vulkan spec §16.5.4, "Cube Map Face Selection") and the
// equirectangular convention of DESIGN.md (mirrored by src/scene/environment.rs).

#include "common.glsl"

// Face f's axes (0..5 = +X −X +Y −Y +Z −Z) as the columns of a matrix: the direction through
// face coordinates (sc, tc) ∈ [−1, 1]² is axes · (sc, tc, 1) before normalisation, per the
// spec's table. Every product is by 0 or ±1, so this is exact.
mat3 cube_face_axes(uint face) {
    if (face == 0u) return mat3(vec3(0.0, 0.0, -1.0), vec3(0.0, -1.0, 0.0), vec3(1.0, 0.0, 0.0));
    if (face == 1u) return mat3(vec3(0.0, 0.0, 1.0), vec3(0.0, -1.0, 0.0), vec3(-1.0, 0.0, 0.0));
    if (face == 2u) return mat3(vec3(1.0, 0.0, 0.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 1.0, 0.0));
    if (face == 3u) return mat3(vec3(1.0, 0.0, 0.0), vec3(0.0, 0.0, -1.0), vec3(0.0, -1.0, 0.0));
    if (face == 4u) return mat3(vec3(1.0, 0.0, 0.0), vec3(0.0, -1.0, 0.0), vec3(0.0, 0.0, 1.0));
    return mat3(vec3(-1.0, 0.0, 0.0), vec3(0.0, -1.0, 0.0), vec3(0.0, 0.0, -1.0));
}

// Face coordinate (sc or tc) of texel centre i along one edge of a size² face.
float cube_face_coordinate(int i, uint size) {
    return (float(i) + 0.5) / float(size) * 2.0 - 1.0;
}

// Direction through texel `texel` of face `face` of a size² face.
vec3 cube_direction(uint face, ivec2 texel, uint size) {
    vec2 st = vec2(cube_face_coordinate(texel.x, size), cube_face_coordinate(texel.y, size));
    return normalize(cube_face_axes(face) * vec3(st, 1.0));
}

// Exact solid angle of texel `texel` of a size² face: with A(x, y) = atan(xy, √(x² + y² + 1))
// the solid angle of the face rectangle [0, x] × [0, y] (Girard's theorem on the projected
// quad), a texel [x0, x1] × [y0, y1] covers A(x0, y0) − A(x0, y1) − A(x1, y0) + A(x1, y1).
float cube_corner_area(float x, float y) {
    return atan(x * y, sqrt(x * x + y * y + 1.0));
}

float cube_texel_solid_angle(ivec2 texel, uint size) {
    float step = 2.0 / float(size);
    vec2 lo = vec2(texel) * step - 1.0;
    vec2 hi = lo + step;
    return cube_corner_area(lo.x, lo.y) - cube_corner_area(lo.x, hi.y) - cube_corner_area(hi.x, lo.y)
        + cube_corner_area(hi.x, hi.y);
}

// Texture coordinates of direction d in an equirect image whose row 0 is +Y: u = 0.5 +
// atan2(d.z, d.x)/2π, and DESIGN.md's v = 0.5 + asin(d.y)/π (1 at the top) flipped to t = 1 − v.
vec2 equirect_uv(vec3 d) {
    return vec2(0.5 + atan(d.z, d.x) / (2.0 * PI), 0.5 - asin(clamp(d.y, -1.0, 1.0)) / PI);
}

#endif

#version 450
// Ground-truth ambient occlusion (Jimenez, Wu, Pesce & Jarabo 2016, "Practical Real-Time
// Strategies for Accurate Indirect Occlusion"): the cosine-weighted visibility of the
// hemisphere about each pixel's normal, integrated analytically between the two horizons that
// the depth buffer shows along SSAO_SLICES screen-space slices (SSAO_STEPS depth samples per
// side, within the radius; occluders fade out over its last part). The depth buffer is taken
// as a height field (occluders infinitely thick), the normal is rebuilt from the depth.
// At half resolution (ao_scale() 2) each output texel stands for the depth texel at twice its
// coordinates: a quarter of the cost, the largest part of the occlusion's; gtao_denoise.frag
// brings it back to one value per pixel. Positions and the radius stay in depth texels. The
// slice angles and sample offsets follow a 4×4 pattern of output texels that the denoiser
// averages. A full-screen fragment pass rather than compute: llvmpipe rasterises into its tiles
// far faster than it launches compute invocations.
// Depth samples are interpolated (see gtao.glsl), so that a plane at a grazing angle does not
// occlude itself.

#include "gtao.glsl"

// The depth test that skips the background runs before shading (nothing here writes depth
// or discards).
layout(early_fragment_tests) in;

// x: the slices' visibility integral and the same integral with nothing occluding (see the end),
// as two halves; y: the bits of the view depth (0 for the background), which the denoiser weighs
// by, read with the visibility in one fetch instead of a second fetch of the depth and its
// unprojection.
layout(location = 0) out uvec2 visibility_out;

uvec2 raw_visibility(float visibility, float open, float view_z) {
    return uvec2(packHalf2x16(vec2(visibility, open)), floatBitsToUint(view_z));
}

const float HALF_PI = 0.5 * PI;

// The nearer of the two neighbours along `axis` (so that a silhouette does not bend the
// normal), as the difference from `p` pointing in +axis.
vec3 depth_slope(ivec2 pixel, vec3 p, ivec2 axis, ivec2 size, vec2 texel) {
    ivec2 a = clamp(pixel - axis, ivec2(0), size - 1);
    ivec2 b = clamp(pixel + axis, ivec2(0), size - 1);
    float da = depth_at(a);
    float db = depth_at(b);
    vec3 pa = da > 0.0 ? view_position(a, da, texel) : p;
    vec3 pb = db > 0.0 ? view_position(b, db, texel) : p;
    vec3 back = p - pa;
    vec3 ahead = pb - p;
    bool use_ahead = a == pixel || (b != pixel && db > 0.0 && (da <= 0.0 || abs(ahead.z) < abs(back.z)));
    return use_ahead ? ahead : back;
}

void main() {
    ivec2 size = textureSize(depth_map, 0);
    ivec2 cell = ivec2(gl_FragCoord.xy);  // the texel written
    ivec2 pixel = min(ao_scale() * cell, size - 1);  // the depth texel it stands for
    vec2 fsize = vec2(size);
    vec2 texel = 1.0 / fsize;
    // Drawn only where the depth shows a surface (a depth test against it, or at half
    // resolution against gtao_depth.frag's copy); the background keeps the target's clear
    // value, 0, which weighs nothing in the denoiser.
    float depth = depth_at(pixel);
    float view_z = surface_view_depth(depth);
    vec3 p = view_position(pixel, depth, texel);
    vec3 V = orthographic() ? vec3(0.0, 0.0, 1.0) : normalize(-p);
    // Right and down in the image: their cross product points towards the camera.
    vec3 right = depth_slope(pixel, p, ivec2(1, 0), size, texel);
    vec3 down = depth_slope(pixel, p, ivec2(0, 1), size, texel);
    vec3 n = cross(down, right);
    n = dot(n, n) > 0.0 ? normalize(n) : V;
    if (dot(n, V) < 0.0) {
        n = -n;
    }
    float radius = ao.params.x;
    float radius_pixels = radius * ao.params.y / (orthographic() ? 1.0 : -p.z);
    if (radius_pixels < 1.0) {
        visibility_out = raw_visibility(1.0, 1.0, view_z);  // nothing nearby is a pixel away
        return;
    }
    radius_pixels = min(radius_pixels, 0.25 * fsize.y);
    // The occluders' weight, 1 up to fade_start × radius and 0 from the radius on, as a
    // multiply-add of the distance (divisions are costly on llvmpipe, see gtao.glsl).
    float fade_start = ao.params.w;
    float fade_scale = -1.0 / (radius * (1.0 - fade_start));
    float fade_bias = 1.0 / (1.0 - fade_start);

    uint noise = bayer4(cell);
    float slice_offset = (float(noise) + 0.5) / 16.0;
    float step_jitter = fract(float(noise) * 0.618034 + 0.31);
    float visibility = 0.0;
    float open = 0.0;
    for (uint s = 0u; s < SSAO_SLICES; ++s) {
        float phi = (float(s) + slice_offset) * PI / float(SSAO_SLICES);
        vec3 direction = vec3(cos(phi), sin(phi), 0.0);  // view space, +Y up
        vec2 omega = vec2(direction.x, -direction.y);     // image, +y down
        vec3 ortho_direction = direction - dot(direction, V) * V;
        vec3 axis = normalize(cross(ortho_direction, V));
        vec3 projected = n - axis * dot(n, axis);
        float projected_length = length(projected);
        if (projected_length < 1e-6) {
            continue;
        }
        float cos_n = saturate(dot(projected, V) / projected_length);
        float angle_n = sign(dot(ortho_direction, projected)) * acos(cos_n);
        // Horizon cosines along +omega (side 0) and −omega (side 1), starting at the tangent plane.
        float low0 = cos(angle_n + HALF_PI);
        float low1 = cos(angle_n - HALF_PI);
        float horizon0 = low0;
        float horizon1 = low1;
        for (uint j = 0u; j < SSAO_STEPS; ++j) {
            float t = (float(j) + step_jitter) / float(SSAO_STEPS);
            float offset = 1.0 + (radius_pixels - 1.0) * t;
            for (int side = 0; side < 2; ++side) {
                // Exactly along the slice, the depth interpolated there (not snapped to a pixel
                // centre, which would leave the slice and see a plane rise above its own horizon).
                vec2 at = vec2(pixel) + 0.5 + (side == 0 ? omega : -omega) * offset;
                if (at.x < 0.5 || at.y < 0.5 || at.x > fsize.x - 0.5 || at.y > fsize.y - 0.5) {
                    continue;
                }
                float d = depth_between(at, texel);
                if (d <= 0.0) {
                    continue;  // background occludes nothing
                }
                vec3 delta = view_position_at(at, d, texel) - p;
                float squared = max(dot(delta, delta), 1e-30);
                float inverse_dist = inversesqrt(squared);
                float c = dot(delta, V) * inverse_dist;
                float weight = saturate(squared * inverse_dist * fade_scale + fade_bias);
                if (side == 0) {
                    horizon0 = max(horizon0, mix(low0, c, weight));
                } else {
                    horizon1 = max(horizon1, mix(low1, c, weight));
                }
            }
        }
        // Horizon angles from V, towards +omega positive; within the hemisphere about n.
        float h0 = -acos(clamp(horizon1, -1.0, 1.0));
        float h1 = acos(clamp(horizon0, -1.0, 1.0));
        h0 = angle_n + clamp(h0 - angle_n, -HALF_PI, HALF_PI);
        h1 = angle_n + clamp(h1 - angle_n, -HALF_PI, HALF_PI);
        // ∫ cos(θ − n)·|sin θ| dθ from each horizon to V (the paper's eq. 10).
        float sin_n = sin(angle_n);
        float arc0 = (cos_n + 2.0 * h0 * sin_n - cos(2.0 * h0 - angle_n)) * 0.25;
        float arc1 = (cos_n + 2.0 * h1 * sin_n - cos(2.0 * h1 - angle_n)) * 0.25;
        visibility += projected_length * (arc0 + arc1);
        // The same slice with the horizons at the tangent plane (h = n ∓ π/2).
        open += projected_length * (cos_n + angle_n * sin_n);
    }
    // Over all slice angles the open integral is exactly 1, but over a few it is not (the more
    // tilted the surface, the more it varies): the denoiser divides the sums of both over its
    // window, so that an unoccluded surface comes out exactly 1 seen at any angle.
    visibility_out = raw_visibility(visibility / float(SSAO_SLICES), open / float(SSAO_SLICES), view_z);
}

#version 450
// Skybox: the environment along each pixel's view ray, drawn before the scene's geometry (which
// then overwrites it) at the forward pass's sample count. It reads the prefiltered cube, whose
// level 0 is the environment itself; --skybox-blur picks a rougher level.

#include "bindings.glsl"
#include "ibl.glsl"

layout(location = 0) in vec2 in_ndc;

layout(location = 0) out vec4 out_radiance;

void main() {
    // Two points on the pixel's ray (reverse-Z: depth 1 is the near plane, 0.5 twice as far),
    // so the ray is finite for infinite perspective and right for orthographic cameras.
    vec4 near = frame.inverse_view_proj * vec4(in_ndc, 1.0, 1.0);
    vec4 far = frame.inverse_view_proj * vec4(in_ndc, 0.5, 1.0);
    vec3 d = normalize(far.xyz / far.w - near.xyz / near.w);
    vec3 sky = textureLod(prefiltered_map, environment_direction(d), frame.environment_rotation.z).rgb;
    out_radiance = vec4(sky * frame.environment_intensity * frame.exposure, 1.0);
}

#version 450
// Forward PBR pass, vertex stage: world-space position and normal for per-pixel shading.

#include "bindings.glsl"

layout(location = LOCATION_POSITION) in vec3 in_position;
layout(location = LOCATION_NORMAL) in vec3 in_normal;
layout(location = LOCATION_UV0) in vec2 in_uv0;

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_world_normal;
layout(location = 2) out vec2 out_uv0;

void main() {
    vec4 world = draw.model * vec4(in_position, 1.0);
    out_world_position = world.xyz;
    out_world_normal = draw.normal_matrix * in_normal;
    out_uv0 = in_uv0;
    gl_Position = frame.view_proj * world;
}

#version 450
// Forward PBR pass, vertex stage: world-space position, normal and tangent for per-pixel
// shading, plus UVs and vertex colour.

#include "bindings.glsl"
#include "uv_channels.glsl"
#include "instance.glsl"

layout(location = LOCATION_POSITION) in vec3 in_position;
layout(location = LOCATION_NORMAL) in vec3 in_normal;
layout(location = LOCATION_TANGENT) in vec4 in_tangent;
layout(location = LOCATION_UV0) in vec2 in_uv0;
layout(location = LOCATION_UV1) in vec2 in_uv1;
layout(location = LOCATION_COLOR) in vec4 in_color;

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_world_normal;
layout(location = 2) out vec4 out_world_tangent;
layout(location = 3) out vec2 out_uv0;
layout(location = 4) out vec2 out_uv1;
layout(location = 5) out vec4 out_color;
layout(location = 7) out vec4 out_uv_channels;

void main() {
    vec4 world = instance_model * vec4(in_position, 1.0);
    out_world_position = world.xyz;
    out_world_normal = instance_normal_matrix * in_normal;
    // Tangents transform with the model matrix (they lie in the surface); w keeps handedness.
    out_world_tangent = vec4(mat3(instance_model) * in_tangent.xyz, in_tangent.w);
    out_uv0 = in_uv0;
    out_uv1 = in_uv1;
    out_color = in_color;
    out_uv_channels = uv_channels(material, in_uv0, in_uv1);
    gl_Position = frame.view_proj * world;
}

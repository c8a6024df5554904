#version 450
// Depth pre-pass, vertex stage: the opaque draws' vertices in the camera's clip space, computed
// as pbr_forward.vert computes them (so that the depth matches the forward pass's), and what
// shadow.frag's alpha test needs.

#include "bindings.glsl"
#include "instance.glsl"

layout(location = LOCATION_POSITION) in vec3 in_position;
layout(location = LOCATION_UV0) in vec2 in_uv0;
layout(location = LOCATION_UV1) in vec2 in_uv1;
layout(location = LOCATION_COLOR) in vec4 in_color;

layout(location = 3) out vec2 out_uv0;
layout(location = 4) out vec2 out_uv1;
layout(location = 5) out float out_alpha;
layout(location = 6) flat out uint out_material_index;

void main() {
    vec4 world = instance_model * vec4(in_position, 1.0);
    out_uv0 = in_uv0;
    out_uv1 = in_uv1;
    out_alpha = in_color.a;
    out_material_index = instance_material_index;
    gl_Position = frame.view_proj * world;
}

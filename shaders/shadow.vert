#version 450
// Shadow-map pass, vertex stage: the caster's vertices in one layer's light clip space (its
// matrix a push constant), and what the alpha test needs.

#include "bindings.glsl"
#include "instance.glsl"

layout(push_constant) uniform ShadowLayer {
    mat4 light_view_proj;
};

layout(location = LOCATION_POSITION) in vec3 in_position;
layout(location = LOCATION_UV0) in vec2 in_uv0;
layout(location = LOCATION_UV1) in vec2 in_uv1;
layout(location = LOCATION_COLOR) in vec4 in_color;

layout(location = 3) out vec2 out_uv0;
layout(location = 4) out vec2 out_uv1;
layout(location = 5) out float out_alpha;
layout(location = 6) flat out uint out_material_index;

void main() {
    out_uv0 = in_uv0;
    out_uv1 = in_uv1;
    out_alpha = in_color.a;
    out_material_index = instance_material_index;
    gl_Position = light_view_proj * (instance_model * vec4(in_position, 1.0));
}

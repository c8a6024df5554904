#version 450
// Forward PBR pass, fragment stage: punctual lights through the BRDF variant chosen by the
// BRDF_VARIANT specialization constant, plus emission; writes radiance × exposure.

#include "bindings.glsl"
#include "lights.glsl"

layout(constant_id = SPEC_BRDF_VARIANT) const uint BRDF_VARIANT = BRDF_KHRONOS;

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_world_normal;
layout(location = 2) in vec2 in_uv0;

layout(location = 0) out vec4 out_radiance;

void main() {
    GpuMaterial material = materials[draw.material_index];
    Surface s;
    s.normal = normalize(in_world_normal);
    if (!gl_FrontFacing) {
        s.normal = -s.normal;  // back faces are lit with the flipped normal
    }
    s.base_color = material.base_color.rgb;
    s.metallic = saturate(material.metallic);
    s.roughness = clamp_roughness(material.roughness);

    vec3 V = normalize(frame.camera_position.xyz - in_world_position);
    vec3 radiance = material.emissive;
    for (uint i = 0u; i < frame.light_count; ++i) {
        vec3 L;
        vec3 incident = light_incident(lights[i], in_world_position, L);
        float NoL = dot(s.normal, L);
        if (NoL > 0.0) {
            radiance += evaluate_brdf(BRDF_VARIANT, s, V, L) * incident * NoL;
        }
    }
    out_radiance = vec4(radiance * frame.exposure, 1.0);
}

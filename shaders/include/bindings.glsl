#ifndef BINDINGS_GLSL
#define BINDINGS_GLSL

#include "glint_constants.glsl"
#include "types.glsl"

layout(set = SET_FRAME, binding = BINDING_FRAME_UNIFORMS, std140) uniform FrameBlock {
    FrameUniforms frame;
};

layout(set = SET_FRAME, binding = BINDING_LIGHTS, std430) readonly buffer LightBlock {
    GpuLight lights[];
};

layout(set = SET_FRAME, binding = BINDING_IRRADIANCE) uniform samplerCube irradiance_map;
layout(set = SET_FRAME, binding = BINDING_PREFILTERED) uniform samplerCube prefiltered_map;
layout(set = SET_FRAME, binding = BINDING_BRDF_LUT) uniform sampler2D brdf_lut;
layout(set = SET_FRAME, binding = BINDING_SHEEN_PREFILTERED) uniform samplerCube sheen_map;
layout(set = SET_FRAME, binding = BINDING_SHEEN_LUT) uniform sampler2D sheen_lut;
layout(set = SET_FRAME, binding = BINDING_SCENE_COLOR) uniform sampler2D scene_color;

layout(set = SET_FRAME, binding = BINDING_MATERIALS, std430) readonly buffer MaterialBlock {
    GpuMaterial materials[];
};
layout(set = SET_MATERIAL, binding = BINDING_BASE_COLOR_TEXTURE) uniform sampler2D base_color_texture;
layout(set = SET_MATERIAL, binding = BINDING_METALLIC_ROUGHNESS_TEXTURE) uniform sampler2D metallic_roughness_texture;
layout(set = SET_MATERIAL, binding = BINDING_NORMAL_TEXTURE) uniform sampler2D normal_texture;
layout(set = SET_MATERIAL, binding = BINDING_OCCLUSION_TEXTURE) uniform sampler2D occlusion_texture;
layout(set = SET_MATERIAL, binding = BINDING_EMISSIVE_TEXTURE) uniform sampler2D emissive_texture;
layout(set = SET_MATERIAL, binding = BINDING_CLEARCOAT_TEXTURE) uniform sampler2D clearcoat_texture;
layout(set = SET_MATERIAL, binding = BINDING_CLEARCOAT_ROUGHNESS_TEXTURE) uniform sampler2D clearcoat_roughness_texture;
layout(set = SET_MATERIAL, binding = BINDING_CLEARCOAT_NORMAL_TEXTURE) uniform sampler2D clearcoat_normal_texture;
layout(set = SET_MATERIAL, binding = BINDING_SPECULAR_TEXTURE) uniform sampler2D specular_texture;
layout(set = SET_MATERIAL, binding = BINDING_SPECULAR_COLOR_TEXTURE) uniform sampler2D specular_color_texture;
layout(set = SET_MATERIAL, binding = BINDING_SHEEN_COLOR_TEXTURE) uniform sampler2D sheen_color_texture;
layout(set = SET_MATERIAL, binding = BINDING_SHEEN_ROUGHNESS_TEXTURE) uniform sampler2D sheen_roughness_texture;
layout(set = SET_MATERIAL, binding = BINDING_IRIDESCENCE_TEXTURE) uniform sampler2D iridescence_texture;
layout(set = SET_MATERIAL, binding = BINDING_IRIDESCENCE_THICKNESS_TEXTURE) uniform sampler2D iridescence_thickness_texture;
layout(set = SET_MATERIAL, binding = BINDING_ANISOTROPY_TEXTURE) uniform sampler2D anisotropy_texture;
layout(set = SET_MATERIAL, binding = BINDING_TRANSMISSION_TEXTURE) uniform sampler2D transmission_texture;
layout(set = SET_MATERIAL, binding = BINDING_THICKNESS_TEXTURE) uniform sampler2D thickness_texture;
layout(set = SET_MATERIAL, binding = BINDING_DIFFUSE_TRANSMISSION_TEXTURE) uniform sampler2D diffuse_transmission_texture;
layout(set = SET_MATERIAL, binding = BINDING_DIFFUSE_TRANSMISSION_COLOR_TEXTURE) uniform sampler2D diffuse_transmission_color_texture;

layout(set = SET_FRAME, binding = BINDING_INSTANCES, std430) readonly buffer InstanceBlock {
    GpuInstance instances[];
};

#endif

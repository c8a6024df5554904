#ifndef BINDINGS_GLSL
#define BINDINGS_GLSL

#include "glint_constants.glsl"
#include "types.glsl"

layout(set = SET_FRAME, binding = BINDING_FRAME_UNIFORMS, std140) uniform FrameBlock {
    FrameUniforms frame;
};

// The frame's lights (the first light_count records are set). A uniform block, not a storage
// buffer, as the material row below is: see BINDING_MATERIAL_UNIFORMS in shader_interface.rs.
layout(set = SET_FRAME, binding = BINDING_LIGHTS, std140) uniform LightBlock {
    GpuLight lights[MAX_LIGHTS];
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
// The drawn material's row of the table (a dynamic offset per draw), which the forward pass
// reads: on llvmpipe a storage-buffer load runs lane by lane, a uniform block's at a constant
// offset once (shader_interface.rs, BINDING_MATERIAL_UNIFORMS).
layout(set = SET_FRAME, binding = BINDING_MATERIAL_UNIFORMS, std140) uniform MaterialUniformBlock {
    GpuMaterial material;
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

#endif

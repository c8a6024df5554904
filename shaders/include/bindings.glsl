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

layout(set = SET_SCENE, binding = BINDING_MATERIALS, std430) readonly buffer MaterialBlock {
    GpuMaterial materials[];
};

// Per-draw data.
layout(push_constant, std430) uniform DrawConstants {
    mat4 model;
    mat3 normal_matrix;     // inverse-transpose of model's upper 3x3
    uint material_index;
} draw;

#endif

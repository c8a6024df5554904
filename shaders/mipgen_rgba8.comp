#version 450
// Mip levels of RGBA8 textures, UNORM or sRGB (include/mipgen.glsl).
#define MIP_DESTINATION_FORMAT rgba8
#include "mipgen.glsl"

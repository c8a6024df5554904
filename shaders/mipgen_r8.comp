#version 450
// Mip levels of textures packed to one channel (render/texture_channels.rs; include/mipgen.glsl).
#define MIP_DESTINATION_FORMAT r8
#include "mipgen.glsl"

#version 450
// Mip levels of textures packed to two channels (render/texture_channels.rs; include/mipgen.glsl).
#define MIP_DESTINATION_FORMAT rg8
#include "mipgen.glsl"

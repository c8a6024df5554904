#ifndef COMMON_GLSL
#define COMMON_GLSL

#include "glint_constants.glsl"

const float PI = 3.14159265358979323846;

float saturate(float x) { return clamp(x, 0.0, 1.0); }
vec3 saturate(vec3 x) { return clamp(x, vec3(0.0), vec3(1.0)); }
float pow5(float x) { float x2 = x * x; return x2 * x2 * x; }

float max3(vec3 v) { return max(v.x, max(v.y, v.z)); }

#endif

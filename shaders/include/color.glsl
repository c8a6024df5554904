#ifndef COLOR_GLSL
#define COLOR_GLSL

// The exact sRGB opto-electronic transfer function (IEC 61966-2-1), applied per channel.
vec3 srgb_encode(vec3 linear) {
    vec3 c = clamp(linear, 0.0, 1.0);
    vec3 low = c * 12.92;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

#endif

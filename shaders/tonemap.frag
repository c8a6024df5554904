#version 450
// Tone-map pass: resolved HDR (radiance × exposure, premultiplied by coverage) → display
// transform → exact sRGB encode, written to an RGBA8_UNORM target with straight alpha.

#include "common.glsl"
#include "color.glsl"
#include "tonemap.glsl"

layout(constant_id = SPEC_TONEMAP_OPERATOR) const uint TONEMAP_OPERATOR = TONEMAP_NEUTRAL;

layout(set = 0, binding = BINDING_TONEMAP_SOURCE) uniform sampler2D hdr_source;

layout(location = 0) out vec4 out_color;

void main() {
    vec4 hdr = texelFetch(hdr_source, ivec2(gl_FragCoord.xy), 0);
    float coverage = saturate(hdr.a);
    // MSAA resolve averages colour with the (zero) transparent background: un-premultiply so
    // edge pixels are tone-mapped at their true radiance.
    vec3 radiance = coverage > 0.0 ? max(hdr.rgb, vec3(0.0)) / coverage : vec3(0.0);
    out_color = vec4(srgb_encode(apply_tonemap(TONEMAP_OPERATOR, radiance)), coverage);
}

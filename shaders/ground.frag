#version 450
// Contact shadow on a ground plane under the scene (model-viewer's shadow-intensity): drawn
// after the opaque objects as a full-screen pass that intersects each pixel's view ray with the
// plane, depth-tested against the scene, and writes black with an alpha of the shadow's
// darkness (premultiplied), so that the ground is transparent wherever nothing shadows it and
// composes over any background. The light is straight down; the filter is four times as wide
// as the lights' PCF, a soft contact shadow.

#include "bindings.glsl"
#include "shadows.glsl"

layout(location = 0) in vec2 in_ndc;

layout(location = 0) out vec4 out_radiance;

void main() {
    vec4 near = frame.inverse_view_proj * vec4(in_ndc, 1.0, 1.0);
    vec4 far = frame.inverse_view_proj * vec4(in_ndc, 0.5, 1.0);
    vec3 origin = near.xyz / near.w;
    vec3 d = normalize(far.xyz / far.w - origin);
    float height = frame.ground_plane.x;
    if (abs(d.y) < 1e-6) {
        discard;
    }
    float t = (height - origin.y) / d.y;
    vec3 p = origin + d * t;
    vec2 offset = p.xz - frame.ground_plane.yz;
    float extent = frame.ground_plane.w;
    if (t <= 0.0 || abs(offset.x) > extent || abs(offset.y) > extent || origin.y < height) {
        discard;
    }
    vec4 clip = frame.view_proj * vec4(p, 1.0);
    gl_FragDepth = clip.z / clip.w;

    GpuShadow s = shadows[frame.ground_layer];
    vec4 light_clip = s.view_proj * vec4(p + vec3(0.0, 2.0 * s.params.x, 0.0), 1.0);
    vec3 ndc = light_clip.xyz / light_clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    vec2 texel = 4.0 / vec2(textureSize(shadow_maps, 0).xy);
    float lit = 0.0;
    for (int y = -2; y <= 2; ++y) {
        for (int x = -2; x <= 2; ++x) {
            lit += texture(shadow_maps, vec4(uv + vec2(x, y) * texel, float(frame.ground_layer), ndc.z));
        }
    }
    lit /= 25.0;
    // Fades out towards the plane's edge so that it never shows as a square.
    float edge = 1.0 - smoothstep(0.7, 1.0, max(abs(offset.x), abs(offset.y)) / extent);
    float alpha = frame.ground_strength * (1.0 - lit) * edge;
    out_radiance = vec4(0.0, 0.0, 0.0, alpha);
}

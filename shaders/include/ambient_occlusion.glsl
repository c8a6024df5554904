#ifndef AMBIENT_OCCLUSION_GLSL
#define AMBIENT_OCCLUSION_GLSL

// The screen-space ambient occlusion the forward pass multiplies into the environment light
// (computed before it by shaders/gtao.frag and gtao_denoise.frag from the depth pre-pass).

#include "bindings.glsl"
#include "common.glsl"

layout(set = SET_FRAME, binding = BINDING_AMBIENT_OCCLUSION) uniform sampler2D ambient_occlusion;

// The visibility at this fragment's pixel (the pre-pass has one sample per pixel).
float screen_space_visibility() {
    return texelFetch(ambient_occlusion, ivec2(gl_FragCoord.xy), 0).r;
}

// Specular occlusion from an ambient visibility (Lagarde & de Rousiers 2014, "Moving Frostbite
// to Physically Based Rendering", §4.10.2), with α = perceptual roughness²: the smoother the
// surface and the more grazing the view, the less a partly hidden hemisphere dims the lobe.
// Exactly 1 at visibility 1.
float specular_occlusion(float NoV, float visibility, float roughness) {
    float alpha = roughness * roughness;
    return saturate(pow(NoV + visibility, exp2(-16.0 * alpha - 1.0)) - 1.0 + visibility);
}

// The diffuse (x) and specular (y) occlusion of the environment light from the material's
// occlusion and the screen-space visibility: the smaller of the two estimates of the same
// hidden hemisphere (as Filament combines them), not their product, which would count a crease
// both see twice.
vec2 combined_occlusion(float material, float visibility, float NoV, float roughness) {
    return vec2(min(material, visibility), min(material, specular_occlusion(NoV, visibility, roughness)));
}

#endif

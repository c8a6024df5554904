#version 450
// Shadow-map pass and depth pre-pass, fragment stage: nothing for opaque casters; with
// ALPHA_TEST, MASK casters are cut at their alpha cutoff and BLEND casters at coverage 0.5, so
// that their holes let light through (and, in the pre-pass, show what is behind).

#include "material_inputs.glsl"

layout(constant_id = SPEC_SHADOW_ALPHA_TEST) const bool ALPHA_TEST = false;

layout(location = 3) in vec2 in_uv0;
layout(location = 4) in vec2 in_uv1;
layout(location = 5) in float in_alpha;
layout(location = 6) flat in uint in_material_index;

void main() {
    if (ALPHA_TEST) {
        UvFrame f = uv_frame(in_uv0, in_uv1, vec4(0.0));
        GpuMaterial m = materials[in_material_index];
        float alpha = m.base_color.a * sample_slot(base_color_texture, m, TEX_BASE_COLOR, f).a * in_alpha;
        float cutoff = (m.flags & MATERIAL_ALPHA_MASK) != 0u ? m.alpha_cutoff : 0.5;
        if (alpha < cutoff) {
            discard;
        }
    }
}

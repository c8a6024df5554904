#ifndef MATERIAL_INPUTS_GLSL
#define MATERIAL_INPUTS_GLSL

// Material sampling: UV-set selection, KHR_texture_transform, factor × texture × vertex colour.
//
// Texture gradients are taken from the interpolated UV sets alone, once, at the top of main
// (uniform control flow), and pushed through the transform's linear part; `textureGrad` then
// samples. Implicit derivatives of a UV that depends on storage-buffer data go wrong on
// lavapipe (Mesa 22.3) wherever a 2×2 quad straddles a triangle edge — helper invocations
// there do not see the material data — which drew every triangle edge as a line of wrong-mip
// texels. The explicit form is exact for the affine UV transform and driver-independent.
// A slot that reads UV set 0 untransformed (PLAIN_UV_SLOTS), or a UV channel the vertex stage
// transformed (UV_CHANNEL_A_SLOTS, UV_CHANNEL_B_SLOTS; see uv_channels.glsl), samples the
// interpolated UV with implicit derivatives instead: no storage-buffer data is involved in the
// fragment stage, and llvmpipe takes the LOD once per quad rather than per pixel
// (DamagedHelmet's frame about twice as fast there).

#include "bindings.glsl"
#include "uv_channels.glsl"

// Texture slots, in the order of GpuMaterial::uv_transforms.
const uint TEX_BASE_COLOR = 0u;
const uint TEX_METALLIC_ROUGHNESS = 1u;
const uint TEX_NORMAL = 2u;
const uint TEX_OCCLUSION = 3u;
const uint TEX_EMISSIVE = 4u;
const uint TEX_CLEARCOAT = 5u;
const uint TEX_CLEARCOAT_ROUGHNESS = 6u;
const uint TEX_CLEARCOAT_NORMAL = 7u;
const uint TEX_SPECULAR = 8u;
const uint TEX_SPECULAR_COLOR = 9u;
const uint TEX_SHEEN_COLOR = 10u;
const uint TEX_SHEEN_ROUGHNESS = 11u;
const uint TEX_IRIDESCENCE = 12u;
const uint TEX_IRIDESCENCE_THICKNESS = 13u;
const uint TEX_ANISOTROPY = 14u;
const uint TEX_TRANSMISSION = 15u;
const uint TEX_THICKNESS = 16u;
const uint TEX_DIFFUSE_TRANSMISSION = 17u;
const uint TEX_DIFFUSE_TRANSMISSION_COLOR = 18u;

// Both UV sets and their screen-space derivatives, and the vertex stage's UV channels.
struct UvFrame {
    vec2 uv[2];
    vec2 dx[2];
    vec2 dy[2];
    vec4 channels;  // A in xy, B in zw
};

UvFrame uv_frame(vec2 uv0, vec2 uv1, vec4 channels) {
    UvFrame f;
    f.uv[0] = uv0;
    f.uv[1] = uv1;
    f.channels = channels;
    f.dx[0] = dFdx(uv0);
    f.dy[0] = dFdy(uv0);
    f.dx[1] = dFdx(uv1);
    f.dy[1] = dFdy(uv1);
    return f;
}

// Bit i: slot i holds a texture of the material's own. Texture reads are a large part of a
// pixel's cost on llvmpipe (about 40 of 90 ms for an untextured full-screen surface at 720p),
// so a pipeline for a material without some textures reads their fallbacks' values instead.
layout(constant_id = SPEC_TEXTURED_SLOTS) const uint TEXTURED_SLOTS = 0xffffffffu;
// Bit i: slot i reads UV set 0 with no KHR_texture_transform. Its UV is then the interpolated
// input itself, depending on no storage-buffer data, so implicit derivatives are right (and on
// llvmpipe, which takes the LOD per 2×2 quad then, cheaper than explicit gradients per pixel).
// Alpha-tested pipelines set only the base colour's bit: it is sampled before the `discard`,
// after which a quad's derivatives are undefined.
layout(constant_id = SPEC_PLAIN_UV_SLOTS) const uint PLAIN_UV_SLOTS = 0u;

// Samples texture slot `slot` through its UV set and 3×2 KHR_texture_transform (rows r0, r1).
// sRGB textures use *_SRGB formats, so every sample is linear. An untextured slot gives what its
// 1×1 fallback holds (src/render/textures.rs): white, or the flat normal (128, 128, 255)/255.
vec4 sample_slot(sampler2D tex, GpuMaterial m, uint slot, UvFrame f) {
    if ((TEXTURED_SLOTS & (1u << slot)) == 0u) {
        bool normal = slot == TEX_NORMAL || slot == TEX_CLEARCOAT_NORMAL;
        return normal ? vec4(128.0 / 255.0, 128.0 / 255.0, 1.0, 1.0) : vec4(1.0);
    }
    if ((PLAIN_UV_SLOTS & (1u << slot)) != 0u) {
        return texture(tex, f.uv[0]);
    }
    if ((UV_CHANNEL_A_SLOTS & (1u << slot)) != 0u) {
        return texture(tex, f.channels.xy);
    }
    if ((UV_CHANNEL_B_SLOTS & (1u << slot)) != 0u) {
        return texture(tex, f.channels.zw);
    }
    SlotUv t = slot_uv(m, slot);
    vec2 uv = transform_uv(t, f.uv[t.set]);
    return textureGrad(tex, uv, transform_uv_derivative(t, f.dx[t.set]), transform_uv_derivative(t, f.dy[t.set]));
}

#endif

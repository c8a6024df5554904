// Constants shared by Rust and GLSL: the single source of truth.
//
// build.rs `include!`s this file and writes `glint_constants.glsl` (one `#define` per entry of
// `GLSL_UINT_CONSTANTS` / `GLSL_FLOAT_CONSTANTS`) into OUT_DIR, so a binding number, a light type
// id or a capacity can never drift between the two languages. Keep this file free of `use`
// statements and of anything but plain constants: build.rs compiles it without the crate.

/// Lights per frame: 64 KiB of `GpuLight`, the light uniform buffer's declared size.
pub const MAX_LIGHTS: u32 = 1024;

/// `GpuLight::kind` values (KHR_lights_punctual light types).
pub const LIGHT_DIRECTIONAL: u32 = 0;
pub const LIGHT_POINT: u32 = 1;
pub const LIGHT_SPOT: u32 = 2;

/// Values of the `BRDF_VARIANT` specialization constant.
pub const BRDF_KHRONOS: u32 = 0;
pub const BRDF_SEED: u32 = 1;

/// Values of the `TONEMAP_OPERATOR` specialization constant.
pub const TONEMAP_LINEAR: u32 = 0;
pub const TONEMAP_ACES: u32 = 1;
pub const TONEMAP_NEUTRAL: u32 = 2;
pub const TONEMAP_AGX: u32 = 3;

/// Specialization constant ids.
pub const SPEC_BRDF_VARIANT: u32 = 0;
pub const SPEC_TONEMAP_OPERATOR: u32 = 0;
/// Whether the forward pipeline includes image-based lighting: a specialization constant, not a
/// uniform, because llvmpipe runs both sides of a uniform branch under an execution mask.
pub const SPEC_IBL: u32 = 1;
/// pbr_forward.frag: the material extensions a pipeline evaluates (`MATERIAL_FEATURE_*` bits).
/// One pipeline per combination in use, so a material with none runs the core shading only.
pub const SPEC_MATERIAL_FEATURES: u32 = 2;
/// KHR_materials_clearcoat.
pub const MATERIAL_FEATURE_CLEARCOAT: u32 = 1;
/// KHR_materials_specular.
pub const MATERIAL_FEATURE_SPECULAR: u32 = 2;
/// KHR_materials_sheen.
pub const MATERIAL_FEATURE_SHEEN: u32 = 4;
/// KHR_materials_iridescence.
pub const MATERIAL_FEATURE_IRIDESCENCE: u32 = 8;
/// KHR_materials_anisotropy.
pub const MATERIAL_FEATURE_ANISOTROPY: u32 = 16;
/// KHR_materials_transmission (with KHR_materials_volume): drawn after the opaque pass, reading
/// its colour.
pub const MATERIAL_FEATURE_TRANSMISSION: u32 = 32;
/// KHR_materials_dispersion: the refraction traced per colour channel.
pub const MATERIAL_FEATURE_DISPERSION: u32 = 64;
/// KHR_materials_diffuse_transmission.
pub const MATERIAL_FEATURE_DIFFUSE_TRANSMISSION: u32 = 128;

/// pbr_forward.frag: whether lights sample their shadow maps (off: the shading of a frame
/// without shadows, unchanged).
pub const SPEC_SHADOWS: u32 = 3;
/// pbr_forward.frag: whether opaque draws read the screen-space ambient occlusion (off: the
/// shading of a frame without it, unchanged).
pub const SPEC_SSAO: u32 = 4;
/// Shaders reading material textures (material_inputs.glsl): bit i set when slot i holds a
/// texture of the material's own; an unset slot yields its fallback's value without sampling
/// (all set by default, as the shadow and pre-pass shaders leave it).
pub const SPEC_TEXTURED_SLOTS: u32 = 5;
/// pbr_forward.frag: whether the pipeline's materials are alphaMode MASK. Only those pipelines
/// contain the `discard`; on llvmpipe a shader that may discard costs ~10 ms more per 720p
/// full-screen surface, whether or not any fragment is discarded.
pub const SPEC_ALPHA_TEST: u32 = 6;
/// pbr_forward.frag: the `LIGHT_KIND_*` bits of the light kinds the frame has. Each kind present
/// gets a loop of its own over its run of the light buffer (sorted directional, point, spot), so
/// no light runs another kind's code under an execution mask; absent kinds cost nothing.
pub const SPEC_LIGHT_KINDS: u32 = 7;
/// Shaders reading material textures: bit i set when slot i reads UV set 0 with no
/// KHR_texture_transform, so that it samples with the hardware's own derivatives of the
/// interpolated UV (on llvmpipe, which then takes the LOD per quad instead of per pixel,
/// DamagedHelmet's frame took half the time).
pub const SPEC_PLAIN_UV_SLOTS: u32 = 8;
/// pbr_forward (both stages): bit i set when slot i reads the material's first (A) or second
/// (B) UV channel: a UV set through a KHR_texture_transform that the vertex stage applies. An
/// affine map of the UV commutes with interpolation, so the interpolated channel is the
/// transformed UV exactly, and it samples with implicit derivatives like a plain slot. Up to
/// two distinct (set, transform) pairs per material; further ones keep explicit gradients.
pub const SPEC_UV_CHANNEL_A_SLOTS: u32 = 9;
pub const SPEC_UV_CHANNEL_B_SLOTS: u32 = 10;
/// pbr_forward.frag: the occlusion and metallic-roughness slots read one texture alike (a packed
/// ORM map), so the occlusion is the metallic-roughness sample's red channel.
pub const SPEC_OCCLUSION_IN_METALLIC_ROUGHNESS: u32 = 11;
/// pbr_forward.frag: whether the frame shows a debug view. Only such pipelines contain the switch
/// on `FrameUniforms::debug_view`, which llvmpipe runs every case of (~5 ms per 720p full-screen
/// surface). The view itself stays a uniform: a switch on a specialization constant made
/// lavapipe overrun a stack buffer while compiling a transmissive variant.
pub const SPEC_DEBUG_VIEWS: u32 = 12;
pub const LIGHT_KIND_DIRECTIONAL: u32 = 1 << LIGHT_DIRECTIONAL;
pub const LIGHT_KIND_POINT: u32 = 1 << LIGHT_POINT;
pub const LIGHT_KIND_SPOT: u32 = 1 << LIGHT_SPOT;
/// shadow.frag: alpha-test casters (MASK by their cutoff, BLEND by coverage 0.5).
pub const SPEC_SHADOW_ALPHA_TEST: u32 = 0;
/// `GpuLight::shadow` of a light without a shadow map.
pub const SHADOW_NONE: u32 = 0xffff_ffff;
/// Shadow-map layers a frame can use: a directional light takes SHADOW_CASCADES, a spot light
/// one, a point light six; lights past the budget cast no shadow.
pub const MAX_SHADOW_LAYERS: u32 = 32;
pub const SHADOW_CASCADES: u32 = 4;
/// Default shadow-map edge, texels.
pub const DEFAULT_SHADOW_SIZE: u32 = 1024;

/// Descriptor sets and bindings. Set 0: per-frame data and the scene's material table; set 1:
/// one material's textures.
pub const SET_FRAME: u32 = 0;
pub const BINDING_FRAME_UNIFORMS: u32 = 0;
/// The frame's lights (`GpuLight`, sorted by kind) in set 0: a uniform buffer in the frame's
/// ring, for the reason given at BINDING_MATERIAL_UNIFORMS (one directional light over the box
/// filling a 720p view: 47 ms read from a storage buffer, 28 ms from a uniform block). The
/// device's `maxUniformBufferRange` may hold fewer than MAX_LIGHTS.
pub const BINDING_LIGHTS: u32 = 1;
/// Image-based lighting in set 0: irradiance cube, prefiltered cube, BRDF LUT.
pub const BINDING_IRRADIANCE: u32 = 2;
pub const BINDING_PREFILTERED: u32 = 3;
pub const BINDING_BRDF_LUT: u32 = 4;
/// KHR_materials_sheen's IBL in set 0: the Charlie-prefiltered cube and the sheen albedo LUT.
pub const BINDING_SHEEN_PREFILTERED: u32 = 7;
pub const BINDING_SHEEN_LUT: u32 = 8;
/// KHR_materials_transmission in set 0: the opaque pass's colour with its mip chain (radiance ×
/// exposure), read by transmissive draws.
pub const BINDING_SCENE_COLOR: u32 = 9;
/// Shadows in set 0: every shadow-map layer (a D32 2D array, compared) and each layer's
/// `GpuShadow` (its light-space matrix; a uniform buffer, as the lights are).
pub const BINDING_SHADOW_MAPS: u32 = 10;
pub const BINDING_SHADOWS: u32 = 11;
/// Screen-space ambient occlusion in set 0: the frame's visibility per pixel (R32_SFLOAT), read
/// by opaque draws at their own pixel.
pub const BINDING_AMBIENT_OCCLUSION: u32 = 12;
/// `FrameUniforms::ibl_flags` bits.
pub const IBL_ENABLED: u32 = 1;
pub const IBL_MULTISCATTER: u32 = 2;
/// The scene's material table (`GpuMaterial` per material handle) in set 0: growing it
/// replaces one frame-set binding, not every material's set.
pub const BINDING_MATERIALS: u32 = 6;
/// The drawn material's row of the same table in set 0, as a dynamic uniform buffer (offset
/// `material index × MATERIAL_ENTRY_BYTES`, set per draw): the forward pass reads its material
/// there. llvmpipe (Mesa 22.3) loads a storage buffer one lane at a time, with a bounds check
/// per lane and component, even at a uniform index, but a uniform buffer at a constant offset
/// with one scalar load: the box filling a 720p view with one light took 100-118 ms reading
/// the table, 59-67 ms reading a uniform block.
pub const BINDING_MATERIAL_UNIFORMS: u32 = 13;
/// Bytes per material-table row: `GpuMaterial` padded to a multiple of 256, the largest
/// `minUniformBufferOffsetAlignment` Vulkan allows, so every row is a valid dynamic offset.
pub const MATERIAL_ENTRY_BYTES: u32 = 1024;
pub const SET_MATERIAL: u32 = 1;
/// Textures in each material's set.
pub const MATERIAL_TEXTURE_COUNT: u32 = 19;
/// Material textures in set 1; every binding always holds a texture (a neutral 1×1 fallback
/// when the material has none), so the shader samples unconditionally.
pub const BINDING_BASE_COLOR_TEXTURE: u32 = 1;
pub const BINDING_METALLIC_ROUGHNESS_TEXTURE: u32 = 2;
pub const BINDING_NORMAL_TEXTURE: u32 = 3;
pub const BINDING_OCCLUSION_TEXTURE: u32 = 4;
pub const BINDING_EMISSIVE_TEXTURE: u32 = 5;
/// Extension textures in set 1 (fallbacks where unused, like the core ones).
pub const BINDING_CLEARCOAT_TEXTURE: u32 = 6;
pub const BINDING_CLEARCOAT_ROUGHNESS_TEXTURE: u32 = 7;
pub const BINDING_CLEARCOAT_NORMAL_TEXTURE: u32 = 8;
pub const BINDING_SPECULAR_TEXTURE: u32 = 9;
pub const BINDING_SPECULAR_COLOR_TEXTURE: u32 = 10;
pub const BINDING_SHEEN_COLOR_TEXTURE: u32 = 11;
pub const BINDING_SHEEN_ROUGHNESS_TEXTURE: u32 = 12;
pub const BINDING_IRIDESCENCE_TEXTURE: u32 = 13;
pub const BINDING_IRIDESCENCE_THICKNESS_TEXTURE: u32 = 14;
pub const BINDING_ANISOTROPY_TEXTURE: u32 = 15;
pub const BINDING_TRANSMISSION_TEXTURE: u32 = 16;
pub const BINDING_THICKNESS_TEXTURE: u32 = 17;
pub const BINDING_DIFFUSE_TRANSMISSION_TEXTURE: u32 = 18;
pub const BINDING_DIFFUSE_TRANSMISSION_COLOR_TEXTURE: u32 = 19;
/// `GpuMaterial::flags` bits.
pub const MATERIAL_UNLIT: u32 = 1;
pub const MATERIAL_ALPHA_MASK: u32 = 2;
pub const MATERIAL_ALPHA_BLEND: u32 = 4;
/// The tone-map pass reads the resolved HDR image through set 0, binding 0.
pub const BINDING_TONEMAP_SOURCE: u32 = 0;

/// Mip generation (compute): the previous level, sampled, and the level written.
pub const BINDING_MIP_SOURCE: u32 = 0;
/// The deformation pre-pass (`shaders/deform.comp`): skinning and morph targets of one draw's
/// vertices into its own output vertex buffer.
pub const BINDING_DEFORM_REST: u32 = 0;
pub const BINDING_DEFORM_SKIN: u32 = 1;
pub const BINDING_DEFORM_MORPH: u32 = 2;
pub const BINDING_DEFORM_WEIGHTS: u32 = 3;
pub const BINDING_DEFORM_JOINTS: u32 = 4;
pub const BINDING_DEFORM_OUTPUT: u32 = 5;
pub const DEFORM_GROUP_SIZE: u32 = 64;
/// Floats per vertex in `gpu_types::Vertex` (position 3, normal 3, tangent 4, uv0 2, uv1 2,
/// colour 4).
pub const VERTEX_FLOATS: u32 = 18;
pub const BINDING_MIP_DESTINATION: u32 = 1;
pub const SPEC_MIP_ENCODE_SRGB: u32 = 0;
/// prefilter_quadrature.comp: weight by the Charlie sheen distribution instead of GGX.
pub const SPEC_PREFILTER_CHARLIE: u32 = 0;
/// Workgroup edge of the 2D compute passes.
pub const COMPUTE_TILE: u32 = 8;

/// The split-sum BRDF LUT: N·V × roughness texels (R16G16_SFLOAT: A, B) and the GGX
/// importance samples per texel.
pub const BRDF_LUT_SIZE: u32 = 128;
/// The Charlie-prefiltered cube's faces (one mip per sheen roughness step): the sheen lobe
/// spans most of the hemisphere at every roughness, so a small cube holds it.
pub const SHEEN_PREFILTER_SIZE: u32 = 16;
/// The environment level the Charlie quadrature sums over (SHEEN_SOURCE_SIZE² faces): a lobe
/// tens of texels wide even at 16², where 32² cost four times the bake.
pub const SHEEN_SOURCE_SIZE: u32 = 16;
/// The sheen albedo LUT E(N·V, sheen roughness): a smooth function of both.
pub const SHEEN_LUT_SIZE: u32 = 64;
pub const BRDF_LUT_SAMPLES: u32 = 1024;
pub const BINDING_LUT_OUTPUT: u32 = 0;

/// `FrameUniforms::debug_view` values: the final image, or one term of it.
pub const DEBUG_VIEW_NONE: u32 = 0;
/// The IBL Lambert term, irradiance(n) × diffuse colour, before the Fresnel split.
pub const DEBUG_VIEW_DIFFUSE: u32 = 1;
/// The IBL specular term (single + multiple scattering).
pub const DEBUG_VIEW_SPECULAR: u32 = 2;
/// Punctual lights only (no IBL, no emission).
pub const DEBUG_VIEW_LIGHTS: u32 = 3;
/// Image-based lighting only (diffuse + specular, no punctual lights or emission).
pub const DEBUG_VIEW_IBL: u32 = 4;
/// Material inputs shown as data (no lighting, no exposure; the renderer tone-maps them with
/// `linear`, so colours appear as authored): base colour, world normal × 0.5 + 0.5,
/// metallic, roughness, occlusion, emission.
pub const DEBUG_VIEW_BASE_COLOR: u32 = 5;
pub const DEBUG_VIEW_NORMAL: u32 = 6;
pub const DEBUG_VIEW_METALLIC: u32 = 7;
pub const DEBUG_VIEW_ROUGHNESS: u32 = 8;
pub const DEBUG_VIEW_OCCLUSION: u32 = 9;
pub const DEBUG_VIEW_EMISSIVE: u32 = 10;
/// Views at or above this id are material data.
pub const DEBUG_VIEW_FIRST_DATA: u32 = DEBUG_VIEW_BASE_COLOR;
pub const DEBUG_VIEW_LAST_DATA: u32 = DEBUG_VIEW_EMISSIVE;
/// What KHR_materials_clearcoat adds: the coat's reflection (punctual + IBL), blend included.
pub const DEBUG_VIEW_CLEARCOAT: u32 = 11;
/// What KHR_materials_sheen adds: the sheen lobe (punctual + IBL).
pub const DEBUG_VIEW_SHEEN: u32 = 12;
/// What KHR_materials_transmission and KHR_materials_diffuse_transmission let through
/// (punctual + IBL, attenuation by the volume included).
pub const DEBUG_VIEW_TRANSMISSION: u32 = 13;
/// KHR_materials_iridescence's thin-film Fresnel at the view angle (RGB).
pub const DEBUG_VIEW_IRIDESCENCE: u32 = 14;
/// How lit each point is by the lights' shadow maps (white lit, black shadowed), tinted per
/// directional cascade (red, green, blue, yellow from near to far).
pub const DEBUG_VIEW_SHADOWS: u32 = 15;

/// What the screen-space ambient occlusion multiplies into the image-based lighting (1 open,
/// 0 occluded; data, no lighting).
pub const DEBUG_VIEW_AMBIENT_OCCLUSION: u32 = 16;

/// Ambient-occlusion passes (full-screen, `shaders/gtao.frag` and `shaders/gtao_denoise.frag`):
/// the camera's depth pre-pass and the raw visibility (read by the denoiser).
pub const BINDING_AO_DEPTH: u32 = 0;
pub const BINDING_AO_INPUT: u32 = 1;
/// GTAO slices per pixel, and depth samples per slice side.
pub const SSAO_SLICES: u32 = 1;
pub const SSAO_STEPS: u32 = 12;

/// IBL bake passes (compute): source (sampled) and destination (storage) bindings.
pub const BINDING_BAKE_SOURCE: u32 = 0;
pub const BINDING_BAKE_DESTINATION: u32 = 1;
/// Edge of the environment cube's level 0.
pub const ENVIRONMENT_CUBE_SIZE: u32 = 512;
/// Edge of the irradiance cube, and the face edge of the environment mip level its quadrature
/// sums over (every texel of that level, 6 × 32² = 6,144 per irradiance texel).
pub const IRRADIANCE_SIZE: u32 = 32;
pub const IRRADIANCE_SOURCE_SIZE: u32 = 32;
/// Edge of the prefiltered specular cube's level 0 (levels: log2 + 1) and the GGX samples of
/// level 1 (each further level takes 4× as many, up to 1,024).
pub const PREFILTER_SIZE: u32 = 256;
pub const PREFILTER_SAMPLES: u32 = 512;
/// Levels at least this rough are integrated by quadrature over the environment level with
/// IRRADIANCE_SOURCE_SIZE² faces (their lobes span tens of its texels) instead of sampled.
pub const PREFILTER_QUADRATURE_ROUGHNESS: f32 = 0.5;

/// Vertex input locations.
pub const LOCATION_POSITION: u32 = 0;
pub const LOCATION_NORMAL: u32 = 1;
pub const LOCATION_TANGENT: u32 = 2;
pub const LOCATION_UV0: u32 = 3;
pub const LOCATION_UV1: u32 = 4;
pub const LOCATION_COLOR: u32 = 5;
/// The draw's instance record (`GpuInstance`) as per-instance attributes (vertex binding 1):
/// the model matrix's four columns, the normal matrix's three, the material index.
pub const LOCATION_INSTANCE_MODEL: u32 = 8;
pub const LOCATION_INSTANCE_NORMAL_MATRIX: u32 = 12;
pub const LOCATION_INSTANCE_MATERIAL: u32 = 15;

/// Smallest perceptual roughness the shading uses: below it α² underflows in fp32 and GGX's D
/// becomes a NaN-producing 0/0 at N·H = 1 (Filament's MIN_PERCEPTUAL_ROUGHNESS).
pub const MIN_ROUGHNESS: f32 = 0.045;
/// Smallest perceptual sheen roughness shaded: D_Charlie's exponent 1/α stays ≤ 204 (fp32
/// keeps sin(θ)^(1/α) finite and the LUT resolvable). The f64 reference clamps the same way.
pub const MIN_SHEEN_ROUGHNESS: f32 = 0.07;

pub const GLSL_UINT_CONSTANTS: &[(&str, u32)] = &[
    ("MAX_LIGHTS", MAX_LIGHTS),
    ("LIGHT_DIRECTIONAL", LIGHT_DIRECTIONAL),
    ("LIGHT_POINT", LIGHT_POINT),
    ("LIGHT_SPOT", LIGHT_SPOT),
    ("BRDF_KHRONOS", BRDF_KHRONOS),
    ("BRDF_SEED", BRDF_SEED),
    ("TONEMAP_LINEAR", TONEMAP_LINEAR),
    ("TONEMAP_ACES", TONEMAP_ACES),
    ("TONEMAP_NEUTRAL", TONEMAP_NEUTRAL),
    ("TONEMAP_AGX", TONEMAP_AGX),
    ("SPEC_BRDF_VARIANT", SPEC_BRDF_VARIANT),
    ("SPEC_TONEMAP_OPERATOR", SPEC_TONEMAP_OPERATOR),
    ("SPEC_IBL", SPEC_IBL),
    ("SPEC_MATERIAL_FEATURES", SPEC_MATERIAL_FEATURES),
    ("MATERIAL_FEATURE_CLEARCOAT", MATERIAL_FEATURE_CLEARCOAT),
    ("MATERIAL_FEATURE_SPECULAR", MATERIAL_FEATURE_SPECULAR),
    ("MATERIAL_FEATURE_SHEEN", MATERIAL_FEATURE_SHEEN),
    ("MATERIAL_FEATURE_IRIDESCENCE", MATERIAL_FEATURE_IRIDESCENCE),
    ("MATERIAL_FEATURE_ANISOTROPY", MATERIAL_FEATURE_ANISOTROPY),
    ("MATERIAL_FEATURE_TRANSMISSION", MATERIAL_FEATURE_TRANSMISSION),
    ("MATERIAL_FEATURE_DISPERSION", MATERIAL_FEATURE_DISPERSION),
    ("MATERIAL_FEATURE_DIFFUSE_TRANSMISSION", MATERIAL_FEATURE_DIFFUSE_TRANSMISSION),
    ("SPEC_SHADOWS", SPEC_SHADOWS),
    ("SPEC_SHADOW_ALPHA_TEST", SPEC_SHADOW_ALPHA_TEST),
    ("SPEC_SSAO", SPEC_SSAO),
    ("SPEC_TEXTURED_SLOTS", SPEC_TEXTURED_SLOTS),
    ("SPEC_ALPHA_TEST", SPEC_ALPHA_TEST),
    ("SPEC_LIGHT_KINDS", SPEC_LIGHT_KINDS),
    ("SPEC_PLAIN_UV_SLOTS", SPEC_PLAIN_UV_SLOTS),
    ("SPEC_UV_CHANNEL_A_SLOTS", SPEC_UV_CHANNEL_A_SLOTS),
    ("SPEC_UV_CHANNEL_B_SLOTS", SPEC_UV_CHANNEL_B_SLOTS),
    ("SPEC_OCCLUSION_IN_METALLIC_ROUGHNESS", SPEC_OCCLUSION_IN_METALLIC_ROUGHNESS),
    ("SPEC_DEBUG_VIEWS", SPEC_DEBUG_VIEWS),
    ("LIGHT_KIND_DIRECTIONAL", LIGHT_KIND_DIRECTIONAL),
    ("LIGHT_KIND_POINT", LIGHT_KIND_POINT),
    ("LIGHT_KIND_SPOT", LIGHT_KIND_SPOT),
    ("BINDING_AMBIENT_OCCLUSION", BINDING_AMBIENT_OCCLUSION),
    ("DEBUG_VIEW_AMBIENT_OCCLUSION", DEBUG_VIEW_AMBIENT_OCCLUSION),
    ("BINDING_AO_DEPTH", BINDING_AO_DEPTH),
    ("BINDING_AO_INPUT", BINDING_AO_INPUT),
    ("SSAO_SLICES", SSAO_SLICES),
    ("SSAO_STEPS", SSAO_STEPS),
    ("SHADOW_NONE", SHADOW_NONE),
    ("MAX_SHADOW_LAYERS", MAX_SHADOW_LAYERS),
    ("SHADOW_CASCADES", SHADOW_CASCADES),
    ("BINDING_SHADOW_MAPS", BINDING_SHADOW_MAPS),
    ("BINDING_SHADOWS", BINDING_SHADOWS),
    ("DEBUG_VIEW_SHADOWS", DEBUG_VIEW_SHADOWS),
    ("SET_FRAME", SET_FRAME),
    ("BINDING_FRAME_UNIFORMS", BINDING_FRAME_UNIFORMS),
    ("BINDING_LIGHTS", BINDING_LIGHTS),
    ("BINDING_IRRADIANCE", BINDING_IRRADIANCE),
    ("BINDING_PREFILTERED", BINDING_PREFILTERED),
    ("BINDING_BRDF_LUT", BINDING_BRDF_LUT),
    ("BINDING_SHEEN_PREFILTERED", BINDING_SHEEN_PREFILTERED),
    ("BINDING_SHEEN_LUT", BINDING_SHEEN_LUT),
    ("BINDING_SCENE_COLOR", BINDING_SCENE_COLOR),
    ("IBL_ENABLED", IBL_ENABLED),
    ("IBL_MULTISCATTER", IBL_MULTISCATTER),
    ("SET_MATERIAL", SET_MATERIAL),
    ("BINDING_MATERIALS", BINDING_MATERIALS),
    ("BINDING_MATERIAL_UNIFORMS", BINDING_MATERIAL_UNIFORMS),
    ("BINDING_BASE_COLOR_TEXTURE", BINDING_BASE_COLOR_TEXTURE),
    ("BINDING_METALLIC_ROUGHNESS_TEXTURE", BINDING_METALLIC_ROUGHNESS_TEXTURE),
    ("BINDING_NORMAL_TEXTURE", BINDING_NORMAL_TEXTURE),
    ("BINDING_OCCLUSION_TEXTURE", BINDING_OCCLUSION_TEXTURE),
    ("BINDING_EMISSIVE_TEXTURE", BINDING_EMISSIVE_TEXTURE),
    ("BINDING_CLEARCOAT_TEXTURE", BINDING_CLEARCOAT_TEXTURE),
    ("BINDING_CLEARCOAT_ROUGHNESS_TEXTURE", BINDING_CLEARCOAT_ROUGHNESS_TEXTURE),
    ("BINDING_CLEARCOAT_NORMAL_TEXTURE", BINDING_CLEARCOAT_NORMAL_TEXTURE),
    ("BINDING_SPECULAR_TEXTURE", BINDING_SPECULAR_TEXTURE),
    ("BINDING_SPECULAR_COLOR_TEXTURE", BINDING_SPECULAR_COLOR_TEXTURE),
    ("BINDING_SHEEN_COLOR_TEXTURE", BINDING_SHEEN_COLOR_TEXTURE),
    ("BINDING_SHEEN_ROUGHNESS_TEXTURE", BINDING_SHEEN_ROUGHNESS_TEXTURE),
    ("BINDING_IRIDESCENCE_TEXTURE", BINDING_IRIDESCENCE_TEXTURE),
    ("BINDING_IRIDESCENCE_THICKNESS_TEXTURE", BINDING_IRIDESCENCE_THICKNESS_TEXTURE),
    ("BINDING_ANISOTROPY_TEXTURE", BINDING_ANISOTROPY_TEXTURE),
    ("BINDING_TRANSMISSION_TEXTURE", BINDING_TRANSMISSION_TEXTURE),
    ("BINDING_THICKNESS_TEXTURE", BINDING_THICKNESS_TEXTURE),
    ("BINDING_DIFFUSE_TRANSMISSION_TEXTURE", BINDING_DIFFUSE_TRANSMISSION_TEXTURE),
    ("BINDING_DIFFUSE_TRANSMISSION_COLOR_TEXTURE", BINDING_DIFFUSE_TRANSMISSION_COLOR_TEXTURE),
    ("MATERIAL_UNLIT", MATERIAL_UNLIT),
    ("MATERIAL_ALPHA_MASK", MATERIAL_ALPHA_MASK),
    ("MATERIAL_ALPHA_BLEND", MATERIAL_ALPHA_BLEND),
    ("BINDING_TONEMAP_SOURCE", BINDING_TONEMAP_SOURCE),
    ("BINDING_MIP_SOURCE", BINDING_MIP_SOURCE),
    ("BINDING_DEFORM_REST", BINDING_DEFORM_REST),
    ("BINDING_DEFORM_SKIN", BINDING_DEFORM_SKIN),
    ("BINDING_DEFORM_MORPH", BINDING_DEFORM_MORPH),
    ("BINDING_DEFORM_WEIGHTS", BINDING_DEFORM_WEIGHTS),
    ("BINDING_DEFORM_JOINTS", BINDING_DEFORM_JOINTS),
    ("BINDING_DEFORM_OUTPUT", BINDING_DEFORM_OUTPUT),
    ("DEFORM_GROUP_SIZE", DEFORM_GROUP_SIZE),
    ("VERTEX_FLOATS", VERTEX_FLOATS),
    ("BINDING_MIP_DESTINATION", BINDING_MIP_DESTINATION),
    ("SPEC_MIP_ENCODE_SRGB", SPEC_MIP_ENCODE_SRGB),
    ("SPEC_PREFILTER_CHARLIE", SPEC_PREFILTER_CHARLIE),
    ("SHEEN_PREFILTER_SIZE", SHEEN_PREFILTER_SIZE),
    ("SHEEN_SOURCE_SIZE", SHEEN_SOURCE_SIZE),
    ("SHEEN_LUT_SIZE", SHEEN_LUT_SIZE),
    ("COMPUTE_TILE", COMPUTE_TILE),
    ("BRDF_LUT_SIZE", BRDF_LUT_SIZE),
    ("BRDF_LUT_SAMPLES", BRDF_LUT_SAMPLES),
    ("BINDING_LUT_OUTPUT", BINDING_LUT_OUTPUT),
    ("DEBUG_VIEW_NONE", DEBUG_VIEW_NONE),
    ("DEBUG_VIEW_LAST_DATA", DEBUG_VIEW_LAST_DATA),
    ("DEBUG_VIEW_CLEARCOAT", DEBUG_VIEW_CLEARCOAT),
    ("DEBUG_VIEW_SHEEN", DEBUG_VIEW_SHEEN),
    ("DEBUG_VIEW_TRANSMISSION", DEBUG_VIEW_TRANSMISSION),
    ("DEBUG_VIEW_IRIDESCENCE", DEBUG_VIEW_IRIDESCENCE),
    ("DEBUG_VIEW_DIFFUSE", DEBUG_VIEW_DIFFUSE),
    ("DEBUG_VIEW_SPECULAR", DEBUG_VIEW_SPECULAR),
    ("DEBUG_VIEW_LIGHTS", DEBUG_VIEW_LIGHTS),
    ("DEBUG_VIEW_IBL", DEBUG_VIEW_IBL),
    ("DEBUG_VIEW_BASE_COLOR", DEBUG_VIEW_BASE_COLOR),
    ("DEBUG_VIEW_NORMAL", DEBUG_VIEW_NORMAL),
    ("DEBUG_VIEW_METALLIC", DEBUG_VIEW_METALLIC),
    ("DEBUG_VIEW_ROUGHNESS", DEBUG_VIEW_ROUGHNESS),
    ("DEBUG_VIEW_OCCLUSION", DEBUG_VIEW_OCCLUSION),
    ("DEBUG_VIEW_EMISSIVE", DEBUG_VIEW_EMISSIVE),
    ("DEBUG_VIEW_FIRST_DATA", DEBUG_VIEW_FIRST_DATA),
    ("BINDING_BAKE_SOURCE", BINDING_BAKE_SOURCE),
    ("BINDING_BAKE_DESTINATION", BINDING_BAKE_DESTINATION),
    ("ENVIRONMENT_CUBE_SIZE", ENVIRONMENT_CUBE_SIZE),
    ("IRRADIANCE_SOURCE_SIZE", IRRADIANCE_SOURCE_SIZE),
    ("PREFILTER_SIZE", PREFILTER_SIZE),
    ("LOCATION_POSITION", LOCATION_POSITION),
    ("LOCATION_NORMAL", LOCATION_NORMAL),
    ("LOCATION_TANGENT", LOCATION_TANGENT),
    ("LOCATION_UV0", LOCATION_UV0),
    ("LOCATION_UV1", LOCATION_UV1),
    ("LOCATION_COLOR", LOCATION_COLOR),
    ("LOCATION_INSTANCE_MODEL", LOCATION_INSTANCE_MODEL),
    ("LOCATION_INSTANCE_NORMAL_MATRIX", LOCATION_INSTANCE_NORMAL_MATRIX),
    ("LOCATION_INSTANCE_MATERIAL", LOCATION_INSTANCE_MATERIAL),
];

pub const GLSL_FLOAT_CONSTANTS: &[(&str, f32)] =
    &[("MIN_ROUGHNESS", MIN_ROUGHNESS), ("MIN_SHEEN_ROUGHNESS", MIN_SHEEN_ROUGHNESS)];

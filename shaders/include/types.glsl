#ifndef TYPES_GLSL
#define TYPES_GLSL

// GPU structs. Each has a #[repr(C)] mirror of the same name in src/render/gpu_types.rs; the
// layout test (tests/layouts.rs) compares member offsets read from the compiled SPIR-V.

// Per-frame constants (std140 uniform block).
struct FrameUniforms {
    mat4 view_proj;
    vec4 camera_position;   // xyz: eye in world space
    uint light_count;
    float exposure;         // the HDR target holds radiance × exposure
    float environment_intensity;
    uint ibl_flags;         // IBL_ENABLED | IBL_MULTISCATTER
    mat4 inverse_view_proj; // clip → world, for the skybox's view rays
    vec4 environment_rotation; // x: cos, y: sin of the rotation about +Y; z: skybox LOD
    uint debug_view;        // DEBUG_VIEW_*
    uint cascade_count;     // directional shadow cascades in use (0: no shadows this frame)
    float cascade_blend;    // fraction of each cascade blended into the next at its far end
    uint _pad0;
    vec4 camera_forward;    // xyz: unit view direction (cascades are chosen by view depth)
    vec4 cascade_splits;    // view depth of each cascade's far end
    vec4 ground_plane;      // contact-shadow ground: x height, y and z centre x, z, w half extent
    uint ground_layer;      // its shadow-map layer (the scene seen straight down)
    float ground_strength;  // darkness of its shadow, 0..1
    // The lights are sorted by kind: directional [0, first_point_light), point
    // [first_point_light, first_spot_light), spot [first_spot_light, light_count).
    uint first_point_light;
    uint first_spot_light;
};

// One KHR_lights_punctual light (std140 and std430 alike).
struct GpuLight {
    vec3 position;          // world space (point, spot)
    float range;            // <= 0: infinite
    vec3 direction;         // world-space direction the light travels (directional, spot)
    uint kind;              // LIGHT_DIRECTIONAL | LIGHT_POINT | LIGHT_SPOT
    vec3 color;             // linear Rec.709
    float intensity;        // lux (directional) or candela (point, spot)
    float spot_scale;       // 1 / max(0.001, cos(inner) - cos(outer))
    float spot_offset;      // -cos(outer) * spot_scale
    uint shadow;            // first shadow-map layer (SHADOW_NONE: casts no shadow)
    float _pad0;
};

// One shadow-map layer (std140 and std430 alike): world → light clip space, and the world size of a texel
// (x; per unit of distance from the light when y = 1, a perspective layer).
struct GpuShadow {
    mat4 view_proj;
    vec4 params;
};

// Metallic-roughness material (std140 and std430 alike). Texture i's UV transform is the 3×2 matrix
// (uv_transforms[2i].xyz, uv_transforms[2i+1].xyz) applied as vec3(uv, 1) · rows.
struct GpuMaterial {
    vec4 base_color;        // linear RGBA factor
    vec3 emissive;          // linear, already multiplied by KHR_materials_emissive_strength
    float metallic;
    float roughness;        // perceptual (artist) roughness
    float normal_scale;
    float occlusion_strength;
    float alpha_cutoff;
    uint flags;             // MATERIAL_UNLIT | MATERIAL_ALPHA_MASK | MATERIAL_ALPHA_BLEND
    float dielectric_f0;    // from KHR_materials_ior; 0.04 by default
    uint _pad0;
    uint _pad1;
    uvec4 tex_coords[5];    // UV set of texture slot i (TEX_*) at [i / 4][i % 4]
    vec4 clearcoat;         // KHR_materials_clearcoat: x factor, y perceptual roughness, z normal scale
    vec4 specular;          // KHR_materials_specular: rgb colour factor, a strength factor
    vec4 sheen;             // KHR_materials_sheen: rgb colour factor, a perceptual roughness factor
    vec4 iridescence;       // KHR_materials_iridescence: factor, film IOR, thickness min, max (nm)
    vec4 anisotropy;        // KHR_materials_anisotropy: x strength, y cos, z sin of the rotation,
                            // w 1 with a direction texture
    vec4 transmission;      // x transmission factor, y thickness (mesh units; 0 thin-walled),
                            // z attenuation distance (0: none), w dispersion (20 / Abbe number)
    vec4 attenuation;       // KHR_materials_volume: rgb attenuation colour
    vec4 diffuse_transmission; // rgb colour factor, a factor
    vec4 uv_transforms[38];
    vec4 _pad2[9];          // to MATERIAL_ENTRY_BYTES: each row is a uniform-buffer offset
};

#endif

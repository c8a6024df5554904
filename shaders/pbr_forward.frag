#version 450
// Forward PBR pass, fragment stage: glTF metallic-roughness material inputs, punctual lights
// through the BRDF variant chosen by the BRDF_VARIANT specialization constant, plus emission.
// Writes radiance × exposure; blended materials write premultiplied colour.

#include "bindings.glsl"
#include "lights.glsl"
#include "material_inputs.glsl"
#include "ibl.glsl"
#include "khr_specular.glsl"
#include "clearcoat.glsl"
#include "sheen.glsl"
#include "iridescence.glsl"
#include "anisotropy.glsl"
#include "transmission.glsl"
#include "shadows.glsl"
#include "ambient_occlusion.glsl"

layout(constant_id = SPEC_BRDF_VARIANT) const uint BRDF_VARIANT = BRDF_KHRONOS;
layout(constant_id = SPEC_IBL) const bool IBL = true;
layout(constant_id = SPEC_SHADOWS) const bool SHADOWS = false;
layout(constant_id = SPEC_SSAO) const bool SSAO = false;
// The material extensions this pipeline evaluates; a material without any draws with 0u and
// runs only the core shading (llvmpipe would run every branch of a runtime test).
layout(constant_id = SPEC_MATERIAL_FEATURES) const uint MATERIAL_FEATURES = 0u;
const bool CLEARCOAT = (MATERIAL_FEATURES & MATERIAL_FEATURE_CLEARCOAT) != 0u;
const bool SPECULAR = (MATERIAL_FEATURES & MATERIAL_FEATURE_SPECULAR) != 0u;
const bool SHEEN = (MATERIAL_FEATURES & MATERIAL_FEATURE_SHEEN) != 0u;
const bool IRIDESCENCE = (MATERIAL_FEATURES & MATERIAL_FEATURE_IRIDESCENCE) != 0u;
const bool ANISOTROPY = (MATERIAL_FEATURES & MATERIAL_FEATURE_ANISOTROPY) != 0u;
const bool TRANSMISSION = (MATERIAL_FEATURES & MATERIAL_FEATURE_TRANSMISSION) != 0u;
const bool DISPERSION = (MATERIAL_FEATURES & MATERIAL_FEATURE_DISPERSION) != 0u;
const bool DIFFUSE_TRANSMISSION = (MATERIAL_FEATURES & MATERIAL_FEATURE_DIFFUSE_TRANSMISSION) != 0u;
// The extensions that layer the Khronos BRDF (the seed BRDF has none).
const bool SPECULAR_EXT = SPECULAR && BRDF_VARIANT == BRDF_KHRONOS;
const bool IRIDESCENT = IRIDESCENCE && BRDF_VARIANT == BRDF_KHRONOS;
const bool TRANSMISSIVE = (TRANSMISSION || DIFFUSE_TRANSMISSION) && BRDF_VARIANT == BRDF_KHRONOS;
// Only alphaMode MASK pipelines may discard (a shader that can costs more on llvmpipe).
layout(constant_id = SPEC_ALPHA_TEST) const bool ALPHA_TEST = true;
// A packed ORM map: occlusion in the red channel of the metallic-roughness texture, read once.
layout(constant_id = SPEC_OCCLUSION_IN_METALLIC_ROUGHNESS) const bool OCCLUSION_IN_METALLIC_ROUGHNESS = false;
// LIGHT_KIND_* bits: the kinds whose loops the pipeline contains.
layout(constant_id = SPEC_LIGHT_KINDS) const uint LIGHT_KINDS = LIGHT_KIND_DIRECTIONAL | LIGHT_KIND_POINT | LIGHT_KIND_SPOT;
// Whether the frame shows a debug view (frame.debug_view); without, no switch runs per pixel.
layout(constant_id = SPEC_DEBUG_VIEWS) const bool DEBUG_VIEWS = true;

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_world_normal;
layout(location = 2) in vec4 in_world_tangent;
layout(location = 3) in vec2 in_uv0;
layout(location = 4) in vec2 in_uv1;
layout(location = 5) in vec4 in_color;
layout(location = 7) in vec4 in_uv_channels;

layout(location = 0) out vec4 out_radiance;

// The tangent frame (T, B, N) of the interpolated glTF tangent, B = cross(N, T)·w; an arbitrary
// one about N where the mesh has no tangents.
mat3 tangent_frame(vec3 geometric) {
    vec3 t = in_world_tangent.xyz;
    if (dot(t, t) < 1e-12) {
        t = abs(geometric.y) < 0.999 ? cross(vec3(0.0, 1.0, 0.0), geometric) : vec3(1.0, 0.0, 0.0);
    }
    t = normalize(t - geometric * dot(geometric, t));
    vec3 b = cross(geometric, t) * (in_world_tangent.w < 0.0 ? -1.0 : 1.0);
    return mat3(t, b, geometric);
}

// Normal mapping in MikkTSpace: n = normalize(T·x + B·y + N·z), B = cross(N, T)·w, with the
// tangent-space normal scaled in x and y by the texture's scale (glTF 2.0 §3.9.3).
// Without a normal texture the normal is the geometric one (glTF 2.0 §3.9.3), not the flat
// fallback texel's 128/255, which would tilt it by 0.3° and cost a tangent frame per pixel.
vec3 mapped_normal(sampler2D tex, GpuMaterial m, uint slot, float scale, vec3 geometric, UvFrame f) {
    if ((TEXTURED_SLOTS & (1u << slot)) == 0u || dot(in_world_tangent.xyz, in_world_tangent.xyz) < 1e-12) {
        return geometric;
    }
    vec3 n = sample_slot(tex, m, slot, f).xyz * 2.0 - 1.0;
    n.xy *= scale;
    return normalize(tangent_frame(geometric) * n);
}

// KHR_materials_transmission / _volume / _dispersion / _diffuse_transmission inputs.
Transmission transmission_inputs(GpuMaterial m, UvFrame f) {
    Transmission t;
    t.factor = TRANSMISSION ? saturate(m.transmission.x * sample_slot(transmission_texture, m, TEX_TRANSMISSION, f).r) : 0.0;
    // thicknessFactor is in the mesh's space: scaled by the instance's scale along the normal,
    // 1 / |M⁻ᵀ n| for the unit object-space normal n (the vertex stage's unnormalised normal).
    float thickness = m.transmission.y * sample_slot(thickness_texture, m, TEX_THICKNESS, f).g;
    t.thickness = thickness / max(length(in_world_normal), 1e-6);
    t.attenuation_color = m.attenuation.rgb;
    t.attenuation_distance = m.transmission.z;
    t.dispersion = m.transmission.w;
    t.ior = ior_from_f0(m.dielectric_f0);
    t.diffuse = 0.0;
    t.diffuse_color = vec3(1.0);
    if (DIFFUSE_TRANSMISSION) {
        t.diffuse = saturate(m.diffuse_transmission.a * sample_slot(diffuse_transmission_texture, m, TEX_DIFFUSE_TRANSMISSION, f).a);
        t.diffuse_color = m.diffuse_transmission.rgb * sample_slot(diffuse_transmission_color_texture, m, TEX_DIFFUSE_TRANSMISSION_COLOR, f).rgb;
    }
    return t;
}

// What every light's term needs of the fragment, found once before the light loops.
struct LightingInputs {
    Surface s;
    DielectricSpecular ds;
    Iridescence ir;       // IRIDESCENT only
    Anisotropy an;        // ANISOTROPY only
    Transmission tr;      // TRANSMISSIVE only
    Sheen sheen;          // SHEEN only
    float sheen_albedo_v;
    Clearcoat coat;       // CLEARCOAT only
    vec3 V;
    vec3 geometric;
    vec3 volume_exit;     // seen through a volume, lights are lit from where the view ray leaves it
    vec3 volume_transmittance;
    bool anisotropic;
    bool layered_fresnel;
};

// The punctual lights' sums, and what the debug views show of them.
struct LightSums {
    vec3 punctual;
    vec3 coat;
    vec3 sheen;             // DEBUG_VIEW_SHEEN
    vec3 transmission;      // DEBUG_VIEW_TRANSMISSION
    float shadowed_lights;  // DEBUG_VIEW_SHADOWS
    float visibility_sum;
};

// Adds light `light`'s reflected (and transmitted) radiance. `kind` is a constant at each call.
void add_light(uint kind, GpuLight light, LightingInputs x, inout LightSums sums) {
    vec3 L;
    vec3 incident = light_incident(kind, light, in_world_position, L);
    if (SHADOWS && light.shadow != SHADOW_NONE) {
        float visibility = shadow_visibility(kind, light, in_world_position, x.geometric, L);
        incident *= visibility;
        sums.visibility_sum += visibility;
        sums.shadowed_lights += 1.0;
    }
    if (TRANSMISSIVE) {
        vec3 L_exit;
        vec3 incident_exit = light_incident(kind, light, in_world_position + x.volume_exit, L_exit);
        vec3 through = transmitted_punctual(x.s, x.tr, x.ds, x.V, L_exit, incident_exit * x.volume_transmittance);
        sums.punctual += through;
        sums.transmission += through;
    }
    float NoL = dot(x.s.normal, L);
    if (NoL > 0.0) {
        vec3 f_base;
        if (x.layered_fresnel) {
            GgxLobe lobe = x.anisotropic ? ggx_lobe_anisotropic(x.s, x.an, x.V, L) : ggx_lobe(x.s, x.V, L);
            f_base = IRIDESCENT ? brdf_khronos_iridescent(x.s, x.ds, x.ir, lobe) : brdf_khronos_specular(x.s, x.ds, lobe);
        } else {
            f_base = evaluate_brdf(BRDF_VARIANT, x.s, x.V, L);
        }
        if (SHEEN) {
            // The base keeps what the sheen does not reflect, for this view and light.
            f_base *= sheen_scaling(x.sheen, x.sheen_albedo_v, sheen_albedo(NoL, x.sheen.roughness));
        }
        sums.punctual += f_base * incident * NoL;
    }
    if (SHEEN) {
        vec3 lobe = sheen_punctual(x.sheen, x.s.normal, x.V, L) * incident;
        sums.punctual += lobe;
        sums.sheen += lobe;
    }
    if (CLEARCOAT) {
        sums.coat += clearcoat_punctual(x.coat, x.V, L) * incident;
    }
}

void main() {
    UvFrame f = uv_frame(in_uv0, in_uv1, in_uv_channels);
    GpuMaterial m = material;
    vec4 base = m.base_color * sample_slot(base_color_texture, m, TEX_BASE_COLOR, f) * in_color;
    if (ALPHA_TEST && (m.flags & MATERIAL_ALPHA_MASK) != 0u && base.a < m.alpha_cutoff) {
        discard;
    }
    float alpha = (m.flags & MATERIAL_ALPHA_BLEND) != 0u ? base.a : 1.0;

    vec3 radiance;
    if ((m.flags & MATERIAL_UNLIT) != 0u) {
        radiance = base.rgb;
    } else {
        vec3 geometric = normalize(in_world_normal);
        if (!gl_FrontFacing) {
            geometric = -geometric;  // double-sided: back faces lit with the flipped normal
        }
        Surface s;
        s.normal = mapped_normal(normal_texture, m, TEX_NORMAL, m.normal_scale, geometric, f);
        vec4 mr = sample_slot(metallic_roughness_texture, m, TEX_METALLIC_ROUGHNESS, f);
        s.base_color = base.rgb;
        s.metallic = saturate(m.metallic * mr.b);
        s.roughness = clamp_roughness(m.roughness * mr.g);
        s.f0 = m.dielectric_f0;
        s.diffuse_scale = 1.0;

        DielectricSpecular ds = dielectric_specular(s.f0, vec3(1.0), 1.0);
        bool specular_ext = SPECULAR_EXT;
        if (specular_ext) {
            float weight = m.specular.a * sample_slot(specular_texture, m, TEX_SPECULAR, f).a;
            vec3 color = m.specular.rgb * sample_slot(specular_color_texture, m, TEX_SPECULAR_COLOR, f).rgb;
            ds = dielectric_specular(s.f0, color, weight);
        }
        Clearcoat coat;
        if (CLEARCOAT) {
            coat.factor = saturate(m.clearcoat.x * sample_slot(clearcoat_texture, m, TEX_CLEARCOAT, f).r);
            coat.roughness = clamp_roughness(m.clearcoat.y * sample_slot(clearcoat_roughness_texture, m, TEX_CLEARCOAT_ROUGHNESS, f).g);
            coat.normal = mapped_normal(clearcoat_normal_texture, m, TEX_CLEARCOAT_NORMAL, m.clearcoat.z, geometric, f);
        }

        vec3 V = normalize(frame.camera_position.xyz - in_world_position);
        bool iridescent = IRIDESCENT;
        Iridescence ir;
        if (iridescent) {
            float factor = m.iridescence.x * sample_slot(iridescence_texture, m, TEX_IRIDESCENCE, f).r;
            float t = sample_slot(iridescence_thickness_texture, m, TEX_IRIDESCENCE_THICKNESS, f).g;
            float thickness = mix(m.iridescence.z, m.iridescence.w, t);
            ir = iridescence_at(saturate(factor), m.iridescence.y, thickness, ds, s.base_color, max(dot(s.normal, V), MIN_N_DOT_V));
        }
        // KHR_materials_anisotropy at strength 0 takes the isotropic path itself, so that it draws
        // exactly as the core material does.
        Anisotropy an;
        bool anisotropic = false;
        if (ANISOTROPY && BRDF_VARIANT == BRDF_KHRONOS) {
            an = anisotropy_at(m, sample_slot(anisotropy_texture, m, TEX_ANISOTROPY, f).rgb, tangent_frame(geometric));
            anisotropic = an.strength > 0.0;
        }
        bool transmissive = TRANSMISSIVE;
        Transmission tr;
        if (transmissive) {
            tr = transmission_inputs(m, f);
            s.diffuse_scale = (1.0 - tr.factor) * (1.0 - tr.diffuse);
        }
        bool layered_fresnel = iridescent || specular_ext || anisotropic || transmissive;
        Sheen sheen;
        float sheen_albedo_v = 0.0;
        if (SHEEN) {
            sheen.color = m.sheen.rgb * sample_slot(sheen_color_texture, m, TEX_SHEEN_COLOR, f).rgb;
            float r = m.sheen.a * sample_slot(sheen_roughness_texture, m, TEX_SHEEN_ROUGHNESS, f).a;
            sheen.roughness = clamp(r, MIN_SHEEN_ROUGHNESS, 1.0);
            sheen_albedo_v = sheen_albedo(max(dot(s.normal, V), MIN_N_DOT_V), sheen.roughness);
        }
        vec3 emitted = m.emissive * sample_slot(emissive_texture, m, TEX_EMISSIVE, f).rgb;
        // Seen through a volume, a light is lit from where the refracted view ray leaves it.
        vec3 volume_exit = vec3(0.0);
        vec3 volume_transmittance = vec3(1.0);
        if (transmissive) {
            volume_exit = volume_ray(s.normal, V, tr, tr.ior);
            volume_transmittance = volume_attenuation(tr, length(volume_exit));
        }
        LightingInputs x = LightingInputs(s, ds, ir, an, tr, sheen, sheen_albedo_v, coat, V, geometric,
            volume_exit, volume_transmittance, anisotropic, layered_fresnel);
        LightSums sums = LightSums(vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), 0.0, 0.0);
        // One loop per kind present, over its run of the sorted light buffer.
        if ((LIGHT_KINDS & LIGHT_KIND_DIRECTIONAL) != 0u) {
            for (uint i = 0u; i < frame.first_point_light; ++i) {
                add_light(LIGHT_DIRECTIONAL, lights[i], x, sums);
            }
        }
        if ((LIGHT_KINDS & LIGHT_KIND_POINT) != 0u) {
            for (uint i = frame.first_point_light; i < frame.first_spot_light; ++i) {
                add_light(LIGHT_POINT, lights[i], x, sums);
            }
        }
        if ((LIGHT_KINDS & LIGHT_KIND_SPOT) != 0u) {
            for (uint i = frame.first_spot_light; i < frame.light_count; ++i) {
                add_light(LIGHT_SPOT, lights[i], x, sums);
            }
        }
        vec3 punctual = sums.punctual;
        vec3 coat_punctual = sums.coat;
        vec3 sheen_term = sums.sheen;  // DEBUG_VIEW_SHEEN
        vec3 transmission_term = sums.transmission;  // DEBUG_VIEW_TRANSMISSION
        float ao = OCCLUSION_IN_METALLIC_ROUGHNESS ? mr.r : sample_slot(occlusion_texture, m, TEX_OCCLUSION, f).r;
        float occlusion = 1.0 + m.occlusion_strength * (ao - 1.0);
        // What reaches the point of the diffuse (x) and specular (y) environment light: the
        // material's occlusion, and the screen-space occlusion where the depth pre-pass saw this
        // surface (opaque and masked draws; not glass or blended ones, drawn over what it saw).
        vec2 ibl_occlusion = vec2(occlusion);
        float screen_visibility = 1.0;  // DEBUG_VIEW_AMBIENT_OCCLUSION
        if (SSAO && !TRANSMISSION && (m.flags & MATERIAL_ALPHA_BLEND) == 0u) {
            screen_visibility = screen_space_visibility();
            ibl_occlusion = combined_occlusion(occlusion, screen_visibility, max(dot(s.normal, V), MIN_N_DOT_V), s.roughness);
        }
        IblTerms ibl = IblTerms(vec3(0.0), vec3(0.0), vec3(0.0), 0.0);
        vec3 coat_ibl = vec3(0.0);
        bool ibl_on = IBL && (frame.ibl_flags & IBL_ENABLED) != 0u;
        if (ibl_on) {
            if (layered_fresnel) {
                IblSamples l = ibl_samples(s.normal, V, s.roughness);
                if (anisotropic) {
                    l.specular_light = anisotropic_specular_light(s, an, V, anisotropic_bent_normal(s, an, V));
                }
                ibl = iridescent ? evaluate_ibl_iridescent(s, ds, ir, l, ibl_occlusion) : evaluate_ibl_specular(s, ds, l, ibl_occlusion);
            } else {
                ibl = evaluate_ibl(s, V, ibl_occlusion);
            }
            if (CLEARCOAT) {
                coat_ibl = clearcoat_ibl(coat, V) * ibl_occlusion.y;
            }
        }
        if (transmissive) {
            // What the dielectric lets past its specular lobe goes through: the opaque scene (or
            // the environment) behind, and the environment's irradiance from the far side.
            float below = ibl.below;
            if (!ibl_on) {
                // No environment, so no split-sum LUT: the Fresnel at the view angle.
                float NoV = max(dot(s.normal, V), MIN_N_DOT_V);
                below = (1.0 - s.metallic) * (1.0 - max3(mix(ds.f0, vec3(ds.f90), pow5(1.0 - NoV))));
            }
            vec3 through = vec3(0.0);
            if (TRANSMISSION) {
                // Only transmissive pipelines draw after the scene colour exists.
                through = below * tr.factor * transmitted_background(s, tr, V, in_world_position, DISPERSION, ibl_on);
            }
            if (ibl_on && DIFFUSE_TRANSMISSION) {
                vec3 far_irradiance = texture(irradiance_map, environment_direction(-s.normal)).rgb;
                through += below * (1.0 - tr.factor) * tr.diffuse * tr.diffuse_color * far_irradiance
                    * frame.environment_intensity * ibl_occlusion.x;
            }
            ibl.diffuse += through;
            transmission_term += through;
        }
        if (ibl_on && SHEEN) {
            float keep = max(1.0 - max3(sheen.color) * sheen_albedo_v, 0.0);
            vec3 sheen_light = sheen_ibl(sheen, s.normal, sheen_albedo_v) * ibl_occlusion.y;
            sheen_term += sheen_light;
            ibl.diffuse *= keep;
            ibl.specular = ibl.specular * keep + sheen_light;
            ibl.lambert *= keep;
        }
        vec3 coat_term = vec3(0.0);
        if (CLEARCOAT) {
            // The coat over everything below it, emission included: each base term keeps 1 − w.
            float w = clearcoat_blend(coat, V);
            coat_term = (coat_punctual + coat_ibl) * w;
            emitted *= 1.0 - w;
            punctual = punctual * (1.0 - w) + coat_punctual * w;
            ibl.diffuse *= 1.0 - w;
            ibl.specular = ibl.specular * (1.0 - w) + coat_ibl * w;
            ibl.lambert *= 1.0 - w;
        }
        if (DEBUG_VIEWS) {
            switch (frame.debug_view) {
                case DEBUG_VIEW_BASE_COLOR: radiance = s.base_color; break;
                case DEBUG_VIEW_NORMAL: radiance = s.normal * 0.5 + 0.5; break;
                case DEBUG_VIEW_METALLIC: radiance = vec3(s.metallic); break;
                case DEBUG_VIEW_ROUGHNESS: radiance = vec3(s.roughness); break;
                case DEBUG_VIEW_OCCLUSION: radiance = vec3(occlusion); break;
                case DEBUG_VIEW_EMISSIVE: radiance = emitted; break;
                case DEBUG_VIEW_DIFFUSE: radiance = ibl.lambert; break;
                case DEBUG_VIEW_SPECULAR: radiance = ibl.specular; break;
                case DEBUG_VIEW_LIGHTS: radiance = punctual; break;
                case DEBUG_VIEW_IBL: radiance = ibl.diffuse + ibl.specular; break;
                case DEBUG_VIEW_CLEARCOAT: radiance = coat_term; break;
                case DEBUG_VIEW_SHEEN: radiance = sheen_term; break;
                // Glass shows what it lets through; everything else is drawn as usual, so that the
                // scene colour behind the glass is the real one.
                case DEBUG_VIEW_TRANSMISSION:
                    radiance = transmissive ? transmission_term : emitted + punctual + ibl.diffuse + ibl.specular;
                    break;
                case DEBUG_VIEW_SHADOWS:
                    radiance = (sums.shadowed_lights > 0.0 ? sums.visibility_sum / sums.shadowed_lights : 1.0) * cascade_tint(in_world_position);
                    break;
                case DEBUG_VIEW_AMBIENT_OCCLUSION: radiance = vec3(screen_visibility); break;
                case DEBUG_VIEW_IRIDESCENCE: radiance = iridescent ? mix(ir.f_dielectric, ir.f_metal, s.metallic) * ir.strength : vec3(0.0); break;
                default: radiance = emitted + punctual + ibl.diffuse + ibl.specular; break;
            }
        } else {
            radiance = emitted + punctual + ibl.diffuse + ibl.specular;
        }
    }
    // Material data views are shown as values, not scaled by exposure.
    bool data_view = DEBUG_VIEWS && ((frame.debug_view >= DEBUG_VIEW_FIRST_DATA && frame.debug_view <= DEBUG_VIEW_LAST_DATA)
        || frame.debug_view == DEBUG_VIEW_IRIDESCENCE || frame.debug_view == DEBUG_VIEW_SHADOWS
        || frame.debug_view == DEBUG_VIEW_AMBIENT_OCCLUSION);
    float exposure = data_view ? 1.0 : frame.exposure;
    out_radiance = vec4(radiance * exposure * alpha, alpha);
}

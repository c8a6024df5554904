#version 450
// Vertex deformation pre-pass: morph targets, then skinning (glTF 2.0 §3.7.2.2 and §3.7.3),
// one invocation per vertex, from the mesh's rest vertices into the draw's own output vertex
// buffer, which the forward pass then reads as its vertex buffer. Done in compute rather than
// in the vertex shader so the forward pass keeps one vertex format, a mesh drawn twice in
// different poses needs no shader variants, and tests read back exactly what is rasterized.
//
//   p' = p + Σ_t w_t Δp_t            (same for normals and tangents)
//   M  = Σ_k weight_k · joint[joint_k]      joint = world(joint node) · inverse bind
//   p'' = M p',  n'' = normalize(M⁻ᵀ n'),  t'' = normalize(M t')  (tangent w kept)

#include "common.glsl"

layout(local_size_x = DEFORM_GROUP_SIZE) in;

struct SkinVertex {
    uvec4 joints0;
    uvec4 joints1;
    vec4 weights0;
    vec4 weights1;
};

struct MorphDelta {
    vec4 position;
    vec4 normal;
    vec4 tangent;
};

layout(std430, set = 0, binding = BINDING_DEFORM_REST) readonly buffer Rest { float rest[]; };
layout(std430, set = 0, binding = BINDING_DEFORM_SKIN) readonly buffer Skin { SkinVertex skin[]; };
layout(std430, set = 0, binding = BINDING_DEFORM_MORPH) readonly buffer Morph { MorphDelta morph[]; };
layout(std430, set = 0, binding = BINDING_DEFORM_WEIGHTS) readonly buffer Weights { float weights[]; };
layout(std430, set = 0, binding = BINDING_DEFORM_JOINTS) readonly buffer Joints { mat4 joints[]; };
layout(std430, set = 0, binding = BINDING_DEFORM_OUTPUT) writeonly buffer Output { float deformed[]; };

layout(push_constant) uniform DeformConstants {
    uint vertex_count;
    uint target_count;
    uint skinned;
    uint _pad;
} pc;

vec3 read3(uint base) { return vec3(rest[base], rest[base + 1u], rest[base + 2u]); }

void main() {
    uint v = gl_GlobalInvocationID.x;
    if (v >= pc.vertex_count) {
        return;
    }
    uint base = v * VERTEX_FLOATS;
    vec3 p = read3(base);
    vec3 n = read3(base + 3u);
    vec4 t = vec4(read3(base + 6u), rest[base + 9u]);
    for (uint k = 0u; k < pc.target_count; ++k) {
        float w = weights[k];
        MorphDelta d = morph[k * pc.vertex_count + v];
        p += w * d.position.xyz;
        n += w * d.normal.xyz;
        t.xyz += w * d.tangent.xyz;
    }
    if (pc.skinned != 0u) {
        SkinVertex s = skin[v];
        mat4 m = s.weights0.x * joints[s.joints0.x] + s.weights0.y * joints[s.joints0.y]
               + s.weights0.z * joints[s.joints0.z] + s.weights0.w * joints[s.joints0.w]
               + s.weights1.x * joints[s.joints1.x] + s.weights1.y * joints[s.joints1.y]
               + s.weights1.z * joints[s.joints1.z] + s.weights1.w * joints[s.joints1.w];
        p = (m * vec4(p, 1.0)).xyz;
        n = transpose(inverse(mat3(m))) * n;
        t.xyz = mat3(m) * t.xyz;
    }
    n = length(n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0);
    t.xyz = length(t.xyz) > 0.0 ? normalize(t.xyz) : t.xyz;
    deformed[base] = p.x;
    deformed[base + 1u] = p.y;
    deformed[base + 2u] = p.z;
    deformed[base + 3u] = n.x;
    deformed[base + 4u] = n.y;
    deformed[base + 5u] = n.z;
    deformed[base + 6u] = t.x;
    deformed[base + 7u] = t.y;
    deformed[base + 8u] = t.z;
    deformed[base + 9u] = t.w;
    for (uint i = 10u; i < VERTEX_FLOATS; ++i) {
        deformed[base + i] = rest[base + i];  // texture coordinates and colour
    }
}

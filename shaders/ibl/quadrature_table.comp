#version 450
// The environment level with size² faces as a quadrature table, for the bakes that sum over
// every texel of it (irradiance.comp, prefilter_quadrature.comp): layer f holds face f's texels
// as (L·Ω, Ω), the radiance at the texel centre times the texel's exact solid angle. Each term
// of those sums is then one texel fetch instead of a filtered cube lookup and four atan2 (on
// lavapipe the lookup alone was ~70 % of the irradiance bake); the sums rebuild each term's
// direction with cube_face_axes, exactly as cube_direction does.

#include "common.glsl"
#include "cubemap.glsl"
#include "bake.glsl"

layout(local_size_x = COMPUTE_TILE, local_size_y = COMPUTE_TILE) in;

layout(set = 0, binding = BINDING_BAKE_SOURCE) uniform samplerCube environment;
layout(set = 0, binding = BINDING_BAKE_DESTINATION, rgba32f) uniform writeonly image2DArray table;

void main() {
    uint size = uint(imageSize(table).x);
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= int(size) || id.y >= int(size)) {
        return;
    }
    uint face = uint(id.z);
    vec3 l = cube_direction(face, id.xy, size);
    float lod = log2(float(textureSize(environment, 0).x) / float(size));
    float omega = cube_texel_solid_angle(id.xy, size);
    // A lookup at a texel centre returns exactly that texel.
    vec3 radiance = textureLod(environment, l, lod).rgb;
    imageStore(table, id, vec4(radiance * omega, omega));
}

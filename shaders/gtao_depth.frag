#version 450
// GTAO's depth at half resolution: each texel takes the pre-pass depth of the pixel it stands
// for in gtao.frag (twice its coordinates, not an average), so that GTAO, depth-tested against
// it, shades only texels showing a surface.

#include "gtao.glsl"

void main() {
    ivec2 size = textureSize(depth_map, 0);
    gl_FragDepth = depth_at(min(ao_scale() * ivec2(gl_FragCoord.xy), size - 1));
}

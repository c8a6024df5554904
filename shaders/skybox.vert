#version 450
// Full-screen triangle for the skybox, passing clip-space xy on to the fragment stage.

layout(location = 0) out vec2 out_ndc;

void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    out_ndc = uv * 2.0 - 1.0;
    gl_Position = vec4(out_ndc, 0.0, 1.0);
}

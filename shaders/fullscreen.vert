// One triangle that covers the screen, for full-screen passes; no vertex buffer.
#version 460

layout(location = 0) out vec2 outUv;

void main() {
  vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  outUv = corner;
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}

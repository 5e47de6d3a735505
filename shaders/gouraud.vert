// gouraud: the paper's Phong illumination computed per vertex and interpolated.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "transform.glsl"

layout(location = 0) out vec4 outColor;

void main() {
  EyeVertex v = transformVertex();
  outColor = vec4(phongIlluminationAllLights(v.position, normalize(v.normal)), material.diffuse.a);
}

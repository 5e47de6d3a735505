// phong: the paper's Phong illumination evaluated per fragment.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 inEyePosition;
layout(location = 1) in vec3 inEyeNormal;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 color = phongIlluminationAllLights(inEyePosition, normalize(inEyeNormal));
  outColor = vec4(color, material.diffuse.a);
}

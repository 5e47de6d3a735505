// cel-vertex: the paper's first, rejected attempt. Quantizing per vertex and then
// interpolating smears the bands across each triangle; kept to show why.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "transform.glsl"

layout(location = 0) out vec4 outColor;

void main() {
  EyeVertex v = transformVertex();
  vec4 baseColor;
  float intensity;
  celInputs(v.position, v.normal, baseColor, intensity);
  outColor = vec4(baseColor.rgb * toonify(intensity, frame.shading.x), baseColor.a);
}

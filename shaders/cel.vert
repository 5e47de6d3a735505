// cel, vertex stage: the paper's colour c and raw intensity, interpolated unquantized.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "transform.glsl"

layout(location = 0) out vec4 outBaseColor;
layout(location = 1) out float outIntensity;

void main() {
  EyeVertex v = transformVertex();
  celInputs(v.position, v.normal, outBaseColor, outIntensity);
}

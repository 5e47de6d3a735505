// flat: unlit material diffuse, the baseline every performance ratio divides by.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_BASE_UV  // the vertex stage transforms the base colour texture's coordinates
#include "common.glsl"
#include "alpha_mask.glsl"
#include "normal_depth.glsl"

layout(location = 0) in vec3 inEyePosition;
layout(location = 1) in vec3 inEyeNormal;
layout(location = 2) in vec4 inTexcoord;
layout(location = 3) in vec4 inColor;
layout(location = 4) flat in uint inMaterial;
layout(location = 0) out vec4 outColor;

void main() {
  writeNormalDepth();
  outColor = materials.items[inMaterial].diffuse * inColor * baseColorTexel(inTexcoord);
  // Before the cut-out's discard: a texel's derivatives need the whole quad.
  outColor.rgb += materialEmissive(inMaterial, inTexcoord);
  outColor.a = cutOut(inMaterial, outColor.a);
}

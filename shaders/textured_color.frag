// Writes the interpolated vertex colour times the base colour texture (cel-vertex).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "alpha_mask.glsl"
#include "normal_depth.glsl"

layout(location = 0) in vec4 inColor;
layout(location = 1) in vec4 inTexcoord;
layout(location = LOCATION_FLAT_MATERIAL) flat in uint inMaterial;
layout(location = LOCATION_VERTEX_COLOR) in vec3 inVertexColor;
layout(location = 0) out vec4 outColor;

void main() {
  outColor = inColor * baseColorTexel(inTexcoord);
  if (materialUnlit(inMaterial))
    outColor.rgb = materials.items[inMaterial].diffuse.rgb * inVertexColor *
                   baseColorTexel(inTexcoord).rgb;
  outColor.a = cutOut(inMaterial, outColor.a);
  outColor.rgb += materialEmissive(inMaterial, inTexcoord);
  writeNormalDepth();
}

// Writes the interpolated vertex colour times the base colour texture (cel-vertex).
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_BASE_UV  // the vertex stage transforms the base colour texture's coordinates
#include "common.glsl"
#include "alpha_mask.glsl"
#include "normal_depth.glsl"

layout(location = 0) in vec4 inColor;
layout(location = 1) in vec4 inTexcoord;
layout(location = LOCATION_FLAT_MATERIAL) flat in uint inMaterial;
layout(location = LOCATION_VERTEX_COLOR) in vec3 inVertexColor;
layout(location = 0) out vec4 outColor;

void main() {
  // The texels once, outside the branch below (texcoordsOf() says why).
  const vec4 baseTexel = baseColorTexel(inTexcoord);
  const vec3 emission = materialEmissive(inMaterial, inTexcoord);
  outColor = inColor * baseTexel;
  if (materialUnlit(inMaterial))
    outColor.rgb = materials.items[inMaterial].diffuse.rgb * inVertexColor * baseTexel.rgb;
  outColor.a = cutOut(inMaterial, outColor.a);
  outColor.rgb += emission;
  writeNormalDepth();
}

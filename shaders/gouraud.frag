// gouraud, fragment stage: the interpolated per-vertex lighting; a base colour texture
// multiplies the diffuse part only, as it multiplies the material's diffuse colour.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_BASE_UV  // the vertex stage transforms the base colour texture's coordinates
#include "common.glsl"
#include "alpha_mask.glsl"
#include "normal_depth.glsl"

layout(location = 0) in vec3 inDiffuse;
layout(location = 1) in vec3 inRest;
layout(location = 2) in vec4 inTexcoord;
layout(location = 3) in float inAlpha;
layout(location = LOCATION_FLAT_MATERIAL) flat in uint inMaterial;
layout(location = LOCATION_VERTEX_COLOR) in vec3 inVertexColor;
layout(location = 0) out vec4 outColor;

void main() {
  writeNormalDepth();
  vec4 texel = baseColorTexel(inTexcoord);
  const vec3 lit = materialUnlit(inMaterial)
                       ? materials.items[inMaterial].diffuse.rgb * inVertexColor * texel.rgb
                       : inRest + inDiffuse * texel.rgb;
  outColor = vec4(lit + materialEmissive(inMaterial, inTexcoord), cutOut(inMaterial, inAlpha * texel.a));
}

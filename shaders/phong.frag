// phong: the paper's Phong illumination evaluated per fragment.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_BASE_UV  // the vertex stage transforms the base colour texture's coordinates
#include "common.glsl"
#include "alpha_mask.glsl"
#include "normal_depth.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 inEyePosition;
layout(location = 1) in vec3 inEyeNormal;
layout(location = 2) in vec4 inTexcoord;
layout(location = 3) in vec4 inColor;
layout(location = 4) flat in uint inMaterial;
layout(location = 0) out vec4 outColor;

void main() {
  writeNormalDepth();
  MaterialUniforms material = materials.items[inMaterial];
  vec4 diffuse = material.diffuse * inColor * baseColorTexel(inTexcoord);
  PhongTerms terms = phongTerms(inEyePosition, normalize(inEyeNormal), material);
  const vec3 lit = materialUnlit(inMaterial) ? diffuse.rgb : terms.rest + terms.diffuseLight * diffuse.rgb;
  outColor = vec4(lit + materialEmissive(inMaterial, inTexcoord), cutOut(inMaterial, diffuse.a));
}

// gouraud: the paper's Phong illumination computed per vertex and interpolated.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_VERTEX_STAGE  // before every include: they declare per stage
#define CELVK_BASE_UV       // material_textures.glsl
#include "common.glsl"
#include "lighting.glsl"
#include "transform.glsl"
#include "normal_depth.glsl"

layout(location = 0) out vec3 outDiffuse;  // light diffuse * N.L * material diffuse
layout(location = 1) out vec3 outRest;     // ambient + specular
layout(location = 2) out vec4 outTexcoord;
layout(location = 3) out float outAlpha;
layout(location = LOCATION_FLAT_MATERIAL) flat out uint outMaterial;
layout(location = LOCATION_VERTEX_COLOR) out vec3 outVertexColor;

void main() {
  EyeVertex v = transformVertex();
  writeOutlineVaryings(v.position, v.normal);
  MaterialUniforms material = vertexMaterial();
  vec4 diffuse = vertexDiffuse(material);
  PhongTerms terms = phongTerms(v.position, normalize(v.normal), material);
  outDiffuse = terms.diffuseLight * diffuse.rgb;
  outRest = terms.rest;
  outTexcoord = inTexcoord;
  outAlpha = diffuse.a;
  outMaterial = inMaterial;
  outVertexColor = inColor.rgb;
}

// cel-vertex: the paper's first, rejected attempt. Quantizing per vertex and then
// interpolating smears the bands across each triangle; kept to show why.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_VERTEX_STAGE  // before every include: they declare per stage
#define CELVK_BASE_UV       // material_textures.glsl
#include "common.glsl"
#include "lighting.glsl"
#include "transform.glsl"
#include "normal_depth.glsl"

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outTexcoord;
layout(location = LOCATION_FLAT_MATERIAL) flat out uint outMaterial;
layout(location = LOCATION_VERTEX_COLOR) out vec3 outVertexColor;

void main() {
  EyeVertex v = transformVertex();
  writeOutlineVaryings(v.position, v.normal);
  vec4 diffuse = vertexDiffuse(vertexMaterial());
  vec3 baseColor;
  float intensity;
  celInputs(v.position, v.normal, diffuse.rgb, baseColor, intensity);
  outColor = vec4(baseColor * toonify(intensity, frame.shading.x), diffuse.a);
  outTexcoord = inTexcoord;
  outMaterial = inMaterial;
  outVertexColor = inColor.rgb;
}

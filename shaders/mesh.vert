// Passes eye-space position and normal on for per-fragment shading (phong, flat).
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_VERTEX_STAGE  // before every include: they declare per stage
#define CELVK_BASE_UV       // material_textures.glsl
#include "common.glsl"
#include "transform.glsl"
#include "normal_depth.glsl"

layout(location = 0) out vec3 outEyePosition;
layout(location = 1) out vec3 outEyeNormal;
layout(location = 2) out vec4 outTexcoord;
layout(location = 3) out vec4 outColor;
layout(location = 4) flat out uint outMaterial;

void main() {
  EyeVertex v = transformVertex();
  writeOutlineVaryings(v.position, v.normal);
  outEyePosition = v.position;
  outEyeNormal = v.normal;
  outTexcoord = inTexcoord;
  outColor = inColor;
  outMaterial = inMaterial;
}

// cel, vertex stage: the paper's colour c and raw intensity, interpolated unquantized.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "lighting.glsl"
#include "transform.glsl"
#include "toon_features.glsl"
#define CELVK_VERTEX_STAGE
#include "normal_depth.glsl"

layout(location = 0) out vec4 outBaseColor;
layout(location = 1) out float outIntensity;
layout(location = 2) out vec2 outTexcoord;
// Only the toon highlights (toon.glsl) read it; the paper's cel ignores it.
layout(location = 3) out vec3 outEyePosition;
// TOON_SHADE, TOON_MTOON only: the shade colour lit as c is (toon.glsl's toonColor).
// The shade is one colour per material (flat: exact); the vertex colour multiplies it per
// fragment as it does c.
layout(location = 4) flat out vec3 outShade;
layout(location = 5) flat out uint outMaterial;
layout(location = 6) out vec3 outVertexColor;

void main() {
  EyeVertex v = transformVertex();
  writeOutlineVaryings(v.position, v.normal);
  vec4 diffuse = vertexDiffuse(vertexMaterial());
  vec3 baseColor;
  celInputs(v.position, v.normal, diffuse.rgb, baseColor, outIntensity);
  outBaseColor = vec4(baseColor, diffuse.a);
  outTexcoord = inTexcoord;
  outEyePosition = v.position;
  // Written only for the options that read them: the paper's cel passes nothing more.
  if (toonFeature(TOON_SHADE) || toonFeature(TOON_MTOON)) {
    outShade = lightColorSum() * toonShadeColor(inMaterial);
    outVertexColor = inColor.rgb;
    outMaterial = inMaterial;
  }
}

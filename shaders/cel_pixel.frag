// cel-pixel: the paper's cel shading with intensity = L.N computed per fragment from the
// interpolated eye position and normal (the paper's cel computes it per vertex and
// quantizes per fragment). Band edges then follow the true surface, not the triangles:
// on coarse meshes they are smooth curves instead of the polygonal steps of cel.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_BASE_UV  // the vertex stage transforms the base colour texture's coordinates
#include "common.glsl"
#include "alpha_mask.glsl"
#include "normal_depth.glsl"
#include "lighting.glsl"
#include "toon.glsl"

layout(location = 0) in vec3 inEyePosition;
layout(location = 1) in vec3 inEyeNormal;
layout(location = 2) in vec4 inTexcoord;
layout(location = 3) in vec4 inColor;
layout(location = 4) flat in uint inMaterial;
layout(location = 0) out vec4 outColor;

void main() {
  writeNormalDepth();
  vec4 diffuse = materials.items[inMaterial].diffuse * inColor;
  vec3 baseColor;
  float intensity;
  celInputs(inEyePosition, inEyeNormal, diffuse.rgb, baseColor, intensity);
  intensity = faceShadowed(intensity, inMaterial, inEyePosition, inTexcoord);
  // The texels once, outside the branches below (texcoordsOf() says why).
  const vec4 baseTexel = baseColorTexel(inTexcoord);
  const vec3 emission = materialEmissive(inMaterial, inTexcoord);
  vec4 c = vec4(baseColor, diffuse.a) * baseTexel;
  c.a = cutOut(inMaterial, c.a);
  vec3 highlights = toonHighlights(inEyePosition, inEyeNormal);
  vec3 shade = vec3(0.0);
  if (toonFeature(TOON_SHADE) || toonFeature(TOON_MTOON))
    shade = lightColorSum() * toonShadeColor(inMaterial) * inColor.rgb *
            toonShadeTexel(inMaterial, inTexcoord, baseTexel.rgb);
  float unshadowed = intensity;
#ifdef CELVK_SHADOWS
  // celInputs weighed each light by its visibility; MToon wants the intensity before that.
  float terms[MAX_LIGHTS];
  celLightTerms(inEyePosition, inEyeNormal, terms);
  unshadowed = 0.0;
  for (uint i = 0u; i < LIGHT_SLOTS; ++i) unshadowed += terms[i];
#endif
  outColor = vec4(toonColor(c.rgb, shade, intensity, unshadowed, frame.shading.x, inEyePosition,
                            inEyeNormal, inMaterial, inTexcoord) +
                      highlights + emission,
                  c.a);
  if (materialUnlit(inMaterial))
    outColor.rgb = diffuse.rgb * baseTexel.rgb + emission;
  if (toonDebugView() != 0u)
    outColor = vec4(toonDebugColor(intensity, inEyePosition, inEyeNormal, frame.shading.x), 1.0);
  if (toonDebugView() == TOON_DEBUG_FACE_SHADOW)
    outColor = vec4(faceShadowDebugColor(inMaterial, inEyePosition, inTexcoord), 1.0);
}

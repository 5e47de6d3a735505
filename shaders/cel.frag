// cel, fragment stage: the paper's toonify() on the interpolated intensity.
// Final colour is (r, g, b) * intensity_discrete in that order (the paper's formula lists
// red, blue, green: a typo), alpha untouched. A base colour texture multiplies c.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_BASE_UV  // the vertex stage transforms the base colour texture's coordinates
#include "common.glsl"
#include "alpha_mask.glsl"
#include "normal_depth.glsl"
#include "lighting.glsl"
#include "toon.glsl"

layout(location = 0) in vec4 inBaseColor;
layout(location = 1) in vec4 inIntensity;  // x: intensity; yzw: vertex colour (cel.vert)
layout(location = 2) in vec4 inTexcoord;
layout(location = 3) in vec4 inEyePosition;  // xyz: for the toon options; w: material
#ifdef CELVK_SHADOWS
layout(location = 4) in vec4 inLightTerms[2];  // cel.vert's CELVK_SHADOW_TERMS build
#endif
layout(location = 0) out vec4 outColor;

void main() {
  writeNormalDepth();
  // The texels once, outside the branches below (texcoordsOf() says why).
  const vec4 baseTexel = baseColorTexel(inTexcoord);
  vec4 c = inBaseColor * baseTexel;
  float intensity = inIntensity.x;
  vec3 eyePosition = inEyePosition.xyz;
  // The material index interpolates to itself (all three vertices carry the same) but for
  // rounding: round() makes it whole again.
  uint material = uint(round(inEyePosition.w));
#ifdef CELVK_SHADOWS
  // Per fragment, so the shadow's edge is as sharp as the map, not the triangles.
  float terms[MAX_LIGHTS] = float[MAX_LIGHTS](inLightTerms[0].x, inLightTerms[0].y,
                                              inLightTerms[0].z, inLightTerms[0].w,
                                              inLightTerms[1].x, inLightTerms[1].y,
                                              inLightTerms[1].z, inLightTerms[1].w);
  intensity = celShadowedIntensity(terms, eyePosition);
#endif
  // A face shadow's verdict is per fragment: its edge follows the map, not the triangles.
  intensity = faceShadowed(intensity, material, eyePosition, inTexcoord);
  // The highlights need a per-fragment normal: the one the vertex stage passes for the
  // outline (normal_depth.glsl); without TOON_SPECULAR or TOON_RIM they are not compiled.
  vec3 highlights = toonHighlights(eyePosition, inOutlineNormal);
  c.a = cutOut(material, c.a);
  vec3 shade = vec3(0.0);
  if (toonFeature(TOON_SHADE) || toonFeature(TOON_MTOON))
    shade = lightColorSum() * toonShadeColor(material) * inIntensity.yzw *
            toonShadeTexel(material, inTexcoord, baseTexel.rgb);
  const vec3 emission = materialEmissive(material, inTexcoord);
  // inIntensity.x is the vertex stage's intensity, without shadows in either build.
  outColor = vec4(toonColor(c.rgb, shade, intensity, inIntensity.x, frame.shading.x, eyePosition,
                            inOutlineNormal, material, inTexcoord) +
                      highlights + emission,
                  c.a);
  if (materialUnlit(material))
    outColor.rgb =
        materials.items[material].diffuse.rgb * inIntensity.yzw * baseTexel.rgb + emission;
  if (toonDebugView() != 0u)
    outColor =
        vec4(toonDebugColor(intensity, eyePosition, inOutlineNormal, frame.shading.x), 1.0);
  if (toonDebugView() == TOON_DEBUG_FACE_SHADOW)
    outColor = vec4(faceShadowDebugColor(material, eyePosition, inTexcoord), 1.0);
}

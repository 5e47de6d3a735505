// cel, fragment stage: the paper's toonify() on the interpolated intensity.
// Final colour is (r, g, b) * intensity_discrete in that order (the paper's formula lists
// red, blue, green: a typo), alpha untouched. A base colour texture multiplies c.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "normal_depth.glsl"
#include "lighting.glsl"
#include "toon.glsl"

layout(location = 0) in vec4 inBaseColor;
layout(location = 1) in float inIntensity;
layout(location = 2) in vec2 inTexcoord;
layout(location = 3) in vec3 inEyePosition;  // for the toon highlights only
layout(location = 4) flat in vec3 inShade;   // TOON_SHADE, TOON_MTOON only
layout(location = 5) flat in uint inMaterial;
layout(location = 6) in vec3 inVertexColor;  // TOON_SHADE, TOON_MTOON only
layout(location = 0) out vec4 outColor;

void main() {
  writeNormalDepth();
  vec4 c = inBaseColor * texture(baseColorTexture, inTexcoord);
  // The highlights need a per-fragment normal: the one the vertex stage passes for the
  // outline (normal_depth.glsl); without TOON_SPECULAR or TOON_RIM they are not compiled.
  vec3 highlights = toonHighlights(inEyePosition, inOutlineNormal);
  vec3 shade = inShade * inVertexColor * texture(baseColorTexture, inTexcoord).rgb;
  outColor = vec4(toonColor(c.rgb, shade, inIntensity, frame.shading.x, inEyePosition,
                            inOutlineNormal, inMaterial) +
                      highlights,
                  c.a);
  if (toonDebugView() != 0u)
    outColor = vec4(toonDebugColor(inIntensity, inEyePosition, inOutlineNormal, frame.shading.x),
                    1.0);
}

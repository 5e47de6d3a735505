// The shadow pass: positions into one shadow map layer, depth only (no fragment stage).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/interface.h"

layout(location = LOCATION_POSITION) in vec3 inPosition;

layout(push_constant) uniform ShadowBlock {
  ShadowConstants shadowDraw;
};

#ifdef CELVK_SHADOW_CUT_OUT
// The build for objects with alphaMode MASK materials: what shadow_cut_out.frag needs to
// cut the shadow where the surface is cut out.
layout(location = LOCATION_TEXCOORD) in vec4 inTexcoord;
layout(location = LOCATION_COLOR) in vec4 inColor;
layout(location = LOCATION_MATERIAL) in uint inMaterial;
layout(location = 0) out vec4 outTexcoord;
layout(location = 1) out float outAlpha;  // COLOR_0's alpha
layout(location = 2) flat out uint outMaterial;
#endif

void main() {
  gl_Position = shadowDraw.clipFromObject * vec4(inPosition, 1.0);
#ifdef CELVK_SHADOW_CUT_OUT
  outTexcoord = inTexcoord;
  outAlpha = inColor.a;
  outMaterial = inMaterial;
#endif
}

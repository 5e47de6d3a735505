// celvk-demo's tuning overlay: Dear ImGui's vertices, from window pixels to clip space.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/interface.h"

layout(location = LOCATION_OVERLAY_POSITION) in vec2 inPosition;
layout(location = LOCATION_OVERLAY_TEXCOORD) in vec2 inTexcoord;
layout(location = LOCATION_OVERLAY_COLOR) in vec4 inColor;
layout(push_constant) uniform OverlayBlock {
  OverlayConstants overlay;
};

layout(location = 0) out vec2 outTexcoord;
layout(location = 1) out vec4 outColor;

void main() {
  outTexcoord = inTexcoord;
  outColor = inColor;
  gl_Position = vec4(inPosition * overlay.transform.xy + overlay.transform.zw, 0.0, 1.0);
}

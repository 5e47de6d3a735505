// The shadow pass: positions into one shadow map layer, depth only (no fragment stage).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/interface.h"

layout(location = LOCATION_POSITION) in vec3 inPosition;

layout(push_constant) uniform ShadowBlock {
  ShadowConstants shadowDraw;
};

void main() { gl_Position = shadowDraw.clipFromObject * vec4(inPosition, 1.0); }

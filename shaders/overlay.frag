// celvk-demo's tuning overlay: ImGui's vertex colour times the font atlas (white where a
// shape is not text). The colours are written as they are into the UNORM target, as the
// scene's are: ImGui's style colours are meant for such a target.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/interface.h"

layout(set = 0, binding = BINDING_OVERLAY_FONT) uniform sampler2D fontAtlas;

layout(location = 0) in vec2 inTexcoord;
layout(location = 1) in vec4 inColor;
layout(location = 0) out vec4 outColor;

void main() {
  // The coordinates are a varying, so the implicit derivatives are sound (see
  // material_textures.glsl on values read from buffers).
  outColor = inColor * texture(fontAtlas, inTexcoord);
}

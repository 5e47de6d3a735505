// The inverted-hull outline's colour: one flat colour per draw (hull_outline.vert), cut out
// where an alphaMode MASK surface is (the material's, texture's and COLOR_0's alpha below
// its cutoff), so a cut-out's outline follows its cut.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/interface.h"

layout(std140, set = SET_MATERIAL, binding = BINDING_MATERIALS) uniform MaterialsBlock {
  MaterialsUniforms materials;
};
layout(set = SET_MATERIAL, binding = BINDING_BASE_COLOR_TEXTURE) uniform sampler2D baseColorTexture;
#include "alpha_mask.glsl"

layout(location = 0) flat in vec4 inColor;
layout(location = 1) in vec2 inTexcoord;
layout(location = 2) in float inAlpha;
layout(location = 3) flat in uint inMaterial;
layout(location = 0) out vec4 outColor;

void main() {
  cutOut(inMaterial, materials.items[inMaterial].diffuse.a * inAlpha *
                         texture(baseColorTexture, inTexcoord).a);
  outColor = inColor;
}

// The inverted-hull outline's colour: one flat colour per draw (hull_outline.vert), cut out
// where an alphaMode MASK surface is (the material's, texture's and COLOR_0's alpha below
// its cutoff), so a cut-out's outline follows its cut.
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_OWN_PUSH_CONSTANTS
#include "common.glsl"
#include "alpha_mask.glsl"

layout(location = 0) flat in vec4 inColor;
layout(location = 1) in vec4 inTexcoord;
layout(location = 2) in float inAlpha;
layout(location = 3) flat in uint inMaterial;
layout(location = 0) out vec4 outColor;

void main() {
  cutOut(inMaterial, materials.items[inMaterial].diffuse.a * inAlpha *
                         baseColorTexel(inTexcoord).a);
  outColor = inColor;
}

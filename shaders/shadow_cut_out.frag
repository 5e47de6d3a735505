// The shadow pass for objects with alphaMode MASK or BLEND materials (shadow.vert's .cut-out
// build): depth only, but no depth where the surface is cut out, so a cut-out casts the
// shadow of what is drawn of it; a BLEND surface casts where it is at least half opaque (a
// map holds no partial shadow). Other materials of the same object pass (cutOut keeps them).
#version 460
#extension GL_GOOGLE_include_directive : require
#define CELVK_OWN_PUSH_CONSTANTS
#include "common.glsl"
#include "alpha_mask.glsl"

layout(location = 0) in vec4 inTexcoord;
layout(location = 1) in float inAlpha;
layout(location = 2) flat in uint inMaterial;

void main() {
  const float alpha = materials.items[inMaterial].diffuse.a * inAlpha * baseColorTexel(inTexcoord).a;
  const bool blend = (uint(materials.items[inMaterial].params.y) & MATERIAL_FLAG_BLEND) != 0u;
  if (blend && alpha < 0.5) discard;
  cutOut(inMaterial, alpha);
}

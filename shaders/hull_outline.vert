// The inverted-hull outline (Raskar and Cohen, 1999): every object drawn once more, its
// vertices pushed out along the smoothed normals, front faces culled, so only the far side
// of the swollen copy shows, as a rim around the object wherever the depth test lets it.
// Width in world units: the eye-space position moves along the normal. Width in pixels:
// the clip-space position moves along the normal's screen direction by width * w / viewport,
// so the rim is the same number of pixels wide at any distance.
#version 460
#extension GL_GOOGLE_include_directive : require
// MToon materials carry their own outline (ToonMaterialUniforms::mtoonOutline) and its
// width texture (MATERIAL_TEXTURE_OUTLINE_WIDTH).
#define CELVK_OWN_PUSH_CONSTANTS
#define CELVK_VERTEX_STAGE
#include "common.glsl"

layout(push_constant) uniform HullBlock {
  DrawConstants draw;             // pushed by GpuScene::draw for each object
  HullOutlineConstants outline;  // at HULL_OUTLINE_CONSTANTS_OFFSET
};

layout(location = LOCATION_POSITION) in vec3 inPosition;
layout(location = LOCATION_SMOOTH_NORMAL) in vec3 inSmoothNormal;
layout(location = LOCATION_MATERIAL) in uint inMaterial;
layout(location = LOCATION_TEXCOORD) in vec4 inTexcoord;
layout(location = LOCATION_COLOR) in vec4 inColor;
layout(location = 0) flat out vec4 outColor;
// For alphaMode MASK (hull_outline.frag): where the surface is cut out, so is its hull.
layout(location = 1) out vec4 outTexcoord;
layout(location = 2) out float outAlpha;  // COLOR_0's alpha
layout(location = 3) flat out uint outMaterial;

// The outline's world width, pixel step and colour: the scene's (the push constants), or
// an MToon material's own where the HULL_USE_MTOON_* bits allow: MTOON_OUTLINE_WORLD in
// world units, MTOON_OUTLINE_SCREEN a fraction of the target's height (2 * f * height /
// width in the pixel step's units), MTOON_OUTLINE_NONE no outline (zero width: the hull
// stays behind the surface); the width times the outline width texture's green. Selects on
// the material's values, no branch.
vec2 outlineWidths(out vec4 color) {
  uint bits = floatBitsToUint(outline.params.w);
  uint use = bits >> 24;
  ToonMaterialUniforms toon = toonMaterials.items[inMaterial];
  bool own = toon.mtoon.x != 0.0;
  float mode = toon.mtoonOutline.y;
  float width = toon.mtoonOutline.z * materialTexel(MATERIAL_TEXTURE_OUTLINE_WIDTH, inTexcoord).g;
  vec2 mtoon = vec2(mode == float(MTOON_OUTLINE_WORLD) ? width : 0.0,
                    mode == float(MTOON_OUTLINE_SCREEN) ? 2.0 * width / outline.params.z : 0.0);
  bool ownColor = own && (use & HULL_USE_MTOON_COLOR) != 0u;
  color = vec4(unpackUnorm4x8(ownColor ? floatBitsToUint(toon.mtoonOutline.w) : bits).rgb, 1.0);
  return own && (use & HULL_USE_MTOON_WIDTH) != 0u ? mtoon : outline.params.xy;
}

void main() {
  vec4 color;
  vec2 widths = outlineWidths(color);
  vec3 eyeNormal = normalize(mat3(draw.normalMatrix) * inSmoothNormal);
  vec4 eyePosition = frame.view * draw.model * vec4(inPosition, 1.0);
  eyePosition.xyz += eyeNormal * widths.x;  // world units (the view is rigid)
  vec4 clip = frame.projection * eyePosition;

  // The screen direction in which a step along the normal moves the vertex: the
  // derivative of clip.xy / clip.w, scaled to square pixels by the aspect ratio.
  vec4 clipNormal = frame.projection * vec4(eyeNormal, 0.0);
  vec2 ndcStep = clipNormal.xy - clip.xy / clip.w * clipNormal.w;
  vec2 pixelStep = ndcStep * vec2(outline.params.z, 1.0);
  float stepLength = length(pixelStep);
  // A normal straight at the eye has no screen direction: such a vertex is inside the
  // silhouette, where the hull is hidden anyway.
  vec2 direction = stepLength > 1e-12 ? pixelStep / stepLength : vec2(0.0);
  clip.xy += direction * vec2(1.0, outline.params.z) * widths.y * clip.w;

  gl_Position = clip;
  outColor = color;
  outTexcoord = inTexcoord;
  outAlpha = inColor.a;
  outMaterial = inMaterial;
}

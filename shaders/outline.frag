// The outline pass: edges from the scene pass's eye normal and depth (the G-buffer edge
// lines of Saito and Takahashi, 1990), drawn over the shaded colour by blending, or alone
// as a mask (the debug view).
// One 3x3 neighbourhood, sampled `spacing` pixels apart, serves both tests (9 fetches a
// pixel: the pass's cost is its texel fetches on lavapipe):
// - silhouettes: an axis neighbour farther by more than the depth threshold, or
//   background; lines straddle the silhouette (width / 2 pixels on each side), except at
//   width 1, where they lie on the near object only;
// - creases: the Sobel operator on the normals.
// The depth threshold is relative to depth and grows on surfaces seen nearly edge-on
// (grazing-angle correction), where neighbouring depths differ a lot without any edge.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/interface.h"

layout(set = 0, binding = 0) uniform sampler2D normalDepthImage;
layout(push_constant) uniform OutlineBlock {
  OutlineConstants outline;
};

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

// Branch-free on purpose: llvmpipe shades 8 to 16 pixels at once, and divergent early
// exits measured slower than doing the same work for every pixel.
float edgeAt(ivec2 pixel) {
  float width = outline.params.x;
  bool oneSided = width < 2.0;
  int spacing = oneSided ? 1 : int(width * 0.5);
  ivec2 last = textureSize(normalDepthImage, 0) - 1;
  vec4 n[9];
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x)
      n[(y + 1) * 3 + (x + 1)] =
          texelFetch(normalDepthImage, clamp(pixel + ivec2(x, y) * spacing, ivec2(0), last), 0);
  vec4 center = n[4];
  bool surface = center.w > 0.0;

  float viewFacing = max(abs(center.z), 0.02);  // N.V, with V along eye space -z
  float tangent = sqrt(max(1.0 - viewFacing * viewFacing, 0.0)) / viewFacing;
  float threshold = outline.params.y * center.w * (1.0 + outline.params.w * tangent);
  bool nearSide = false;    // a neighbour is background or farther: this is the near object
  bool farSide = false;     // a neighbour is nearer (or, on the background, any surface)
  // The four axis neighbours only: diagonal ones would reach farther than `width` across
  // lines running at 45 degrees. The ring stays closed: every pixel beside the background
  // has an axis neighbour there.
  for (int i = 1; i < 9; i += 2) {
    float difference = n[i].w - center.w;
    nearSide = nearSide || n[i].w <= 0.0 || difference > threshold;
    // On the background (depth 0) every surface neighbour is nearer; the difference
    // would say farther.
    farSide = farSide || (n[i].w > 0.0 && (!surface || -difference > threshold));
  }
  bool silhouette = surface ? (nearSide || (!oneSided && farSide)) : (!oneSided && farSide);

  // Background neighbours have no normal: use the centre's (silhouettes are done above).
  vec3 m[9];
  for (int i = 0; i < 9; ++i) m[i] = n[i].w > 0.0 ? n[i].xyz : center.xyz;
  vec3 gx = (m[2] + 2.0 * m[5] + m[8]) - (m[0] + 2.0 * m[3] + m[6]);
  vec3 gy = (m[6] + 2.0 * m[7] + m[8]) - (m[0] + 2.0 * m[1] + m[2]);
  bool crease = surface && dot(gx, gx) + dot(gy, gy) > outline.params.z * outline.params.z;
  return silhouette || crease ? 1.0 : 0.0;
}

void main() {
  float edge = edgeAt(ivec2(gl_FragCoord.xy));
  if (outline.mode.x == OUTLINE_MODE_MASK)
    outColor = vec4(vec3(edge), 1.0);
  else
    outColor = vec4(outline.color.rgb, edge);  // blended over the shaded colour
}

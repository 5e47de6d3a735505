// The outline pass: edges from the scene pass's eye normal and depth (the G-buffer edge
// lines of Saito and Takahashi, 1990), drawn over the shaded colour by blending, or alone
// as a mask (the debug view).
// Silhouettes (depth edges) are one-sided: a pixel is outlined when a neighbour `width`
// pixels away is farther by more than the threshold (or is background), so lines lie on the
// near object, exactly `width` pixels thick, and no line is drawn on the background.
// Creases (normal edges) use the Sobel operator on the normals, sampled `width / 2` pixels
// apart. Depth thresholds are relative to depth and grow on surfaces seen nearly edge-on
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

vec4 fetch(ivec2 pixel) {
  ivec2 size = textureSize(normalDepthImage, 0);
  return texelFetch(normalDepthImage, clamp(pixel, ivec2(0), size - 1), 0);
}

float silhouette(ivec2 pixel, vec4 center) {
  float width = outline.params.x;
  float viewFacing = max(abs(center.z), 0.02);  // N.V, with V along eye space -z
  float tangent = sqrt(max(1.0 - viewFacing * viewFacing, 0.0)) / viewFacing;
  float threshold = outline.params.y * center.w * (1.0 + outline.params.w * tangent);
  // Eight directions; diagonals shortened so no outlined pixel is farther than `width`.
  const vec2 directions[8] = vec2[](vec2(1, 0), vec2(-1, 0), vec2(0, 1), vec2(0, -1),
                                    vec2(0.7071, 0.7071), vec2(-0.7071, 0.7071),
                                    vec2(0.7071, -0.7071), vec2(-0.7071, -0.7071));
  for (int i = 0; i < 8; ++i) {
    float neighbour = fetch(pixel + ivec2(round(directions[i] * width))).w;
    if (neighbour <= 0.0 || neighbour - center.w > threshold) return 1.0;
  }
  return 0.0;
}

float crease(ivec2 pixel) {
  int step = max(int(outline.params.x * 0.5), 1);
  vec3 n[9];
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) {
      vec4 sampled = fetch(pixel + ivec2(x, y) * step);
      // Background has no normal: silhouettes are the depth test's job.
      n[(y + 1) * 3 + (x + 1)] = sampled.w > 0.0 ? sampled.xyz : fetch(pixel).xyz;
    }
  vec3 gx = (n[2] + 2.0 * n[5] + n[8]) - (n[0] + 2.0 * n[3] + n[6]);
  vec3 gy = (n[6] + 2.0 * n[7] + n[8]) - (n[0] + 2.0 * n[1] + n[2]);
  float magnitude = sqrt(dot(gx, gx) + dot(gy, gy));
  return magnitude > outline.params.z ? 1.0 : 0.0;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 center = fetch(pixel);
  float edge = 0.0;
  if (center.w > 0.0) edge = max(silhouette(pixel, center), crease(pixel));
  if (outline.mode.x == OUTLINE_MODE_MASK)
    outColor = vec4(vec3(edge), 1.0);
  else
    outColor = vec4(outline.color.rgb, edge);  // blended over the shaded colour
}

// Shadow map lookups for the pipelines built with shadows (their CELVK_SHADOWS builds; the
// others compile lightVisibility() to 1). Maps are drawn by the shadow pass
// (render/shadow_pass.h): one layer per directional or spot light, a cube of six layers per
// point light (and per spot light too wide for one map), in one 2D array of depth.
// Included by lighting.glsl after the Light helpers.
#ifndef CELVK_SHADOWS_GLSL
#define CELVK_SHADOWS_GLSL

#ifdef CELVK_SHADOWS

layout(std140, set = SET_FRAME, binding = BINDING_SHADOWS) uniform ShadowBlock {
  ShadowUniforms shadowing;
};
// Read with texelFetch and compared here, not through a comparison sampler: the vertex
// stages of gouraud and cel-vertex look up too, where a shadow sampler needs explicit
// gradients, and the PCF kernel is then exactly the texels it names.
layout(set = SET_SHADOW, binding = BINDING_SHADOW_MAP) uniform sampler2DArray shadowMap;

// The PCF radius (0: one tap), read at an index that is always 0 but not a compile-time
// constant, for the reason lightCount() gives: a loop bound lavapipe would inline.
int shadowPcfRadius() { return int(lighting.count[lighting.count.w + 1u]); }

// A cube's face for the world-space direction `d` from the light (the major axis), and its
// normalized device coordinates there: xy as the face's 90-degree perspective map gives
// them, z the Vulkan depth f (m - n) / ((f - n) m) for the distance m along the axis. The
// faces look along the world axes with the up vectors scene/shadow_projection.cpp's
// cubeFaceAxes gives; their right and up axes are written out here (+X: right +z, up +y;
// +Y: right +x, up +z; +Z: right -x, up +y; each negative face mirrors right), so the
// choice costs selects, not a matrix per face.
vec3 shadowCubeCoordinates(vec3 d, float near, float far, out uint face) {
  vec3 a = abs(d);
  bool xMajor = a.x >= a.y && a.x >= a.z;
  bool yMajor = !xMajor && a.y >= a.z;
  float m = max(xMajor ? a.x : (yMajor ? a.y : a.z), 1e-20);
  vec2 xy = xMajor ? vec2(sign(d.x) * d.z, d.y)
                   : (yMajor ? vec2(sign(d.y) * d.x, d.z) : vec2(-sign(d.z) * d.x, d.y));
  uint x = d.x > 0.0 ? SHADOW_FACE_POSITIVE_X : SHADOW_FACE_NEGATIVE_X;
  uint y = d.y > 0.0 ? SHADOW_FACE_POSITIVE_Y : SHADOW_FACE_NEGATIVE_Y;
  uint z = d.z > 0.0 ? SHADOW_FACE_POSITIVE_Z : SHADOW_FACE_NEGATIVE_Z;
  face = xMajor ? x : (yMajor ? y : z);
  return vec3(xy / m, far * (m - near) / ((far - near) * m));
}

// How much of light `index` reaches the eye-space point: 1 lit, 0 in shadow, between at a
// PCF kernel's edge; 1 for a light without a map and outside its map. The point is first
// moved towards the light by the constant bias (Light::shadow.z texels' worth, which grows
// with the distance for perspective maps); the slope-scaled part was added when the map
// was drawn. Both map kinds are computed and selected, never branched on a UBO value.
float shadowVisibility(uint index, vec3 eyePosition, vec3 toLight) {
  Light light = lighting.lights[index];
  vec3 fromLight = eyePosition - light.eyePosition.xyz;
  float offset = light.shadow.z * mix(1.0, length(fromLight), light.shadow.w);
  vec3 biased = eyePosition + toLight * offset;

  vec4 clip = shadowing.lights[index] * vec4(biased, 1.0);
  vec3 single = clip.xyz / max(clip.w, 1e-20);
  vec3 d = mat3(shadowing.worldFromEye) * (biased - light.eyePosition.xyz);
  uint face;
  vec3 cube = shadowCubeCoordinates(d, light.shadowDepthRange.x, light.shadowDepthRange.y, face);
  bool isCube = light.shadow.y > 1.5;
  vec3 ndc = isCube ? cube : single;
  int layer = int(light.shadow.x + 0.5) + (isCube ? int(face) : 0);

  ivec2 size = textureSize(shadowMap, 0).xy;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  ivec2 texel = ivec2(floor(uv * vec2(size)));
  int radius = shadowPcfRadius();
  float lit = 0.0;
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      ivec2 tap = clamp(texel + ivec2(dx, dy), ivec2(0), size - 1);
      lit += ndc.z <= texelFetch(shadowMap, ivec3(tap, layer), 0).r ? 1.0 : 0.0;
    }
  float side = float(2 * radius + 1);
  bool inside = all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0))) &&
                ndc.z <= 1.0 && (isCube || clip.w > 0.0);
  return light.shadow.y > 0.5 && inside ? lit / (side * side) : 1.0;
}

#endif

// The visibility of light `index` at an eye-space point: 1 without CELVK_SHADOWS, as a
// macro, so the pipelines without shadows get exactly the SPIR-V they had before shadows.
#ifdef CELVK_SHADOWS
float lightVisibility(uint index, vec3 eyePosition, vec3 toLight) {
  return shadowVisibility(index, eyePosition, toLight);
}
#else
#define lightVisibility(index, eyePosition, toLight) 1.0
#endif

#endif

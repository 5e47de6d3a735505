// What the scene pass gives the outline pass: eye-space normal and linear depth per pixel.
// Every vertex shader writes the varyings; the fragment shaders write the second target
// only in their CELVK_WRITE_NORMAL_DEPTH build, used when the outline is on.
#ifndef CELVK_NORMAL_DEPTH_GLSL
#define CELVK_NORMAL_DEPTH_GLSL

#define LOCATION_OUTLINE_NORMAL 8
#define LOCATION_OUTLINE_DEPTH 9

#ifdef CELVK_VERTEX_STAGE
layout(location = LOCATION_OUTLINE_NORMAL) out vec3 outOutlineNormal;
layout(location = LOCATION_OUTLINE_DEPTH) out float outOutlineDepth;
void writeOutlineVaryings(vec3 eyePosition, vec3 eyeNormal) {
  outOutlineNormal = eyeNormal;
  outOutlineDepth = -eyePosition.z;  // distance in front of the eye, world units
}
#else
layout(location = LOCATION_OUTLINE_NORMAL) in vec3 inOutlineNormal;
layout(location = LOCATION_OUTLINE_DEPTH) in float inOutlineDepth;
#ifdef CELVK_WRITE_NORMAL_DEPTH
layout(location = 1) out vec4 outNormalDepth;
// Normals face the viewer (back faces of double-sided materials flip), depth > 0; the
// target clears to depth 0, which the edge detector reads as "no surface".
void writeNormalDepth() {
  vec3 normal = normalize(inOutlineNormal);
  if (!gl_FrontFacing) normal = -normal;
  outNormalDepth = vec4(normal, inOutlineDepth);
}
#else
void writeNormalDepth() {}
#endif
#endif

#endif

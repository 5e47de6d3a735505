// Object -> eye -> clip for one vertex: the first step of every vertex shader.
#ifndef CELVK_TRANSFORM_GLSL
#define CELVK_TRANSFORM_GLSL

layout(location = LOCATION_POSITION) in vec3 inPosition;
layout(location = LOCATION_NORMAL) in vec3 inNormal;

struct EyeVertex {
  vec3 position;  // eye space
  vec3 normal;    // eye space, not normalized (interpolation denormalizes it anyway)
};

EyeVertex transformVertex() {
  vec4 eyePosition = frame.view * draw.model * vec4(inPosition, 1.0);
  gl_Position = frame.projection * eyePosition;
  return EyeVertex(eyePosition.xyz, mat3(draw.normalMatrix) * inNormal);
}

#endif

// Object -> eye -> clip for one vertex, and the vertex's material: the first step of every
// vertex shader.
#ifndef CELVK_TRANSFORM_GLSL
#define CELVK_TRANSFORM_GLSL

layout(location = LOCATION_POSITION) in vec3 inPosition;
layout(location = LOCATION_NORMAL) in vec3 inNormal;
layout(location = LOCATION_TEXCOORD) in vec4 inTexcoord;
layout(location = LOCATION_COLOR) in vec4 inColor;
layout(location = LOCATION_MATERIAL) in uint inMaterial;

struct EyeVertex {
  vec3 position;  // eye space
  vec3 normal;    // eye space, not normalized (interpolation denormalizes it anyway)
};

EyeVertex transformVertex() {
  vec4 eyePosition = frame.view * draw.model * vec4(inPosition, 1.0);
  gl_Position = frame.projection * eyePosition;
#ifdef CELVK_BASE_UV
  outBaseUv = stillBaseUv(inTexcoord);
#endif
  return EyeVertex(eyePosition.xyz, mat3(draw.normalMatrix) * inNormal);
}

MaterialUniforms vertexMaterial() { return materials.items[inMaterial]; }

// The material's diffuse colour times the vertex colour (glTF COLOR_0); alpha in .a.
vec4 vertexDiffuse(MaterialUniforms material) { return material.diffuse * inColor; }

#endif

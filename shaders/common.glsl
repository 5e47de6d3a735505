// Resource declarations shared by every celvk shader; the structs and binding numbers
// come from shared/interface.h, the same header the C++ side compiles.
#ifndef CELVK_COMMON_GLSL
#define CELVK_COMMON_GLSL

#include "shared/interface.h"

layout(std140, set = SET_FRAME, binding = BINDING_FRAME_UNIFORMS) uniform FrameBlock {
  FrameUniforms frame;
};

layout(std140, set = SET_FRAME, binding = BINDING_LIGHTS) uniform LightsBlock {
  LightsUniforms lighting;
};

layout(std140, set = SET_MATERIAL, binding = BINDING_MATERIALS) uniform MaterialsBlock {
  MaterialsUniforms materials;
};

// Per-material toon data (TOON_SHADE, TOON_MTOON pipelines only; see interface.h).
layout(std140, set = SET_MATERIAL, binding = BINDING_TOON_MATERIALS) uniform ToonMaterialsBlock {
  ToonMaterialsUniforms toonMaterials;
};

#include "material_textures.glsl"

// The material index passed flat from the vertex stage by the shaders whose fragment stage
// otherwise reads no material (gouraud, cel-vertex).
#define LOCATION_FLAT_MATERIAL 7
// COLOR_0, passed by the same shaders for unlit materials (materialUnlit()).
#define LOCATION_VERTEX_COLOR 6

// KHR_materials_unlit: the pipelines draw the base colour (material x COLOR_0 x texture)
// as it is, without light, bands or highlights.
bool materialUnlit(uint material) {
  return (uint(materials.items[material].params.y) & MATERIAL_FLAG_UNLIT) != 0u;
}

layout(constant_id = SPEC_TEXTURE_SAMPLES) const uint TEXTURE_SAMPLES = 0u;

// Material::emissive, packed into the fourth components (interface.h), times the emissive
// texture in the pipelines built for a scene that has one (TEXTURE_SAMPLE_EMISSIVE: the
// sample costs about 9 % of a scene pass on lavapipe, docs/performance.md).
vec3 materialEmissive(uint material, vec4 texcoords) {
  const MaterialUniforms m = materials.items[material];
  const vec3 emissive = vec3(m.ambient.a, m.specular.a, m.params.w);
  if ((TEXTURE_SAMPLES & TEXTURE_SAMPLE_EMISSIVE) == 0u) return emissive;
  return emissive * materialTexel(MATERIAL_TEXTURE_EMISSIVE, texcoords).rgb;
}

// The shaders with push constants of their own (the hull, the shadow pass) define this.
#ifndef CELVK_OWN_PUSH_CONSTANTS
layout(push_constant) uniform DrawBlock {
  DrawConstants draw;
};
#endif

#endif

// A material's textures (BINDING_MATERIAL_TEXTURES) as its set reads them (TextureSetUniforms):
// each slot through its own texture coordinate set and KHR_texture_transform, the slots that
// MToon's UV animation moves animated first (VRMC_materials_mtoon-1.0: the animation, then
// the transform). A slot the material has no texture for reads white. After the frame and
// toon material blocks (common.glsl): the animation runs on frame.clock.
//
// The animation is MToon's, so only the pipelines built with TOON_MTOON compile it, as they
// alone compile MToon's other parts. That also keeps the other pipelines' shaders small:
// llvmpipe specializes a fragment shader for the state of every sampler it reads (up to the
// highest slot used), and with the mask slot sampled in every pipeline celvk-soak held
// 1.8 GiB instead of 0.22 and kept recompiling (its resident memory grew by 430 MiB).
#ifndef CELVK_MATERIAL_TEXTURES_GLSL
#define CELVK_MATERIAL_TEXTURES_GLSL

#include "toon_features.glsl"

layout(set = SET_MATERIAL, binding = BINDING_MATERIAL_TEXTURES) uniform sampler2D
    materialTextures[MATERIAL_TEXTURE_COUNT];
layout(std140, set = SET_MATERIAL, binding = BINDING_TEXTURE_SET) uniform TextureSetBlock {
  TextureSetUniforms textureSet;
};

// The vertex's coordinates `slot` reads: texcoords.xy is Vertex::texcoord, .zw ::texcoord1.
vec2 slotCoordinates(uint slot, vec4 texcoords) {
  return textureSet.slots[slot].u.w != 0.0 ? texcoords.zw : texcoords.xy;
}

// KHR_texture_transform of `slot`: its matrix's two rows on (uv, 1).
vec2 slotTransform(uint slot, vec2 uv) {
  const TextureSlotUniforms s = textureSet.slots[slot];
  return vec2(dot(s.u.xyz, vec3(uv, 1.0)), dot(s.v.xyz, vec3(uv, 1.0)));
}

bool slotAnimated(uint slot) {
  return textureSet.slots[slot].v.w != 0.0;
}

// MToon's UV animation of `uv` at the scene's clock: a turn about (0.5, 0.5), counter-clockwise
// in u-right, v-down space as KHR_texture_transform turns, then the scroll; both times the
// mask texture's blue, which is itself neither animated nor scaled. `lod0`: the vertex stage,
// which has no derivatives.
vec2 uvAnimation(vec2 uv, vec4 texcoords, bool lod0) {
  const uint mask = MATERIAL_TEXTURE_UV_ANIMATION_MASK;
  const vec2 maskUv = slotTransform(mask, slotCoordinates(mask, texcoords));
  const float strength = lod0 ? textureLod(materialTextures[mask], maskUv, 0.0).b
                              : texture(materialTextures[mask], maskUv).b;
  const float t = frame.clock.x * strength;
  const float turn = textureSet.uvAnimation.z * t;
  const float c = cos(turn), s = sin(turn);
  const vec2 d = uv - 0.5;
  return vec2(c * d.x + s * d.y, -s * d.x + c * d.y) + 0.5 + textureSet.uvAnimation.xy * t;
}

// Where `slot` samples for the vertex's coordinates `texcoords`.
vec2 slotUv(uint slot, vec4 texcoords, bool lod0) {
  vec2 uv = slotCoordinates(slot, texcoords);
  if (toonFeature(TOON_MTOON) && slotAnimated(slot)) uv = uvAnimation(uv, texcoords, lod0);
  return slotTransform(slot, uv);
}

// The texel of material texture `slot` (white without a texture) for the vertex's
// coordinates `texcoords`, in the fragment stage; _LOD0 at the largest mip level, for the
// vertex stage. Macros, so that the sampler array is indexed by a constant: lavapipe has no
// dynamic indexing of sampled image arrays (shaderSampledImageArrayDynamicIndexing).
#define materialTexel(slot, texcoords) \
  texture(materialTextures[slot], slotUv(slot, texcoords, false))
#define materialTexelLod0(slot, texcoords) \
  textureLod(materialTextures[slot], slotUv(slot, texcoords, true), 0.0)

vec4 baseColorTexel(vec4 texcoords) {
  return materialTexel(MATERIAL_TEXTURE_BASE_COLOR, texcoords);
}

#endif

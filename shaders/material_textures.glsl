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
// 1.8 GiB instead of 0.22 and its resident memory grew by 430 MiB (most likely variants
// evicted from llvmpipe's cache and compiled again).
#ifndef CELVK_MATERIAL_TEXTURES_GLSL
#define CELVK_MATERIAL_TEXTURES_GLSL

#include "toon_features.glsl"

layout(set = SET_MATERIAL, binding = BINDING_MATERIAL_TEXTURES) uniform sampler2D
    materialTextures[MATERIAL_TEXTURE_COUNT];
layout(std140, set = SET_MATERIAL, binding = BINDING_TEXTURE_SET) uniform TextureSetBlock {
  TextureSetUniforms textureSet;
};

// The vertex's two coordinate sets (xy: Vertex::texcoord, zw: ::texcoord1) with their screen
// derivatives, taken from the varyings alone, where every lane has them: under GPU-assisted
// validation every UBO read sits in a bounds-check branch that llvmpipe's helper lanes skip,
// so a derivative of anything computed from a UBO (a transform) is garbage along triangle
// edges (wrong mip levels). The samples below get these gradients, transformed. The vertex
// stages (CELVK_VERTEX_STAGE, defined before the includes) have none: level 0.
struct Texcoords {
  vec4 at;
  vec4 dx;
  vec4 dy;
};

Texcoords texcoordsOf(vec4 texcoords) {
#ifdef CELVK_VERTEX_STAGE
  return Texcoords(texcoords, vec4(0.0), vec4(0.0));
#else
  return Texcoords(texcoords, dFdx(texcoords), dFdy(texcoords));
#endif
}

// The set `slot` reads of a pair of sets.
vec2 slotSet(uint slot, vec4 sets) {
  return textureSet.slots[slot].u.w != 0.0 ? sets.zw : sets.xy;
}

// KHR_texture_transform of `slot`: its matrix's two rows on (uv, 1), and its linear part,
// which maps derivatives.
vec2 slotTransform(uint slot, vec2 uv) {
  const TextureSlotUniforms s = textureSet.slots[slot];
  return vec2(dot(s.u.xyz, vec3(uv, 1.0)), dot(s.v.xyz, vec3(uv, 1.0)));
}

mat2 slotLinear(uint slot) {
  const TextureSlotUniforms s = textureSet.slots[slot];
  return mat2(s.u.x, s.v.x, s.u.y, s.v.y);
}

bool slotAnimated(uint slot) {
  return textureSet.slots[slot].v.w != 0.0;
}

// `image`, the texture of `slot`, at `uv` before the slot's transform, `dx` and `dy` being
// uv's screen derivatives.
vec4 sampleSlot(sampler2D image, uint slot, vec2 uv, vec2 dx, vec2 dy) {
#ifdef CELVK_VERTEX_STAGE
  return textureLod(image, slotTransform(slot, uv), 0.0);
#else
  const mat2 linear = slotLinear(slot);
  return textureGrad(image, slotTransform(slot, uv), linear * dx, linear * dy);
#endif
}

// The texel of `image`, the texture of `slot`, for the vertex's coordinates. With TOON_MTOON
// the slots MToon's UV animation moves are first turned about (0.5, 0.5), counter-clockwise
// in u-right, v-down space as KHR_texture_transform turns, then scrolled, both by the
// scene's clock times the mask texture's blue (the mask itself is not animated).
vec4 slotTexel(sampler2D image, uint slot, Texcoords texcoords) {
  vec2 uv = slotSet(slot, texcoords.at);
  vec2 dx = slotSet(slot, texcoords.dx), dy = slotSet(slot, texcoords.dy);
  if (toonFeature(TOON_MTOON) && slotAnimated(slot)) {
    const uint mask = MATERIAL_TEXTURE_UV_ANIMATION_MASK;
    const float strength =
        sampleSlot(materialTextures[mask], mask, slotSet(mask, texcoords.at),
                   slotSet(mask, texcoords.dx), slotSet(mask, texcoords.dy))
            .b;
    const float t = frame.clock.x * strength;
    const float angle = textureSet.uvAnimation.z * t;
    const float c = cos(angle), s = sin(angle);
    const mat2 turn = mat2(c, -s, s, c);  // (c u + s v, -s u + c v)
    uv = turn * (uv - 0.5) + 0.5 + textureSet.uvAnimation.xy * t;
    dx = turn * dx;
    dy = turn * dy;
  }
  return sampleSlot(image, slot, uv, dx, dy);
}

// The texel of material texture `slot` (white without a texture) for the vertex's
// coordinates `texcoords`. A macro, so that the sampler array is indexed by a constant:
// lavapipe has no dynamic indexing of sampled image arrays
// (shaderSampledImageArrayDynamicIndexing). Not inside a branch on a UBO value (see
// texcoordsOf()).
#define materialTexel(slot, texcoords) \
  slotTexel(materialTextures[slot], slot, texcoordsOf(texcoords))

// The six pipelines (their shaders define CELVK_BASE_UV before the includes) transform the
// base colour texture's coordinates in the vertex stage: an affine map of the coordinates
// interpolates exactly, and the fragment stage then samples a varying with implicit
// derivatives, which saved 3-8 % of a scene pass on lavapipe against gradients and the
// transform per fragment (docs/performance.md "Material textures"). MToon's UV animation is
// not affine across the mask, so an animated slot keeps the per-fragment path. The hull
// and the shadow cut-out, whose vertex stages write no such varying, keep it too.
#define LOCATION_BASE_UV 10
#ifdef CELVK_BASE_UV
#ifdef CELVK_VERTEX_STAGE
layout(location = LOCATION_BASE_UV) out vec2 outBaseUv;
#else
layout(location = LOCATION_BASE_UV) in vec2 inBaseUv;
#endif
#endif

// Where the base colour texture is sampled for the vertex's coordinates `texcoords`, without
// the UV animation: for outBaseUv.
vec2 stillBaseUv(vec4 texcoords) {
  const uint slot = MATERIAL_TEXTURE_BASE_COLOR;
  return slotTransform(slot, slotSet(slot, texcoords));
}

vec4 baseColorTexel(vec4 texcoords) {
#if defined(CELVK_BASE_UV) && !defined(CELVK_VERTEX_STAGE)
  // Both in uniform control flow, so that the implicit derivatives are defined.
  const vec4 still = texture(materialTextures[MATERIAL_TEXTURE_BASE_COLOR], inBaseUv);
  if (!toonFeature(TOON_MTOON)) return still;
  const vec4 moving = materialTexel(MATERIAL_TEXTURE_BASE_COLOR, texcoords);
  return slotAnimated(MATERIAL_TEXTURE_BASE_COLOR) ? moving : still;
#else
  return materialTexel(MATERIAL_TEXTURE_BASE_COLOR, texcoords);
#endif
}

#endif

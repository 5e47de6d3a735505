// Compile-time proof that the C++ view of shared/interface.h matches the GLSL layouts
// (std140 for UBOs, the push-constant block's offsets, the tightly packed vertex).
// Include this instead of the interface header wherever C++ fills GPU-visible memory.
#pragma once

#include <cstddef>

#include "shaders/shared/interface.h"

namespace celvk::gpu {

static_assert(offsetof(FrameUniforms, view) == 0);
static_assert(offsetof(FrameUniforms, projection) == 64);
static_assert(offsetof(FrameUniforms, shading) == 128);
static_assert(offsetof(FrameUniforms, toonSpecularColor) == 144);
static_assert(offsetof(FrameUniforms, toonSpecularShape) == 160);
static_assert(offsetof(FrameUniforms, rim) == 176);
static_assert(offsetof(FrameUniforms, toonShade) == 192);
static_assert(offsetof(FrameUniforms, xtoon) == 208);
static_assert(offsetof(FrameUniforms, clock) == 224);
static_assert(offsetof(FrameUniforms, faceShadows) == 240);
static_assert(sizeof(FaceShadowHead) == 32);
static_assert(sizeof(FrameUniforms) == 240 + 32 * MAX_FACE_SHADOWS);

static_assert(offsetof(Light, eyePosition) == 0);
static_assert(offsetof(Light, eyeDirection) == 16);
static_assert(offsetof(Light, ambient) == 32);
static_assert(offsetof(Light, diffuse) == 48);
static_assert(offsetof(Light, specular) == 64);
static_assert(offsetof(Light, spot) == 80);
static_assert(offsetof(Light, type) == 96);
static_assert(offsetof(Light, shadow) == 112);
static_assert(offsetof(Light, shadowDepthRange) == 128);
static_assert(sizeof(Light) == 144);  // a multiple of 16: std140 array stride

static_assert(offsetof(LightsUniforms, count) == 0);
static_assert(offsetof(LightsUniforms, lights) == 16);
static_assert(sizeof(LightsUniforms) == 16 + MAX_LIGHTS * 144);

static_assert(offsetof(ShadowUniforms, worldFromEye) == 0);
static_assert(offsetof(ShadowUniforms, lights) == 64);
static_assert(sizeof(ShadowUniforms) == 64 + MAX_LIGHTS * 64);
static_assert(sizeof(ShadowUniforms) <= 16384, "Vulkan guarantees 16 KiB per UBO range");
static_assert(sizeof(ShadowConstants) == 64);

static_assert(offsetof(MaterialUniforms, ambient) == 0);
static_assert(offsetof(MaterialUniforms, diffuse) == 16);
static_assert(offsetof(MaterialUniforms, specular) == 32);
static_assert(offsetof(MaterialUniforms, params) == 48);
static_assert(sizeof(MaterialUniforms) == 64);
static_assert(sizeof(MaterialsUniforms) == MAX_MATERIALS * 64);
static_assert(sizeof(MaterialsUniforms) <= 16384, "Vulkan guarantees 16 KiB per UBO range");

static_assert(offsetof(ToonMaterialUniforms, shade) == 0);
static_assert(offsetof(ToonMaterialUniforms, mtoon) == 16);
static_assert(offsetof(ToonMaterialUniforms, mtoonRim) == 32);
static_assert(offsetof(ToonMaterialUniforms, mtoonOutline) == 48);
static_assert(sizeof(ToonMaterialUniforms) == 64);
static_assert(sizeof(ToonMaterialsUniforms) <= 16384, "Vulkan guarantees 16 KiB per UBO range");

static_assert(offsetof(DrawConstants, model) == 0);
static_assert(offsetof(DrawConstants, normalMatrix) == 64);
static_assert(sizeof(DrawConstants) == 112);
static_assert(sizeof(DrawConstants) <= 128, "Vulkan guarantees only 128 bytes of push constants");

static_assert(offsetof(OutlineConstants, color) == 0);
static_assert(offsetof(OutlineConstants, params) == 16);
static_assert(offsetof(OutlineConstants, mode) == 32);
static_assert(sizeof(OutlineConstants) == 48);
static_assert(sizeof(OverlayConstants) == 16);

static_assert(sizeof(HullOutlineConstants) == 16);
static_assert(HULL_OUTLINE_CONSTANTS_OFFSET == sizeof(DrawConstants));
static_assert(HULL_OUTLINE_CONSTANTS_OFFSET + sizeof(HullOutlineConstants) <= 128,
              "Vulkan guarantees only 128 bytes of push constants");

static_assert(offsetof(Vertex, position) == 0);
static_assert(offsetof(Vertex, normal) == 12);
static_assert(offsetof(Vertex, texcoord) == 24);
static_assert(offsetof(Vertex, texcoord1) == 32);
static_assert(offsetof(Vertex, color) == 40);
static_assert(offsetof(Vertex, material) == 44);
static_assert(sizeof(Vertex) == 48);

static_assert(sizeof(TextureSlotUniforms) == 32);
static_assert(offsetof(TextureSetUniforms, uvAnimation) == 32 * MATERIAL_TEXTURE_COUNT);
static_assert(offsetof(TextureSetUniforms, mtoon) == 32 * MATERIAL_TEXTURE_COUNT + 16);
static_assert(sizeof(TextureSetUniforms) == 32 * MATERIAL_TEXTURE_COUNT + 48);

}  // namespace celvk::gpu

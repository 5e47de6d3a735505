// The VRMC_materials_mtoon extension of a glTF material (VRM 1.0's MToon) read into
// celvk's toon features: the shade colour (Material::shadeColor) and MToonMaterial.
// Private to the glTF loader; errors are celvk::Error without the file name.
#pragma once

#include <array>
#include <set>
#include <string>

#include <tiny_gltf.h>

#include "engine/scene/scene.h"

namespace celvk::gltf {

inline constexpr const char* kMToonExtension = "VRMC_materials_mtoon";

// MToon's textures: the property, the slot it fills, and whether it holds colour (sRGB) or
// data (linear), as the specification says of each.
struct MToonTexture {
  const char* key;
  MaterialTexture slot;
  bool srgb;
};
inline constexpr std::array<MToonTexture, 6> kMToonTextures{{
    {"shadeMultiplyTexture", MaterialTexture::ShadeMultiply, true},
    {"shadingShiftTexture", MaterialTexture::ShadingShift, false},
    {"matcapTexture", MaterialTexture::Matcap, true},
    {"rimMultiplyTexture", MaterialTexture::RimMultiply, true},
    {"outlineWidthMultiplyTexture", MaterialTexture::OutlineWidthMultiply, false},
    {"uvAnimationMaskTexture", MaterialTexture::UvAnimationMask, false},
}};

// Reads `extension` (the extension's object) into `material`. A value of the wrong type, or
// an outlineWidthMode other than none, worldCoordinates and screenCoordinates, throws with
// one line naming the property; a number outside the specification's range is clamped into
// it (docs/rendering.md "MToon"). The properties celvk does not implement that the material
// uses are added to `unsupported`. The textures (kMToonTextures) are the caller's to read.
void readMToon(const tinygltf::Value& extension, Material& material,
               std::set<std::string>& unsupported);

}  // namespace celvk::gltf

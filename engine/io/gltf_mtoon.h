// The VRMC_materials_mtoon extension of a glTF material (VRM 1.0's MToon) read into
// celvk's toon features: the shade colour (Material::shadeColor) and MToonMaterial.
// Private to the glTF loader; errors are celvk::Error without the file name.
#pragma once

#include <set>
#include <string>

#include <tiny_gltf.h>

#include "scene/scene.h"

namespace celvk::gltf {

inline constexpr const char* kMToonExtension = "VRMC_materials_mtoon";

// Reads `extension` (the extension's object) into `material`. A value of the wrong type, or
// an outlineWidthMode other than none, worldCoordinates and screenCoordinates, throws with
// one line naming the property; a number outside the specification's range is clamped into
// it (docs/rendering.md "MToon"). The properties celvk does not implement (textures, matcap, UV
// animation, ...) that the material uses are added to `unsupported`.
void readMToon(const tinygltf::Value& extension, Material& material,
               std::set<std::string>& unsupported);

}  // namespace celvk::gltf

// VRMC_materials_mtoon: each property checked for its type, clamped to the specification's
// range (specification/VRMC_materials_mtoon-1.0 of vrm-c/vrm-specification), defaults as the
// specification gives them.
#include "engine/io/gltf_mtoon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/check.h"

namespace celvk::gltf {
namespace {

constexpr float kUnbounded = std::numeric_limits<float>::max();

[[noreturn]] void fail(const char* key, const std::string& problem) {
  throw Error(std::string(kMToonExtension) + "." + key + ": " + problem);
}

float number(const tinygltf::Value& object, const char* key, float fallback, float low,
             float high) {
  if (!object.Has(key)) return fallback;
  const tinygltf::Value& value = object.Get(key);
  if (!value.IsNumber()) fail(key, "expected a number");
  const double number = value.GetNumberAsDouble();
  if (!std::isfinite(number)) fail(key, "expected a finite number");
  return static_cast<float>(std::clamp(number, double(low), double(high)));
}

glm::vec3 checkedColour(const tinygltf::Value& object, const char* key, glm::vec3 fallback) {
  if (!object.Has(key)) return fallback;
  const tinygltf::Value& value = object.Get(key);
  if (!value.IsArray() || value.ArrayLen() != 3) fail(key, "expected an array of 3 numbers");
  glm::vec3 result(0.0f);
  for (int i = 0; i < 3; ++i) {
    const tinygltf::Value& channel = value.Get(i);
    if (!channel.IsNumber() || !std::isfinite(channel.GetNumberAsDouble()))
      fail(key, "expected an array of 3 numbers");
    result[i] = static_cast<float>(std::clamp(channel.GetNumberAsDouble(), 0.0, 1.0));
  }
  return result;
}

MToonOutlineWidth outlineMode(const tinygltf::Value& object) {
  constexpr const char* kKey = "outlineWidthMode";
  if (!object.Has(kKey)) return MToonOutlineWidth::None;
  const tinygltf::Value& value = object.Get(kKey);
  const std::string expected = "expected \"none\", \"worldCoordinates\" or \"screenCoordinates\"";
  if (!value.IsString()) fail(kKey, expected);
  const std::string& mode = value.Get<std::string>();
  if (mode == "none") return MToonOutlineWidth::None;
  if (mode == "worldCoordinates") return MToonOutlineWidth::World;
  if (mode == "screenCoordinates") return MToonOutlineWidth::Screen;
  fail(kKey, expected + ", got \"" + mode + "\"");
}

}  // namespace

void readMToon(const tinygltf::Value& extension, Material& material,
               std::set<std::string>& unsupported) {
  if (!extension.IsObject()) throw Error(std::string(kMToonExtension) + ": expected an object");
  MToonMaterial mtoon;
  material.shadeColor = checkedColour(extension, "shadeColorFactor", glm::vec3(1.0f));
  mtoon.shadingShift = number(extension, "shadingShiftFactor", 0.0f, -kUnbounded, kUnbounded);
  mtoon.shadingToony = number(extension, "shadingToonyFactor", 0.9f, 0.0f, 1.0f);
  mtoon.rimColor = checkedColour(extension, "parametricRimColorFactor", glm::vec3(0.0f));
  mtoon.rimFresnelPower =
      number(extension, "parametricRimFresnelPowerFactor", 5.0f, 0.0f, kUnbounded);
  mtoon.rimLift = number(extension, "parametricRimLiftFactor", 0.0f, -kUnbounded, kUnbounded);
  mtoon.rimLightingMix = number(extension, "rimLightingMixFactor", 1.0f, 0.0f, 1.0f);
  mtoon.outlineWidthMode = outlineMode(extension);
  mtoon.outlineWidth = number(extension, "outlineWidthFactor", 0.0f, 0.0f, kUnbounded);
  mtoon.outlineColor = checkedColour(extension, "outlineColorFactor", glm::vec3(0.0f));
  mtoon.matcapFactor = checkedColour(extension, "matcapFactor", glm::vec3(1.0f));
  mtoon.uvScrollSpeed =
      glm::vec2(number(extension, "uvAnimationScrollXSpeedFactor", 0.0f, -kUnbounded, kUnbounded),
                number(extension, "uvAnimationScrollYSpeedFactor", 0.0f, -kUnbounded, kUnbounded));
  mtoon.uvRotationSpeed =
      number(extension, "uvAnimationRotationSpeedFactor", 0.0f, -kUnbounded, kUnbounded);
  if (extension.Has("shadingShiftTexture")) {
    const tinygltf::Value& info = extension.Get("shadingShiftTexture");
    if (info.IsObject())
      mtoon.shadingShiftTextureScale = number(info, "scale", 1.0f, -kUnbounded, kUnbounded);
  }
  if (number(extension, "outlineLightingMixFactor", 1.0f, 0.0f, 1.0f) != 0.0f &&
      mtoon.outlineWidthMode != MToonOutlineWidth::None)
    unsupported.insert("outlineLightingMixFactor");
  material.mtoon = mtoon;
}

}  // namespace celvk::gltf

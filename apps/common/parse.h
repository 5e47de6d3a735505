// Parsing of command-line values shared by the apps. Each parser returns std::nullopt on a
// malformed value; the caller names the flag in its error, so every message is one line.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include <vulkan/vulkan.h>
#include <glm/glm.hpp>

namespace celvk {

std::optional<float> parseFloat(std::string_view text);
std::optional<std::uint32_t> parseUnsigned(std::string_view text);
// "x,y,z": three finite numbers.
std::optional<glm::vec3> parseVec3(std::string_view text);
// "WxH": two positive integers.
std::optional<VkExtent2D> parseExtent(std::string_view text);

}  // namespace celvk

// Strict number parsing: the whole text must be consumed, values must be finite.
#include "apps/common/parse.h"

#include <charconv>
#include <cmath>

namespace celvk {

std::optional<float> parseFloat(std::string_view text) {
  // from_chars: locale-independent, no leading spaces, no hex; one '+' is allowed; the whole text
  // counts.
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  float value = 0.0f;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::optional<std::uint32_t> parseUnsigned(std::string_view text) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<glm::vec3> parseVec3(std::string_view text) {
  glm::vec3 result(0.0f);
  for (int i = 0; i < 3; ++i) {
    const size_t comma = text.find(',');
    if ((i < 2) != (comma != std::string_view::npos)) return std::nullopt;
    const std::optional<float> value = parseFloat(text.substr(0, comma));
    if (!value) return std::nullopt;
    result[i] = *value;
    text = i < 2 ? text.substr(comma + 1) : std::string_view{};
  }
  return result;
}

std::optional<VkExtent2D> parseExtent(std::string_view text) {
  const size_t x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  const std::optional<std::uint32_t> width = parseUnsigned(text.substr(0, x));
  const std::optional<std::uint32_t> height = parseUnsigned(text.substr(x + 1));
  if (!width || !height || *width == 0 || *height == 0) return std::nullopt;
  return VkExtent2D{*width, *height};
}

}  // namespace celvk

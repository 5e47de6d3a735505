// The checks of JsonReader: every failure is one line naming the key path.
#include "engine/io/json_reader.h"

#include <cmath>
#include <sstream>

#include "engine/core/check.h"

namespace celvk {

std::string escapeControlCharacters(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7F) {
      out += c;
      continue;
    }
    static constexpr char kHex[] = "0123456789ABCDEF";
    out += {'\\', 'x', kHex[byte >> 4], kHex[byte & 15]};
  }
  return out;
}

std::string child(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string element(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string listOf(std::initializer_list<std::string_view> names) {
  std::string list;
  for (std::string_view name : names) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

void JsonReader::fail(const std::string& path, const std::string& problem) const {
  throw Error(displayName_ + ": " + path + ": " + problem);
}

bool JsonReader::readBool(const Json& value, const std::string& path) const {
  if (!value.is_boolean()) fail(path, "expected true or false");
  return value.get<bool>();
}

void JsonReader::checkKeys(const Json& object, const std::string& path,
                           std::initializer_list<std::string_view> allowed) const {
  if (!object.is_object()) fail(path, "expected an object with keys " + listOf(allowed));
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (std::string_view name : allowed) known = known || key == name;
    if (!known) fail(child(path, key), "unknown key (expected one of " + listOf(allowed) + ")");
  }
}

float JsonReader::readNumber(const Json& value, const std::string& path) const {
  if (!value.is_number()) fail(path, "expected a number");
  const double number = value.get<double>();
  if (!std::isfinite(static_cast<float>(number))) fail(path, "number out of range");
  return static_cast<float>(number);
}

float JsonReader::readNumber(const Json& value, const std::string& path, float min,
                             float max) const {
  const float number = readNumber(value, path);
  if (number < min || number > max)
    fail(path, "expected a number from " + formatted(min) + " to " + formatted(max));
  return number;
}

std::uint32_t JsonReader::readWhole(const Json& value, const std::string& path, std::uint32_t min,
                                    std::uint32_t max) const {
  const std::string expected =
      "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  if (!value.is_number()) fail(path, expected);
  const double number = value.get<double>();
  if (std::floor(number) != number || number < min || number > max) fail(path, expected);
  return static_cast<std::uint32_t>(number);
}

glm::vec3 JsonReader::readVec3(const Json& value, const std::string& path) const {
  if (!value.is_array() || value.size() != 3) fail(path, "expected an array of 3 numbers");
  glm::vec3 result;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number()) fail(path, "expected an array of 3 numbers");
    result[i] = readNumber(value[i], path);
  }
  return result;
}

// Colours are >= 0; material reflectances and the background also <= 1 (max 1).
glm::vec3 JsonReader::readColor(const Json& value, const std::string& path, float max) const {
  const glm::vec3 color = readVec3(value, path);
  for (int i = 0; i < 3; ++i)
    if (color[i] < 0.0f || color[i] > max)
      fail(path, std::isinf(max) ? "colour components must be >= 0"
                                 : "colour components must be from 0 to " + formatted(max));
  return color;
}

std::string JsonReader::formatted(float number) {
  std::ostringstream stream;
  stream << number;
  return stream.str();
}

}  // namespace celvk

// Checked reads of nlohmann-json values for celvk's JSON files (scene files and their
// "toon" object): each failure throws celvk::Error with one line,
// "FILE: key.path: problem". Key paths are built with child() and element().
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace celvk {

using Json = nlohmann::json;

std::string child(const std::string& path, std::string_view key);  // "a.b"
// `text` with control characters (a newline in a key or a quoted value) as \xNN, so that a
// message quoting the file stays one line.
std::string escapeControlCharacters(std::string_view text);
std::string element(const std::string& path, std::size_t index);    // "a[3]"
std::string listOf(std::initializer_list<std::string_view> names);  // "x, y, z"

class JsonReader {
 public:
  explicit JsonReader(std::string displayName) : displayName_(std::move(displayName)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const;
  // `object` must be an object whose keys are all in `allowed`.
  void checkKeys(const Json& object, const std::string& path,
                 std::initializer_list<std::string_view> allowed) const;
  bool readBool(const Json& value, const std::string& path) const;
  float readNumber(const Json& value, const std::string& path) const;  // finite
  float readNumber(const Json& value, const std::string& path, float min, float max) const;
  std::uint32_t readWhole(const Json& value, const std::string& path, std::uint32_t min,
                          std::uint32_t max) const;
  glm::vec3 readVec3(const Json& value, const std::string& path) const;
  // Colours are >= 0; material reflectances and the background also <= 1 (max 1).
  glm::vec3 readColor(const Json& value, const std::string& path, float max) const;
  static std::string formatted(float number);
  const std::string& displayName() const { return displayName_; }

 protected:
  std::string displayName_;
};

}  // namespace celvk

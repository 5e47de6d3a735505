// A whole file's bytes, for the readers that decode from memory (images, animations).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace celvk {

// Throws celvk::Error "cannot read <kind><path>: <why>" (kind: "image " or "", say).
std::string readFileBytes(const std::filesystem::path& path, std::string_view kind = "");

}  // namespace celvk

// Finding and loading the SPIR-V the build compiled. The directory comes from the build
// (CELVK_BUILD_SHADER_DIR), overridable by --shader-dir or CELVK_SHADER_DIR; never the
// working directory. Bad or missing files are user-facing errors naming the file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/handle.h"

namespace celvk {

// `override` (a flag) wins, then the environment variable, then the build's directory.
std::filesystem::path resolveShaderDirectory(const std::string& override = {});

// The words of a SPIR-V file, checked for size and magic number.
std::vector<uint32_t> readSpirv(const std::filesystem::path& path);

ShaderModuleHandle createShaderModule(VkDevice device, const std::filesystem::path& path);

}  // namespace celvk

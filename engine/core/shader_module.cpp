// SPIR-V loading with checks a user can act on.
#include "engine/core/shader_module.h"

#include <cstdlib>
#include <fstream>

#include "engine/core/check.h"

#ifndef CELVK_BUILD_SHADER_DIR
#error "CELVK_BUILD_SHADER_DIR must be defined by the build"
#endif

namespace celvk {

std::filesystem::path resolveShaderDirectory(const std::string& override) {
  if (!override.empty()) return override;
  if (const char* fromEnvironment = std::getenv("CELVK_SHADER_DIR");
      fromEnvironment && *fromEnvironment)
    return fromEnvironment;
  return CELVK_BUILD_SHADER_DIR;
}

std::vector<uint32_t> readSpirv(const std::filesystem::path& path) {
  constexpr uint32_t kSpirvMagic = 0x07230203;
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file)
    throw Error("shader " + path.string() +
                ": cannot open (build the project, or point --shader-dir / CELVK_SHADER_DIR "
                "at the build's shaders folder)");
  const std::streamsize size = file.tellg();
  if (size <= 0 || size % 4 != 0)
    throw Error("shader " + path.string() + ": not SPIR-V (size " + std::to_string(size) +
                " is not a positive multiple of 4)");
  std::vector<uint32_t> words(static_cast<size_t>(size) / 4);
  file.seekg(0);
  if (!file.read(reinterpret_cast<char*>(words.data()), size))
    throw Error("shader " + path.string() + ": read failed");
  if (words.size() < 5 || words[0] != kSpirvMagic)
    throw Error("shader " + path.string() + ": not SPIR-V (bad magic number or header)");
  return words;
}

ShaderModuleHandle createShaderModule(VkDevice device, const std::filesystem::path& path) {
  const std::vector<uint32_t> words = readSpirv(path);
  const VkShaderModuleCreateInfo moduleInfo{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                            .codeSize = words.size() * sizeof(uint32_t),
                                            .pCode = words.data()};
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &moduleInfo, nullptr, &module));
  return ShaderModuleHandle(device, module);
}

}  // namespace celvk

// GLSL -> SPIR-V at run time, with the glslang library: what shader hot reload in
// celvk-demo compiles edited sources with. The build compiles the same sources with
// glslangValidator (shaders/CMakeLists.txt) and the same settings: Vulkan 1.3, includes
// resolved beside the including file and then from the shader root, -D definitions.
// A compile error is a value (file:line: message), not an exception: the caller keeps its
// old pipeline and shows the message.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace celvk {

struct GlslCompileResult {
  std::vector<uint32_t> spirv;  // empty on failure
  // On failure, one line per error: "FILE:LINE: message" (FILE as found: the source or
  // an included file); empty on success.
  std::string error;
  std::vector<std::filesystem::path> includedFiles;  // every file #included, transitively

  bool ok() const { return error.empty(); }
};

// Compiles `source` (the stage from its extension: .vert, .frag, .comp) with `defines`
// ("NAME" or "NAME=VALUE", as -D takes them). Never throws for a bad or missing source.
GlslCompileResult compileGlsl(const std::filesystem::path& source,
                              const std::filesystem::path& includeRoot,
                              const std::vector<std::string>& defines = {});

}  // namespace celvk

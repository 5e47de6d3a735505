// Shader hot reload for celvk-demo: watches a folder of GLSL sources (polling modification
// times, at most every 0.5 s, on the demo's own thread), recompiles each build variant
// (shader-variants.txt beside the build's SPIR-V) whose source or #included file changed,
// with the glslang library (core/glsl_compiler.h), and writes the SPIR-V into a private
// folder that starts as a copy of the build's. The demo then rebuilds the pipelines that
// use the new files (ShadingPipelines::rebuild) between frames.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace celvk {

class ShaderReloader {
 public:
  // Throws celvk::Error when `sourceFolder` is not a folder or the build's variant list
  // is missing.
  ShaderReloader(std::filesystem::path sourceFolder, std::filesystem::path buildShaderFolder);
  ~ShaderReloader();  // removes the private SPIR-V folder
  ShaderReloader(const ShaderReloader&) = delete;
  ShaderReloader& operator=(const ShaderReloader&) = delete;

  struct Reload {
    std::set<std::string> spirvFiles;  // written to spirvFolder(): rebuild what uses them
    std::set<std::string> sources;     // the GLSL files those came from
    std::vector<std::string> errors;   // "FILE:LINE: message", one per failed variant
  };
  // Nothing (std::nullopt) until 0.5 s after the last poll, or when no file changed.
  std::optional<Reload> poll();

  const std::filesystem::path& spirvFolder() const { return spirvFolder_; }
  const std::filesystem::path& sourceFolder() const { return sourceFolder_; }

 private:
  struct Variant {
    std::string spirv;                             // "cel.frag.normal-depth.spv"
    std::string source;                            // "cel.frag", relative to the source folder
    std::vector<std::string> defines;              // "CELVK_WRITE_NORMAL_DEPTH"
    std::set<std::filesystem::path> dependencies;  // the source and what it includes
  };
  std::map<std::filesystem::path, std::filesystem::file_time_type> scan() const;

  std::filesystem::path sourceFolder_;
  std::filesystem::path buildShaderFolder_;
  std::filesystem::path spirvFolder_;  // created on the first change
  std::vector<Variant> variants_;
  std::map<std::filesystem::path, std::filesystem::file_time_type> times_;
  std::chrono::steady_clock::time_point lastPoll_;
};

}  // namespace celvk

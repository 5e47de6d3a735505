// Polling, dependency tracking and recompilation of the watched shader sources.
#include "apps/demo/shader_reload.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/core/check.h"
#include "engine/core/glsl_compiler.h"

namespace celvk {
namespace {

namespace fs = std::filesystem;

// The files `file` #includes, transitively, resolved as glslang does (beside the
// including file, then from the root); what cannot be found is left to the compiler.
void collectIncludes(const fs::path& file, const fs::path& root, std::set<fs::path>& found) {
  static const std::regex kInclude(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::smatch match;
    if (!std::regex_search(line, match, kInclude)) continue;
    for (const fs::path& candidate : {file.parent_path() / match[1].str(), root / match[1].str()}) {
      std::error_code error;
      if (!fs::is_regular_file(candidate, error)) continue;
      if (found.insert(candidate.lexically_normal()).second)
        collectIncludes(candidate.lexically_normal(), root, found);
      break;
    }
  }
}

}  // namespace

ShaderReloader::ShaderReloader(fs::path sourceFolder, fs::path buildShaderFolder)
    : sourceFolder_(std::move(sourceFolder)),
      buildShaderFolder_(std::move(buildShaderFolder)),
      lastPoll_(std::chrono::steady_clock::now()) {
  std::error_code error;
  if (!fs::is_directory(sourceFolder_, error))
    throw Error("--shader-source: " + sourceFolder_.string() + " is not a folder");
  // "SPIRV SOURCE [-DNAME...]" per line, written by shaders/CMakeLists.txt.
  const fs::path list = buildShaderFolder_ / "shader-variants.txt";
  std::ifstream in(list);
  if (!in) throw Error("shader reload: cannot read " + list.string() + " (build the project)");
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    Variant variant;
    if (!(words >> variant.spirv >> variant.source)) continue;
    for (std::string define; words >> define;)
      if (define.rfind("-D", 0) == 0) variant.defines.push_back(define.substr(2));
    variant.dependencies.insert((sourceFolder_ / variant.source).lexically_normal());
    collectIncludes(sourceFolder_ / variant.source, sourceFolder_, variant.dependencies);
    variants_.push_back(std::move(variant));
  }
  times_ = scan();
}

ShaderReloader::~ShaderReloader() {
  std::error_code error;
  if (!spirvFolder_.empty()) fs::remove_all(spirvFolder_, error);
}

std::map<fs::path, fs::file_time_type> ShaderReloader::scan() const {
  std::map<fs::path, fs::file_time_type> times;
  std::error_code error;
  for (fs::recursive_directory_iterator it(sourceFolder_, error), end; !error && it != end;
       it.increment(error)) {
    std::error_code statError;
    if (!it->is_regular_file(statError)) continue;
    const fs::file_time_type time = it->last_write_time(statError);
    if (!statError) times[it->path().lexically_normal()] = time;
  }
  return times;
}

std::optional<ShaderReloader::Reload> ShaderReloader::poll() {
  const auto now = std::chrono::steady_clock::now();
  if (now - lastPoll_ < std::chrono::milliseconds(500)) return std::nullopt;
  lastPoll_ = now;
  std::map<fs::path, fs::file_time_type> times = scan();
  std::set<fs::path> changed;
  for (const auto& [path, time] : times) {
    const auto before = times_.find(path);
    if (before == times_.end() || before->second != time) changed.insert(path);
  }
  times_ = std::move(times);
  if (changed.empty()) return std::nullopt;

  if (spirvFolder_.empty()) {  // a private copy of the build's SPIR-V, edited from now on
    std::string pattern = (fs::temp_directory_path() / "celvk-demo-shaders-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw Error("shader reload: cannot create a folder in " + fs::temp_directory_path().string());
    spirvFolder_ = pattern;
    for (const fs::directory_entry& entry : fs::directory_iterator(buildShaderFolder_))
      if (entry.path().extension() == ".spv")
        fs::copy_file(entry.path(), spirvFolder_ / entry.path().filename());
  }
  Reload reload;
  for (Variant& variant : variants_) {
    bool affected = false;
    for (const fs::path& dependency : variant.dependencies)
      affected = affected || changed.contains(dependency);
    if (!affected) continue;
    const GlslCompileResult result =
        compileGlsl(sourceFolder_ / variant.source, sourceFolder_, variant.defines);
    // What it includes now, so an include added by this edit is watched from now on.
    variant.dependencies = {(sourceFolder_ / variant.source).lexically_normal()};
    for (const fs::path& file : result.includedFiles) variant.dependencies.insert(file);
    if (!result.ok()) {
      reload.errors.push_back(result.error);
      continue;
    }
    const fs::path temporary = spirvFolder_ / (variant.spirv + ".tmp");
    std::ofstream(temporary, std::ios::binary)
        .write(reinterpret_cast<const char*>(result.spirv.data()),
               std::streamsize(result.spirv.size() * sizeof(uint32_t)));
    fs::rename(temporary, spirvFolder_ / variant.spirv);
    reload.spirvFiles.insert(variant.spirv);
    reload.sources.insert(variant.source);
  }
  if (reload.spirvFiles.empty() && reload.errors.empty()) return std::nullopt;
  return reload;
}

}  // namespace celvk

// glslang's C++ API: one TShader and TProgram per compile, an includer that reads files.
#include "engine/core/glsl_compiler.h"

#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

namespace celvk {
namespace {

std::optional<std::string> readText(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::optional<EShLanguage> stageOf(const std::filesystem::path& source) {
  const std::string extension = source.extension().string();
  if (extension == ".vert") return EShLangVertex;
  if (extension == ".frag") return EShLangFragment;
  if (extension == ".comp") return EShLangCompute;
  return std::nullopt;
}

// `#include "x"`: beside the including file first, then from the root (glslangValidator's
// -I). The include results own their text until glslang releases them.
class FileIncluder : public glslang::TShader::Includer {
 public:
  explicit FileIncluder(std::filesystem::path root) : root_(std::move(root)) {}

  IncludeResult* includeLocal(const char* headerName, const char* includerName, size_t) override {
    const std::filesystem::path includer(includerName);
    for (const std::filesystem::path& candidate :
         {includer.parent_path() / headerName, root_ / headerName}) {
      if (std::optional<std::string> text = readText(candidate)) {
        included_.push_back(candidate.lexically_normal());
        auto* owned = new std::string(std::move(*text));
        return new IncludeResult(candidate.lexically_normal().string(), owned->data(),
                                 owned->size(), owned);
      }
    }
    return nullptr;  // glslang reports "cannot find include file" at the #include line
  }
  IncludeResult* includeSystem(const char* headerName, const char* includerName,
                               size_t depth) override {
    return includeLocal(headerName, includerName, depth);
  }
  void releaseInclude(IncludeResult* result) override {
    if (!result) return;
    delete static_cast<std::string*>(result->userData);
    delete result;
  }
  std::vector<std::filesystem::path> included() const { return included_; }

 private:
  std::filesystem::path root_;
  std::vector<std::filesystem::path> included_;
};

// glslang's log: "ERROR: FILE:LINE: 'x' : message" lines, then a summary line; the
// result keeps the first kind, without the "ERROR: " prefix.
std::string errorLines(const std::string& log, const std::filesystem::path& source) {
  std::istringstream lines(log);
  std::string result;
  for (std::string line; std::getline(lines, line);) {
    constexpr std::string_view kPrefix = "ERROR: ";
    if (line.rfind(kPrefix, 0) != 0) continue;
    line.erase(0, kPrefix.size());
    if (line.find("compilation errors.  No code generated.") != std::string::npos) continue;
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (line.find(':') == std::string::npos || line.rfind("Linking", 0) == 0)
      line = source.string() + ": " + line;  // a link error names no line
    result += (result.empty() ? "" : "\n") + line;
  }
  return result.empty() ? source.string() + ": " + log : result;
}

}  // namespace

GlslCompileResult compileGlsl(const std::filesystem::path& source,
                              const std::filesystem::path& includeRoot,
                              const std::vector<std::string>& defines) {
  static std::once_flag initialized;
  std::call_once(initialized, [] { glslang::InitializeProcess(); });
  GlslCompileResult result;
  const std::optional<EShLanguage> stage = stageOf(source);
  if (!stage) {
    result.error = source.string() + ": unknown shader stage (expected .vert, .frag or .comp)";
    return result;
  }
  const std::optional<std::string> text = readText(source);
  if (!text) {
    result.error = source.string() + ": cannot read the file";
    return result;
  }
  std::string preamble;
  for (const std::string& define : defines) {
    const std::size_t equals = define.find('=');
    preamble +=
        "#define " +
        (equals == std::string::npos ? define + " 1"
                                     : define.substr(0, equals) + " " + define.substr(equals + 1)) +
        "\n";
  }

  const std::string name = source.string();
  const char* strings[] = {text->c_str()};
  const int lengths[] = {int(text->size())};
  const char* names[] = {name.c_str()};
  glslang::TShader shader(*stage);
  shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
  shader.setPreamble(preamble.c_str());
  shader.setEnvInput(glslang::EShSourceGlsl, *stage, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
  const auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
  FileIncluder includer(includeRoot);
  const bool parsed = shader.parse(GetDefaultResources(), 460, false, messages, includer);
  result.includedFiles = includer.included();
  if (!parsed) {
    result.error = errorLines(shader.getInfoLog(), source);
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    result.error = errorLines(program.getInfoLog(), source);
    return result;
  }
  glslang::SpvOptions options;
  options.generateDebugInfo = false;  // as the build's -g0
  options.validate = false;
  glslang::GlslangToSpv(*program.getIntermediate(*stage), result.spirv, &options);
  if (result.spirv.empty()) result.error = source.string() + ": no SPIR-V generated";
  return result;
}

}  // namespace celvk

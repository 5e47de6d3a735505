// Missing or corrupt SPIR-V is a one-line error naming the file, never a crash.
#include <filesystem>
#include <fstream>

#include "engine/core/check.h"
#include "engine/core/shader_module.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/test_output.h"

namespace celvk::test {
namespace {

std::filesystem::path scratchFolder(const std::string& name) {
  const std::filesystem::path folder = testOutputDir() / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// A copy of the build's SPIR-V to break one file of.
std::filesystem::path copyOfShaders(const std::string& name) {
  const std::filesystem::path folder = scratchFolder(name);
  for (const auto& entry : std::filesystem::directory_iterator(resolveShaderDirectory()))
    if (entry.path().extension() == ".spv")
      std::filesystem::copy_file(entry.path(), folder / entry.path().filename());
  return folder;
}

std::string loadError(const std::filesystem::path& folder) {
  try {
    ShadingPipelines pipelines(gpu().context, folder, {});
  } catch (const Error& error) {
    return error.what();
  }
  return {};
}

class ShaderLoadingTest : public GpuTest {};

TEST_F(ShaderLoadingTest, MissingFolderNamesTheFile) {
  const std::string message = loadError("/nonexistent/celvk-shaders");
  EXPECT_NE(message.find("/nonexistent/celvk-shaders/"), std::string::npos) << message;
  EXPECT_NE(message.find(".spv"), std::string::npos) << message;
  EXPECT_NE(message.find("CELVK_SHADER_DIR"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST_F(ShaderLoadingTest, TruncatedFileIsNotSpirv) {
  const std::filesystem::path folder = copyOfShaders("truncated-spirv");
  std::filesystem::resize_file(folder / "mesh.vert.spv", 6);
  const std::string message = loadError(folder);
  EXPECT_NE(message.find("mesh.vert.spv"), std::string::npos) << message;
  EXPECT_NE(message.find("not SPIR-V"), std::string::npos) << message;
}

TEST_F(ShaderLoadingTest, WrongMagicIsNotSpirv) {
  const std::filesystem::path folder = copyOfShaders("bad-magic-spirv");
  std::ofstream(folder / "flat.frag.spv", std::ios::binary) << "this is not spir-v at all";
  const std::string message = loadError(folder);
  EXPECT_NE(message.find("flat.frag.spv"), std::string::npos) << message;
  EXPECT_NE(message.find("magic"), std::string::npos) << message;
}

TEST(ShaderDirectoryTest, FlagOverridesEnvironmentOverridesBuild) {
  EXPECT_EQ(resolveShaderDirectory("/from/flag"), std::filesystem::path("/from/flag"));
  ::setenv("CELVK_SHADER_DIR", "/from/env", 1);
  EXPECT_EQ(resolveShaderDirectory(), std::filesystem::path("/from/env"));
  EXPECT_EQ(resolveShaderDirectory("/from/flag"), std::filesystem::path("/from/flag"));
  ::unsetenv("CELVK_SHADER_DIR");
  EXPECT_TRUE(std::filesystem::exists(resolveShaderDirectory() / "cel.frag.spv"));
}

}  // namespace
}  // namespace celvk::test

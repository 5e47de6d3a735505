// Run-time GLSL compilation and pipeline rebuilds, the engine half of celvk-demo's shader
// hot reload: an edited source compiles to SPIR-V that builds a pipeline drawing the edit;
// a broken one gives file:line and leaves the pipeline as it was.
#include <filesystem>
#include <fstream>
#include <set>

#include "engine/core/check.h"
#include "engine/core/glsl_compiler.h"
#include "engine/core/shader_module.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/render/shading_pipelines.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/test_output.h"

namespace celvk::test {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), {});
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

void writeSpirv(const fs::path& path, const std::vector<uint32_t>& words) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(words.data()), std::streamsize(words.size() * 4));
}

// A copy of the GLSL sources and of the build's SPIR-V, so a test may edit both.
class ShaderReloadTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    folder_ = testOutputDir() / "shader-reload";
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    fs::copy(CELVK_SHADER_SOURCE_DIR, folder_ / "src", fs::copy_options::recursive);
    fs::copy(resolveShaderDirectory(), folder_ / "spirv", fs::copy_options::recursive);
  }

  // Flat-shaded sphere at 32x32 through `pipelines`: the centre pixel's red, green, blue.
  std::array<uint8_t, 3> centre(const ShadingPipelines& pipelines) {
    GpuEnvironment& environment = gpu();
    Material material;
    material.diffuse = {0.25f, 0.55f, 0.9f};
    Scene scene = makeSingleModelScene(*makeBuiltinMesh("sphere"), material, Light{});
    GpuScene gpuScene(environment.context, pipelines, scene);
    Renderer renderer(environment.context, pipelines, {32, 32});
    const RgbaImage image = renderer.renderToImage(gpuScene, scene, {.shading = Shading::Flat});
    const std::size_t at = (16 * 32 + 16) * 4;
    return {image.pixels[at], image.pixels[at + 1], image.pixels[at + 2]};
  }

  fs::path folder_;
};

TEST_F(ShaderReloadTest, CompiledSourceRebuildsThePipelineAndAnErrorKeepsIt) {
  GpuEnvironment& environment = gpu();
  ShadingPipelines pipelines(environment.context, folder_ / "spirv", {});
  const std::array<uint8_t, 3> before = centre(pipelines);
  EXPECT_EQ(before, (std::array<uint8_t, 3>{64, 140, 230})) << "the material's diffuse";

  // The unedited source compiles, with its includes found, to SPIR-V the device accepts.
  const fs::path flat = folder_ / "src" / "flat.frag";
  const GlslCompileResult same = compileGlsl(flat, folder_ / "src");
  ASSERT_TRUE(same.ok()) << same.error;
  EXPECT_FALSE(same.spirv.empty());
  std::set<std::string> includes;
  for (const fs::path& file : same.includedFiles) includes.insert(file.filename().string());
  EXPECT_TRUE(includes.contains("common.glsl") && includes.contains("interface.h") &&
              includes.contains("normal_depth.glsl"));

  // An edit: every fragment red. Its SPIR-V swaps the flat pipeline and nothing else.
  std::string source = slurp(flat);
  const std::string output = "  outColor = materials.items";
  ASSERT_NE(source.find(output), std::string::npos);
  source.replace(source.find(output), output.size(),
                 "  outColor = vec4(1, 0, 0, 1); if (false) outColor = materials.items");
  writeText(flat, source);
  const GlslCompileResult red = compileGlsl(flat, folder_ / "src");
  ASSERT_TRUE(red.ok()) << red.error;
  writeSpirv(folder_ / "spirv" / "flat.frag.spv", red.spirv);
  const std::vector<PipelineHandle> retired =
      pipelines.rebuild(environment.context, folder_ / "spirv", {"flat.frag.spv"});
  EXPECT_EQ(retired.size(), 1u) << "flat without the outline, filled (no wireframe built)";
  EXPECT_EQ(centre(pipelines), (std::array<uint8_t, 3>{255, 0, 0}));

  // A typo on line 3 of the shader: file:line in the error, no SPIR-V, the pipeline kept.
  writeText(flat, "#version 460\nvoid main() {\n  undeclaredThing = 1.0;\n}\n");
  const GlslCompileResult broken = compileGlsl(flat, folder_ / "src");
  EXPECT_FALSE(broken.ok());
  EXPECT_TRUE(broken.spirv.empty());
  EXPECT_NE(broken.error.find(flat.string() + ":3:"), std::string::npos) << broken.error;
  EXPECT_NE(broken.error.find("undeclaredThing"), std::string::npos) << broken.error;
  EXPECT_EQ(centre(pipelines), (std::array<uint8_t, 3>{255, 0, 0}));

  // An error inside an included file names that file.
  writeText(folder_ / "src" / "common.glsl", slurp(folder_ / "src" / "common.glsl") + "\nbad;\n");
  const GlslCompileResult inInclude = compileGlsl(folder_ / "src" / "phong.frag", folder_ / "src");
  EXPECT_NE(inInclude.error.find("common.glsl:"), std::string::npos) << inInclude.error;

  // A rebuild that cannot load its SPIR-V throws and swaps nothing.
  fs::remove(folder_ / "spirv" / "cel.frag.spv");
  EXPECT_THROW(pipelines.rebuild(environment.context, folder_ / "spirv", {"cel.frag.spv"}), Error);
  EXPECT_EQ(centre(pipelines), (std::array<uint8_t, 3>{255, 0, 0}));
}

}  // namespace
}  // namespace celvk::test

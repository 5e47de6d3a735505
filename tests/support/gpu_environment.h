// One Vulkan context and pipeline set per GPU test binary, validation layer and
// synchronization validation on, plus a fixture that fails any test during which the
// layer reported anything. Creating a context per test would triple the suite's time.
#pragma once

#include <gtest/gtest.h>

#include "core/context.h"
#include "io/image_file.h"
#include "render/shading_pipelines.h"
#include "scene/scene.h"
#include "scene/toon.h"

namespace celvk::test {

// The toon variants (TOON_* masks) the shared pipelines are built with.
std::vector<uint32_t> testToonVariants();

struct GpuEnvironment {
  GpuEnvironment();
  Context context;
  ShadingPipelines pipelines;
};

// Created on first use; throws (failing the test) when no device or layer is available.
GpuEnvironment& gpu();

// Options every test context uses: validation with synchronization validation, the device
// from CELVK_DEVICE if set.
ContextOptions testContextOptions();

// Band anti-aliasing reads fwidth(); under GPU-assisted validation on lavapipe the
// instrumented fragment shaders measured derivatives about 8x too large (9-pixel ramps
// instead of 1), so tests of fwidth's footprint skip themselves there (true: skip).
bool skipForFwidthUnderGpuAv();

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

 private:
  unsigned messagesBefore_ = 0;
};

// The paper's single-model scene around a built-in mesh.
struct BuiltinRender {
  std::string mesh = "sphere";
  uint32_t detail = 0;  // makeBuiltinMesh's tessellation; 0 is the mesh's default
  Shading shading = Shading::Cel;
  uint32_t levels = 4;
  VkExtent2D size{256, 256};
  Material material{};
  Light light{};
  glm::vec3 background{0.05f, 0.05f, 0.08f};
  ToonSettings toon{};  // needs its variant in testToonVariants()
};

RgbaImage render(const BuiltinRender& request);

}  // namespace celvk::test

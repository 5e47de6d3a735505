// One Vulkan context and pipeline set per GPU test binary, validation layer and
// synchronization validation on, plus a fixture that fails any test during which the
// layer reported anything. Creating a context per test would triple the suite's time.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "engine/core/context.h"
#include "engine/io/image_file.h"
#include "engine/render/shading_pipelines.h"
#include "engine/scene/scene.h"
#include "engine/scene/toon.h"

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
  ToonLookup ramp;      // Scene::toonRamp, ::xtoonMap: empty for the built-in defaults
  ToonLookup xtoon;
};

// The camera render() frames for `request` (for tests that need the eye distance).
Camera renderCamera(const BuiltinRender& request);

RgbaImage render(const BuiltinRender& request);

// Why a picture test of `shading` with band anti-aliasing cannot hold in this run, or
// empty: GPU-assisted validation wraps every buffer read in a bounds-check branch, and a
// derivative (fwidth) of a value read inside one is undefined; cel-pixel's intensity
// comes from the light UBO, so its band edges are not what the shader draws without the
// instrumentation. (cel's comes from a varying and stays exact.)
std::string bandAntialiasingUntestable(Shading shading);

}  // namespace celvk::test

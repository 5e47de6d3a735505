// Faults and bookkeeping checked in-process on lavapipe: a texture beyond the device's
// maxImageDimension2D is refused with one line before any Vulkan call; the live-object
// counts of core/live_objects.h return to where they were once a scene, renderer and frame
// loop are gone; and GPU-assisted validation really is accepted by the layer on this device.
#include <cstdlib>

#include <gtest/gtest.h>

#include "engine/core/check.h"
#include "engine/core/live_objects.h"
#include "engine/render/frame_loop.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/gpu_texture.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"

namespace celvk::test {
namespace {

class DeviceLimitsTest : public GpuTest {};

TEST_F(DeviceLimitsTest, TextureWiderThanTheDeviceAllows) {
  const uint32_t limit = gpu().context.properties().limits.maxImageDimension2D;
  Texture texture;
  texture.name = "wide";
  texture.image.width = limit + 1;
  texture.image.height = 1;
  texture.image.pixels.assign(std::size_t(limit + 1) * 4, 255);
  const LiveObjectCounts before = liveObjectCounts();
  try {
    uploadTexture(gpu().context, texture);
    FAIL() << "a " << limit + 1 << "x1 texture was uploaded";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'wide'"), std::string::npos) << message;
    EXPECT_NE(message.find(std::to_string(limit + 1) + "x1"), std::string::npos) << message;
    EXPECT_NE(message.find("device's " + std::to_string(limit)), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_EQ(liveObjectCounts(), before) << "the refused texture left Vulkan objects behind";
}

TEST_F(DeviceLimitsTest, LiveObjectCountsReturnAfterAFrameLoop) {
  Context& context = gpu().context;
  // The shared pipelines are made on first use and kept for the binary's other tests: the
  // one this loop draws (cel, normal-depth for the outline, one light) is made first.
  ASSERT_NE(gpu().pipelines.pipeline(Shading::Cel, true, false, 1), VK_NULL_HANDLE);
  const LiveObjectCounts before = liveObjectCounts();
  {
    Scene scene = makeSingleModelScene(*makeBuiltinMesh("torus"), Material{}, Light{});
    GpuScene gpuScene(context, gpu().pipelines, scene, kFramesInFlight);
    Renderer renderer(context, gpu().pipelines, {48, 32});
    FrameLoop loop(context, kFramesInFlight);
    const LiveObjectCounts during = liveObjectCounts();
    EXPECT_GT(during.handles, before.handles);
    EXPECT_GT(during.allocations, before.allocations);
    EXPECT_GT(during.allocatedBytes, before.allocatedBytes);
    FrameSettings settings;
    settings.outline.enabled = true;
    const FrameLoopResult result =
        loop.run(renderer, gpuScene, scene, settings, {.measuredFrames = 3});
    EXPECT_EQ(result.image.width, 48u);
  }
  EXPECT_EQ(liveObjectCounts(), before);
}

// Properties as the layer reports them: with GPU-AV's reserved slot the layer lowers
// maxBoundDescriptorSets by one, which shows that it took GPU-assisted validation on.
TEST(GpuAssistedValidationTest, TheLayerAcceptsItOnThisDevice) {
  ContextOptions plainOptions = testContextOptions();
  ContextOptions gpuAvOptions = plainOptions;
  gpuAvOptions.gpuAssistedValidation = true;
  const Context withGpuAv(gpuAvOptions);
  ASSERT_TRUE(withGpuAv.gpuAssistedValidationEnabled());
  const uint32_t reported = withGpuAv.properties().limits.maxBoundDescriptorSets;
  uint32_t real = 0;
  {
    ContextOptions noLayer = plainOptions;
    noLayer.validation = false;
    const Context plain(noLayer);
    EXPECT_FALSE(plain.gpuAssistedValidationEnabled());
    real = plain.properties().limits.maxBoundDescriptorSets;
  }
  EXPECT_EQ(reported + 1, real) << "GPU-AV did not reserve its descriptor set slot";
  EXPECT_EQ(withGpuAv.validationCounters().total(), 0u);
}

// Under the gpu-av label (CELVK_GPU_AV=1) every context of the suite must have it on.
TEST(GpuAssistedValidationTest, EnvironmentTurnsItOnForTheSuite) {
  const char* value = std::getenv("CELVK_GPU_AV");
  if (!value || std::string(value) != "1") GTEST_SKIP() << "CELVK_GPU_AV=1 is not set";
  EXPECT_TRUE(gpu().context.gpuAssistedValidationEnabled());
}

}  // namespace
}  // namespace celvk::test

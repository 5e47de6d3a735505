// The frame loop and its GPU timestamps on lavapipe, under the validation layer with
// synchronization validation (the fixture fails on any message): frames in flight render
// the golden picture, timestamps increase within a frame, pass times are positive and add
// up to no more than the frame. No test asserts a duration.
#include <gtest/gtest.h>

#include "render/frame_loop.h"
#include "render/gpu_scene.h"
#include "render/renderer.h"
#include "scene/builtin_meshes.h"
#include "scene/builtin_scene.h"
#include "support/gpu_environment.h"
#include "support/image_compare.h"

namespace celvk::test {
namespace {

// The golden test's sphere-cel set-up, so the loop's last frame can be compared with it.
struct SphereScene {
  SphereScene()
      : scene(makeScene()), gpuScene(gpu().context, gpu().pipelines, scene, kFramesInFlight) {}
  static Scene makeScene() {
    Material material;
    material.diffuse = {0.25f, 0.55f, 0.9f};
    Light light;
    light.position = {2.0f, 2.0f, 3.0f};
    Scene scene = makeSingleModelScene(*makeBuiltinMesh("sphere"), material, light);
    scene.background = {0.05f, 0.05f, 0.08f};
    return scene;
  }
  Scene scene;
  GpuScene gpuScene;
};

const PassTime& timeOf(const FrameTimes& frame, Pass pass) {
  const std::optional<PassTime>& time = frame.gpu[static_cast<std::size_t>(pass)];
  EXPECT_TRUE(time.has_value()) << passName(pass) << " was not timed";
  static const PassTime kNone{};
  return time ? *time : kNone;
}

class ProfilerTest : public GpuTest {};

TEST_F(ProfilerTest, DeviceHasTimestamps) {
  const GpuProfiler profiler(gpu().context, kFramesInFlight);
  ASSERT_TRUE(profiler.enabled()) << profiler.disabledReason();
  EXPECT_GT(profiler.support().validBits, 0u);
  EXPECT_GT(profiler.support().periodNs, 0.0f);
}

TEST_F(ProfilerTest, FramesInFlightRenderTheGoldenPicture) {
  SphereScene sphere;
  Renderer renderer(gpu().context, gpu().pipelines, {256, 256});
  FrameLoop loop(gpu().context, kFramesInFlight);
  const FrameLoopResult result =
      loop.run(renderer, sphere.gpuScene, sphere.scene, {.shading = Shading::Cel, .levels = 4},
               {.warmupFrames = 1, .measuredFrames = 4, .readback = Readback::EveryFrame});
  EXPECT_EQ(result.frames.size(), 4u) << "warm-up frames must be left out";
  const ::testing::AssertionResult golden = matchesGolden("sphere-cel", result.image);
  std::cout << golden.message() << "\n";
  EXPECT_TRUE(golden);
}

TEST_F(ProfilerTest, TimestampsIncreaseAndPassesFitInTheFrame) {
  SphereScene sphere;
  Renderer renderer(gpu().context, gpu().pipelines, {128, 96});
  FrameLoop loop(gpu().context, kFramesInFlight);
  ASSERT_TRUE(loop.profiler().enabled()) << loop.profiler().disabledReason();
  const FrameLoopResult result =
      loop.run(renderer, sphere.gpuScene, sphere.scene, {.shading = Shading::Phong, .levels = 3},
               {.warmupFrames = 2, .measuredFrames = 6, .readback = Readback::EveryFrame});
  ASSERT_EQ(result.frames.size(), 6u);
  EXPECT_EQ(loop.profiler().unavailable(), 0u) << "results read after the fence were not ready";
  const std::uint32_t bits = loop.profiler().support().validBits;
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const FrameTimes& frame = result.frames[i];
    const PassTime& whole = timeOf(frame, Pass::Frame);
    const PassTime& scene = timeOf(frame, Pass::Scene);
    const PassTime& readback = timeOf(frame, Pass::Readback);
    // Order within the frame, as ticks since the frame began (so a wrap cannot fool it).
    auto since = [&](std::uint64_t ticks) { return timestampTicks(whole.beginTicks, ticks, bits); };
    EXPECT_LE(since(scene.beginTicks), since(scene.endTicks));
    EXPECT_LE(since(scene.endTicks), since(readback.beginTicks));
    EXPECT_LE(since(readback.beginTicks), since(readback.endTicks));
    EXPECT_LE(since(readback.endTicks), since(whole.endTicks));
    EXPECT_GT(scene.milliseconds, 0.0);
    EXPECT_GT(readback.milliseconds, 0.0);
    EXPECT_GT(whole.milliseconds, 0.0);
    EXPECT_LE(scene.milliseconds + readback.milliseconds, whole.milliseconds);
    EXPECT_GE(frame.cpuMilliseconds, 0.0);
  }
}

TEST_F(ProfilerTest, ReadbackIsTimedOnlyWhereItRuns) {
  SphereScene sphere;
  Renderer renderer(gpu().context, gpu().pipelines, {64, 64});
  FrameLoop loop(gpu().context, kFramesInFlight);
  const FrameLoopResult none =
      loop.run(renderer, sphere.gpuScene, sphere.scene, {.shading = Shading::Flat},
               {.measuredFrames = 3, .readback = Readback::None});
  for (const FrameTimes& frame : none.frames) {
    EXPECT_TRUE(frame.gpu[std::size_t(Pass::Scene)]);
    EXPECT_FALSE(frame.gpu[std::size_t(Pass::Readback)]);
  }
  EXPECT_TRUE(none.image.pixels.empty());

  const FrameLoopResult last =
      loop.run(renderer, sphere.gpuScene, sphere.scene, {.shading = Shading::Flat},
               {.measuredFrames = 3, .readback = Readback::LastFrame});
  EXPECT_FALSE(last.frames[0].gpu[std::size_t(Pass::Readback)]);
  EXPECT_TRUE(last.frames[2].gpu[std::size_t(Pass::Readback)]);
  EXPECT_EQ(last.image.width, 64u);

  const std::vector<TimingSeries> series = timingSeries(last.frames);
  ASSERT_EQ(series.size(), 4u);  // frame, scene, readback, cpu
  EXPECT_EQ(series[0].name, "frame");
  EXPECT_EQ(series[0].summary.count, 3u);
  EXPECT_EQ(series[2].name, "readback");
  EXPECT_EQ(series[2].summary.count, 1u);
  EXPECT_EQ(series[3].name, "cpu");
  EXPECT_EQ(series[3].clock, "cpu");
}

TEST_F(ProfilerTest, WithoutTimestampsTheProfilerIsOffAndFramesStillRender) {
  SphereScene sphere;
  Renderer renderer(gpu().context, gpu().pipelines, {64, 64});
  FrameLoop loop(gpu().context, kFramesInFlight, TimestampSupport{.validBits = 0});
  EXPECT_FALSE(loop.profiler().enabled());
  const std::string reason = loop.profiler().disabledReason();
  EXPECT_NE(reason.find("timestampValidBits = 0"), std::string::npos) << reason;
  EXPECT_EQ(reason.find('\n'), std::string::npos) << reason;
  const FrameLoopResult result =
      loop.run(renderer, sphere.gpuScene, sphere.scene, {.shading = Shading::Cel},
               {.measuredFrames = 3, .readback = Readback::LastFrame});
  for (const FrameTimes& frame : result.frames)
    for (const std::optional<PassTime>& time : frame.gpu) EXPECT_FALSE(time);
  const std::vector<TimingSeries> series = timingSeries(result.frames);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].name, "cpu");
  EXPECT_EQ(result.image.width, 64u);
}

TEST_F(ProfilerTest, OneFrameInFlightWorksToo) {
  SphereScene sphere;
  Renderer renderer(gpu().context, gpu().pipelines, {64, 64});
  FrameLoop loop(gpu().context, 1);
  const FrameLoopResult result =
      loop.run(renderer, sphere.gpuScene, sphere.scene, {.shading = Shading::Gouraud},
               {.measuredFrames = 3, .readback = Readback::EveryFrame});
  EXPECT_EQ(result.frames.size(), 3u);
  EXPECT_TRUE(result.frames[2].gpu[std::size_t(Pass::Frame)]);
}

}  // namespace
}  // namespace celvk::test

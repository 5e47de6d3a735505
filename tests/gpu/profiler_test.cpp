// The frame loop and its GPU timestamps on lavapipe, under the validation layer with
// synchronization validation (the fixture fails on any message): frames in flight render
// the golden picture, timestamps increase within a frame, pass times are positive and add
// up to no more than the frame. No test asserts a duration.
#include <gtest/gtest.h>

#include "engine/core/check.h"
#include "engine/render/frame_loop.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"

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

// The passes of every measured frame, in recording order, must be ordered, disjoint,
// positive and inside the frame.
void expectOrderedPasses(const FrameLoop& loop, const FrameLoopResult& result,
                         const std::vector<Pass>& passes) {
  EXPECT_EQ(loop.profiler().unavailable(), 0u) << "results read after the fence were not ready";
  const std::uint32_t bits = loop.profiler().support().validBits;
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const FrameTimes& frame = result.frames[i];
    const PassTime& whole = timeOf(frame, Pass::Frame);
    // Order within the frame, as ticks since the frame began (so a wrap cannot fool it).
    auto since = [&](std::uint64_t ticks) { return timestampTicks(whole.beginTicks, ticks, bits); };
    std::uint64_t previousEnd = 0;
    double sum = 0.0;
    for (const Pass pass : passes) {
      SCOPED_TRACE(std::string(passName(pass)));
      const PassTime& time = timeOf(frame, pass);
      EXPECT_LE(previousEnd, since(time.beginTicks));
      EXPECT_LE(since(time.beginTicks), since(time.endTicks));
      EXPECT_GT(time.milliseconds, 0.0);
      previousEnd = since(time.endTicks);
      sum += time.milliseconds;
    }
    EXPECT_LE(previousEnd, since(whole.endTicks));
    EXPECT_GT(whole.milliseconds, 0.0);
    EXPECT_LE(sum, whole.milliseconds) << "the passes add up to more than the frame";
    EXPECT_GE(frame.cpuMilliseconds, 0.0);
    EXPECT_TRUE(frame.intervalMilliseconds) << "warm-up frames precede, so every interval exists";
  }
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
  expectOrderedPasses(loop, result, {Pass::Scene, Pass::Readback});
  for (const FrameTimes& frame : result.frames)
    EXPECT_FALSE(frame.gpu[std::size_t(Pass::Outline)]) << "the outline is off";
}

TEST_F(ProfilerTest, TheOutlinePassIsTimedBetweenSceneAndReadback) {
  SphereScene sphere;
  Renderer renderer(gpu().context, gpu().pipelines, {128, 96});
  FrameLoop loop(gpu().context, kFramesInFlight);
  FrameSettings settings{.shading = Shading::Cel, .levels = 4};
  settings.outline.enabled = true;
  const FrameLoopResult result =
      loop.run(renderer, sphere.gpuScene, sphere.scene, settings,
               {.warmupFrames = 1, .measuredFrames = 4, .readback = Readback::EveryFrame});
  expectOrderedPasses(loop, result, {Pass::Scene, Pass::Outline, Pass::Readback});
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
  ASSERT_EQ(series.size(), 5u);  // frame, scene, readback, cpu, interval
  EXPECT_EQ(series[0].name, "frame");
  EXPECT_EQ(series[0].summary.count, 3u);
  EXPECT_EQ(series[2].name, "readback");
  EXPECT_EQ(series[2].summary.count, 1u);
  EXPECT_EQ(series[3].name, "cpu");
  EXPECT_EQ(series[3].clock, "cpu");
  EXPECT_EQ(series[4].name, "interval");
  EXPECT_EQ(series[4].summary.count, 2u) << "the first frame of a run has no previous fence";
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
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].name, "cpu");
  EXPECT_EQ(series[1].name, "interval");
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

TEST_F(ProfilerTest, TooFewSceneSlotsForTheFramesInFlightIsAClearError) {
  const Scene scene = SphereScene::makeScene();
  GpuScene oneSlot(gpu().context, gpu().pipelines, scene, 1);
  EXPECT_EQ(oneSlot.frameSlots(), 1u);
  Renderer renderer(gpu().context, gpu().pipelines, {32, 32});
  FrameLoop loop(gpu().context, 2);
  try {
    loop.run(renderer, oneSlot, scene, {}, {.measuredFrames = 2});
    FAIL() << "no error";
  } catch (const celvk::Error& error) {
    EXPECT_NE(std::string(error.what()).find("1 frame slot(s) for 2 frames in flight"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace celvk::test

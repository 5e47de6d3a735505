// PipelineBuild::Background, which celvk-demo uses so that no key stalls a frame: the
// worker builds what ready() asks for (first) and what prefetch() queues (after), the
// pipelines it builds draw the same pictures as those built on first use, a reload is
// swapped in only once built, and destruction with work queued stops the worker cleanly.
#include <chrono>
#include <thread>

#include "engine/core/shader_module.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"

namespace celvk::test {
namespace {

using Clock = std::chrono::steady_clock;

class BackgroundPipelinesTest : public GpuTest {};

// Asks until ready; a bound far above a pipeline's build time (tens of milliseconds on
// lavapipe, a few hundred under ASan) so that a worker that never builds fails the test.
bool becomesReady(const ShadingPipelines& pipelines, std::span<const PipelineKey> keys) {
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(60);
  while (!pipelines.ready(keys)) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

Scene knotScene() {
  std::optional<Mesh> mesh = makeBuiltinMesh("knot", 0);
  Material material{};
  material.diffuse = {0.9f, 0.4f, 0.2f};
  return makeSingleModelScene(std::move(*mesh), material, Light{});
}

TEST_F(BackgroundPipelinesTest, WorkerBuildsWhatIsAskedForAndItDrawsTheSamePicture) {
  GpuEnvironment& environment = gpu();
  const ShadingPipelines background(environment.context, resolveShaderDirectory(), {}, true, {},
                                    PipelineBuild::Background);
  EXPECT_EQ(background.builtCount(), 0u) << "nothing is built before it is asked for";

  const Scene scene = knotScene();
  GpuScene gpuScene(environment.context, background, scene);
  GpuScene referenceScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, background, {128, 96});
  Renderer reference(environment.context, environment.pipelines, {128, 96});
  const FrameSettings shade{
      .shading = Shading::Cel,
      .outline = {.enabled = true, .mode = OutlineMode::Sobel},
      .toon = {.shade = {.enabled = true, .color = {0.3f, 0.1f, 0.4f}}},
  };
  gpuScene.updateFrame(0, scene, 128.0f / 96.0f, shade.levels, shade.toon, shade.shadows,
                       shade.objects);
  const std::vector<PipelineKey> keys = renderer.pipelineKeys(gpuScene, 0, shade);
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_TRUE(keys.front().normalDepth && keys.front().oneLight);
  EXPECT_NE(keys.front().toonFeatures, 0u) << "the shade colour is a toon variant";
  ASSERT_TRUE(becomesReady(background, keys));
  EXPECT_EQ(background.builtCount(), 1u) << "only what was asked for";
  const VkPipeline built = background.pipeline(keys.front());
  EXPECT_EQ(background.pipeline(keys.front()), built) << "built once, kept";

  const RgbaImage drawn = renderer.renderToImage(gpuScene, scene, shade);
  const RgbaImage expected = reference.renderToImage(referenceScene, scene, shade);
  EXPECT_EQ(compareImages(drawn, expected, 0).differingPixels, 0u);
}

TEST_F(BackgroundPipelinesTest, PrefetchedKeysAreBuiltAndAOneLightKeyDrawsWithItsAnyCountSibling) {
  GpuEnvironment& environment = gpu();
  const ShadingPipelines background(environment.context, resolveShaderDirectory(), {}, false, {},
                                    PipelineBuild::Background);
  std::vector<PipelineKey> keys;
  for (const ShadingInfo& info : kShadings)
    keys.push_back(ShadingPipelines::key(info.shading, false, false, MAX_LIGHTS));
  background.prefetch(keys);
  ASSERT_TRUE(becomesReady(background, keys));
  EXPECT_EQ(background.queuedCount(), 0u);
  EXPECT_EQ(background.builtCount(), keys.size());

  // The one-light cel pipeline is not built, but its any-count sibling draws the same
  // pixels: ready at once, and asked of the worker meanwhile.
  const PipelineKey oneLight = ShadingPipelines::key(Shading::Cel, false, false, 1);
  ASSERT_TRUE(oneLight.oneLight);
  const std::array<PipelineKey, 1> asked{oneLight};
  EXPECT_TRUE(background.ready(asked));
  EXPECT_EQ(background.pipeline(oneLight),
            background.pipeline(ShadingPipelines::key(Shading::Cel, false, false, MAX_LIGHTS)));
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(60);
  while (background.builtCount() < keys.size() + 1 && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(background.builtCount(), keys.size() + 1) << "the one-light pipeline follows";
}

// A reload is a job on the worker: stopping the worker runs it first, so finishRebuild()
// returns the swapped pipelines instead of waiting for ever.
TEST_F(BackgroundPipelinesTest, AReloadQueuedWhenTheWorkerStopsStillFinishes) {
  GpuEnvironment& environment = gpu();
  ShadingPipelines background(environment.context, resolveShaderDirectory(), {}, false, {},
                              PipelineBuild::Background);
  const std::array<PipelineKey, 1> flat{ShadingPipelines::key(Shading::Flat)};
  ASSERT_TRUE(becomesReady(background, flat));
  background.beginRebuild(environment.context, resolveShaderDirectory(), {"flat.frag.spv"});
  EXPECT_TRUE(background.rebuilding());
  background.stopBackgroundBuilds();
  std::optional<std::vector<PipelineHandle>> retired = background.finishRebuild();
  ASSERT_TRUE(retired);
  EXPECT_EQ(retired->size(), 1u);
  EXPECT_FALSE(background.rebuilding());
  EXPECT_TRUE(background.ready(flat)) << "without a worker, pipeline() builds what is missing";
}

TEST_F(BackgroundPipelinesTest, DestroyingWithWorkQueuedStopsTheWorker) {
  GpuEnvironment& environment = gpu();
  const Clock::time_point start = Clock::now();
  {
    const ShadingPipelines background(environment.context, resolveShaderDirectory(), {}, true, {},
                                      PipelineBuild::Background);
    std::vector<PipelineKey> keys;
    for (const bool wireframe : {false, true})
      for (const bool normalDepth : {false, true})
        for (const ShadingInfo& info : kShadings)
          keys.push_back(ShadingPipelines::key(info.shading, normalDepth, wireframe));
    background.prefetch(keys);
    EXPECT_GT(background.queuedCount(), 0u);
  }
  // The worker finishes the pipeline it is on and drops the rest: far less than building
  // the 24 queued (a second or more here, several under ASan).
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 5.0);
}

}  // namespace
}  // namespace celvk::test

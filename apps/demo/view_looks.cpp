#include "apps/demo/view_looks.h"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/shading.h"
#include "engine/scene/toon.h"

namespace celvk {
namespace {

// What a key asks for that needs other pipelines, for the line that says they are built.
std::string describeLook(const PipelineKey& key) {
  std::string look(shadingName(key.shading));
  if (takesToonOptions(key.shading) && key.toonFeatures != 0)
    look += " " + toonFeatureNames(key.toonFeatures);
  if (key.normalDepth) look += ", Sobel outline";
  if (key.wireframe) look += ", wireframe";
  if (key.shadows) look += ", shadows";
  if (!key.oneLight && readsLights(key.shading)) look += ", several lights";
  return look;
}

}  // namespace

// A look whose pipelines are not built yet (a toon, outline, wireframe or pipeline key, a
// second light, shadows) is asked of the pipeline worker, first in its queue, and the view
// keeps the pipeline-related settings it last drew until they are built. Only a view's
// first frame ever (the demo's first, the first split view's left view) waits, for its own
// one or two pipelines; a view opened again starts from the look it last drew.
FrameSettings ViewLooks::drawable(std::size_t index, const FrameSettings& wanted,
                                  const Renderer& renderer, const GpuScene& scene,
                                  std::uint32_t slot, const ShadingPipelines& pipelines) {
  Look& shown = views_[index];
  const std::vector<PipelineKey> keys = renderer.pipelineKeys(scene, slot, wanted);
  if (!shown.drawn || pipelines.ready(keys)) {
    // Said once the look waited for is drawn; a key that went back to a built look before
    // (pressed twice in quick succession) ends the wait without a word.
    if (shown.waitingSince && shown.awaited == keys.front()) {
      std::printf(
          "celvk-demo: built the pipelines for %s in %.2f s; %llu frames showed the "
          "previous look meanwhile\n",
          describeLook(keys.front()).c_str(),
          std::chrono::duration<double>(Clock::now() - *shown.waitingSince).count(),
          static_cast<unsigned long long>(shown.framesBehind));
      std::fflush(stdout);
    }
    if (shown.waitingSince) changed_ = true;
    shown.waitingSince.reset();
    shown.awaited.reset();
    shown.drawn = wanted;
    return wanted;
  }
  FrameSettings previous = wanted;  // M, colours, thresholds and objects as asked
  previous.shading = shown.drawn->shading;
  previous.outline = shown.drawn->outline;
  previous.toon = shown.drawn->toon;
  previous.shadows = shown.drawn->shadows;
  previous.wireframe = shown.drawn->wireframe;
  // The look before needs a pipeline the worker has not built either (a light added
  // while its any-count variant builds): drawn as asked, built now, the one stall left.
  if (!pipelines.ready(renderer.pipelineKeys(scene, slot, previous))) {
    shown.waitingSince.reset();
    shown.awaited.reset();
    shown.drawn = wanted;
    return wanted;
  }
  if (!shown.waitingSince || shown.awaited != keys.front()) {
    shown.waitingSince = Clock::now();
    shown.awaited = keys.front();
    shown.framesBehind = 0;
    changed_ = true;
  }
  ++shown.framesBehind;
  behind_ = true;
  return previous;
}

}  // namespace celvk

// Descriptor-set layouts (set 0 per frame, set 1 per material), the push-constant range,
// and one graphics pipeline per Shading for dynamic rendering into the scene targets.
#include "engine/render/shading_pipelines.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <string>
#include <thread>
#include <utility>

#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/shader_module.h"
#include "engine/render/gpu_layout.h"
#include "engine/render/graphics_pipeline.h"
#include "engine/scene/toon.h"

namespace celvk {
namespace {

struct StageFiles {
  const char* vertex;
  const char* fragment;
  bool lit;  // reads the lights: also built with LIGHT_SLOTS = 1, and with shadows
  // Which stage reads the shadow maps in the shadow variant: its ".shadows" build
  // (shaders/CMakeLists.txt) replaces the plain one.
  bool vertexShadows;
  bool fragmentShadows;
};

// Indexed by Shading; the file names are the build's outputs for the shaders/ sources.
constexpr std::array<StageFiles, kShadings.size()> kStageFiles{{
    {"mesh.vert.spv", "flat.frag.spv", false, false, false},
    {"gouraud.vert.spv", "gouraud.frag.spv", true, true, false},
    {"mesh.vert.spv", "phong.frag.spv", true, false, true},
    {"cel.vert.spv", "cel.frag.spv", true, true, true},
    {"cel_vertex.vert.spv", "textured_color.frag.spv", true, true, false},
    {"mesh.vert.spv", "cel_pixel.frag.spv", true, false, true},
}};

constexpr const char* kShadowCasterVertex = "shadow.vert.spv";
constexpr const char* kShadowCutOutVertex = "shadow.vert.cut-out.spv";
constexpr const char* kShadowCutOutFragment = "shadow_cut_out.frag.spv";

// "x.spv" -> "x.SUFFIX.spv".
std::string withSuffix(std::string file, const char* suffix) {
  file.insert(file.size() - 4, suffix);
  return file;
}

std::string vertexFile(const StageFiles& files, bool shadows) {
  return shadows && files.vertexShadows ? withSuffix(files.vertex, ".shadows") : files.vertex;
}

// "x.frag.spv" -> "x.frag.normal-depth.spv": the build's second variant, which also writes
// the outline pass's normal-depth target; ".shadows" after it for the shadow variant.
std::string fragmentFile(const StageFiles& files, bool normalDepth, bool shadows) {
  std::string fragment = files.fragment;
  if (normalDepth) fragment = withSuffix(fragment, ".normal-depth");
  if (shadows && files.fragmentShadows) fragment = withSuffix(fragment, ".shadows");
  return fragment;
}

constexpr std::array<VkVertexInputAttributeDescription, 5> kVertexAttributes{
    meshVertexAttribute(LOCATION_POSITION), meshVertexAttribute(LOCATION_NORMAL),
    meshVertexAttribute(LOCATION_TEXCOORD), meshVertexAttribute(LOCATION_COLOR),
    meshVertexAttribute(LOCATION_MATERIAL)};

DescriptorSetLayoutHandle createSetLayout(
    VkDevice device, std::initializer_list<VkDescriptorSetLayoutBinding> bindings) {
  const VkDescriptorSetLayoutCreateInfo layoutInfo{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
      .bindingCount = static_cast<uint32_t>(bindings.size()),
      .pBindings = bindings.begin()};
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &layoutInfo, nullptr, &layout));
  return DescriptorSetLayoutHandle(device, layout);
}

}  // namespace

ShadingPipelines::ShadingPipelines(const Context& context,
                                   const std::filesystem::path& shaderDirectory,
                                   TargetFormats formats, bool wireframe,
                                   std::vector<uint32_t> toonVariants, PipelineBuild when)
    : formats_(formats),
      cache_(context.pipelineCache()),
      device_(context.device()),
      shaderDirectory_(shaderDirectory),
      build_(when),
      hasWireframe_(wireframe),
      outline_(context, shaderDirectory, formats.color) {
  VkDevice device = context.device();
  if (wireframe && !context.wireframeSupported())
    throw Error("the device cannot draw wireframes (no fillModeNonSolid feature)");
  constexpr VkShaderStageFlags kBothStages =
      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  constexpr VkDescriptorType kSampler = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  frameSetLayout_ = createSetLayout(device, {{.binding = BINDING_FRAME_UNIFORMS,
                                              .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                              .descriptorCount = 1,
                                              .stageFlags = kBothStages},
                                             {.binding = BINDING_LIGHTS,
                                              .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                              .descriptorCount = 1,
                                              .stageFlags = kBothStages},
                                             {.binding = BINDING_TOON_RAMP,
                                              .descriptorType = kSampler,
                                              .descriptorCount = 1,
                                              .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT},
                                             {.binding = BINDING_TOON_XTOON,
                                              .descriptorType = kSampler,
                                              .descriptorCount = 1,
                                              .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT},
                                             {.binding = BINDING_SHADOWS,
                                              .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                              .descriptorCount = 1,
                                              .stageFlags = kBothStages}});
  shadowSetLayout_ = createSetLayout(device, {{.binding = BINDING_SHADOW_MAP,
                                               .descriptorType = kSampler,
                                               .descriptorCount = 1,
                                               .stageFlags = kBothStages}});
  materialSetLayout_ =
      createSetLayout(device, {{.binding = BINDING_MATERIALS,
                                .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                .descriptorCount = 1,
                                .stageFlags = kBothStages},
                               // Both stages: the hull reads the outline width texture.
                               {.binding = BINDING_MATERIAL_TEXTURES,
                                .descriptorType = kSampler,
                                .descriptorCount = MATERIAL_TEXTURE_COUNT,
                                .stageFlags = kBothStages},
                               {.binding = BINDING_TOON_MATERIALS,
                                .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                .descriptorCount = 1,
                                .stageFlags = kBothStages},
                               {.binding = BINDING_TEXTURE_SET,
                                .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                .descriptorCount = 1,
                                .stageFlags = kBothStages}});

  std::array<VkDescriptorSetLayout, 3> setLayouts{};
  setLayouts[SET_FRAME] = frameSetLayout_.get();
  setLayouts[SET_MATERIAL] = materialSetLayout_.get();
  setLayouts[SET_SHADOW] = shadowSetLayout_.get();
  const VkPushConstantRange pushRange{
      .stageFlags = VK_SHADER_STAGE_VERTEX_BIT, .offset = 0, .size = sizeof(gpu::DrawConstants)};
  layout_ = createPipelineLayout(device, setLayouts, pushRange);
  const VkPushConstantRange shadowPushRange{
      .stageFlags = VK_SHADER_STAGE_VERTEX_BIT, .offset = 0, .size = sizeof(gpu::ShadowConstants)};
  shadowCasterLayout_ = createPipelineLayout(device, {}, shadowPushRange);
  // Set SET_FRAME for the clock of MToon's UV animation, which moves the cut-out too.
  const std::array<VkDescriptorSetLayout, 2> cutOutSets{frameSetLayout_.get(),
                                                        materialSetLayout_.get()};
  shadowCutOutLayout_ = createPipelineLayout(device, cutOutSets, shadowPushRange);
  hullOutline_ = HullOutlinePipelines(context, shaderDirectory, formats_.color, formats_.depth,
                                      frameSetLayout_.get(), materialSetLayout_.get());

  loadModules(shaderDirectory, false);
  if (build_ != PipelineBuild::UpFront) loadModules(shaderDirectory, true);
  hasShadows_ = build_ != PipelineBuild::UpFront;
  if (build_ == PipelineBuild::Background) worker_ = std::make_unique<Worker>(*this);
  if (build_ != PipelineBuild::UpFront) return;
  std::vector<uint32_t> masks{0};
  for (const uint32_t mask : toonVariants)
    if (std::find(masks.begin(), masks.end(), mask) == masks.end()) masks.push_back(mask);
  upFrontToonMasks_ = masks;
  for (const bool lines : {false, true}) {
    if (lines && !hasWireframe_) break;
    for (const bool normalDepth : {false, true})
      for (const ShadingInfo& info : kShadings)
        for (const uint32_t mask : masks) {
          if (mask != 0 && !takesToonOptions(info.shading)) break;
          for (const uint32_t lights : {uint32_t(MAX_LIGHTS), 1u}) {
            const PipelineKey built = key(info.shading, normalDepth, lines, lights, mask);
            if (!pipelines_.contains(built)) pipelines_.emplace(built, create(built));
          }
        }
  }
}

ShadingPipelines::~ShadingPipelines() = default;

void ShadingPipelines::loadModules(const std::filesystem::path& shaderDirectory, bool shadows) {
  // Into a copy first: a missing or corrupt file leaves the set as it was.
  std::map<std::string, std::shared_ptr<const ShaderModuleHandle>> modules;
  auto load = [&](const std::string& file) {
    if (!modules.contains(file))
      modules.emplace(file, std::make_shared<const ShaderModuleHandle>(
                                createShaderModule(device_, shaderDirectory / file)));
  };
  for (const StageFiles& files : kStageFiles) {
    if (shadows && !files.lit) continue;
    load(vertexFile(files, shadows));
    for (const bool normalDepth : {false, true}) load(fragmentFile(files, normalDepth, shadows));
  }
  if (shadows)
    for (const char* file : {kShadowCasterVertex, kShadowCutOutVertex, kShadowCutOutFragment})
      load(file);
  const std::lock_guard lock(mutex_);
  modules.merge(modules_);  // files already loaded keep their modules
  modules_ = std::move(modules);
}

PipelineKey ShadingPipelines::key(Shading shading, bool normalDepth, bool wireframe,
                                  uint32_t lightCount, uint32_t toonFeatures, bool shadows,
                                  uint32_t textureSamples) {
  const bool lit = kStageFiles[static_cast<std::size_t>(shading)].lit;
  return {.shading = shading,
          .normalDepth = normalDepth,
          .wireframe = wireframe,
          .oneLight = lit && lightCount <= 1,
          .shadows = lit && shadows,  // flat reads no light, so it draws no shadow either
          .toonFeatures = takesToonOptions(shading) ? toonFeatures : 0,
          .textureSamples = textureSamples};
}

bool ShadingPipelines::usesAny(const PipelineKey& key, const std::set<std::string>& files) const {
  if (key.shadowCaster)
    return key.cutOut ? files.contains(kShadowCutOutVertex) || files.contains(kShadowCutOutFragment)
                      : files.contains(kShadowCasterVertex);
  const StageFiles& stages = kStageFiles[static_cast<std::size_t>(key.shading)];
  return files.contains(vertexFile(stages, key.shadows)) ||
         files.contains(fragmentFile(stages, key.normalDepth, key.shadows));
}

void ShadingPipelines::checkBuildable(const PipelineKey& key) const {
  if (key.wireframe && !hasWireframe_)
    throw Error("wireframe pipelines were not built (ShadingPipelines(..., wireframe = true))");
  if ((key.shadows || key.shadowCaster) && !hasShadowVariants())
    throw Error("the shadow pipelines were not built (ShadingPipelines::addShadowVariants)");
  if (build_ == PipelineBuild::UpFront && !key.shadows && !key.shadowCaster &&
      std::find(upFrontToonMasks_.begin(), upFrontToonMasks_.end(), key.toonFeatures) ==
          upFrontToonMasks_.end())
    throw Error("the cel pipelines with toon options " + toonFeatureNames(key.toonFeatures) +
                " were not built (ShadingPipelines(..., toonVariants))");
}

PipelineHandle ShadingPipelines::create(const PipelineKey& key) const {
  std::shared_ptr<const ShaderModuleHandle> vertex, fragment;
  {
    const std::lock_guard lock(mutex_);
    if (key.shadowCaster) {
      vertex = modules_.at(key.cutOut ? kShadowCutOutVertex : kShadowCasterVertex);
      if (key.cutOut) fragment = modules_.at(kShadowCutOutFragment);
    } else {
      const StageFiles& files = kStageFiles[static_cast<std::size_t>(key.shading)];
      vertex = modules_.at(vertexFile(files, key.shadows));
      fragment = modules_.at(fragmentFile(files, key.normalDepth, key.shadows));
    }
  }
  return key.shadowCaster ? createShadowCasterPipeline(vertex->get(),
                                                       fragment ? fragment->get() : VK_NULL_HANDLE)
                          : createShadingPipeline(vertex->get(), fragment->get(), key);
}

VkPipeline ShadingPipelines::store(const PipelineKey& key, PipelineHandle pipeline) const {
  const std::lock_guard lock(mutex_);
  // Built twice (the worker and the recording thread at once): the first one stays.
  return pipelines_.try_emplace(key, std::move(pipeline)).first->second.get();
}

VkPipeline ShadingPipelines::pipeline(const PipelineKey& key) const {
  checkBuildable(key);
  {
    const std::lock_guard lock(mutex_);
    if (const auto built = pipelines_.find(key); built != pipelines_.end())
      return built->second.get();
    if (key.oneLight && build_ == PipelineBuild::Background) {
      PipelineKey anyCount = key;
      anyCount.oneLight = false;
      if (const auto built = pipelines_.find(anyCount); built != pipelines_.end())
        return built->second.get();
    }
  }
  return store(key, create(key));
}

// The worker: one thread, lowered in priority so the frames (recording, and lavapipe's
// rasterizer threads) come first on a machine with few cores. Keys asked for by a frame go
// to the front, prefetched ones to the back, a rebuild before either.
class ShadingPipelines::Worker {
 public:
  explicit Worker(const ShadingPipelines& owner) : owner_(owner), thread_([this] { loop(); }) {}
  ~Worker() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

  void ask(std::span<const PipelineKey> keys, bool urgent) {
    {
      const std::lock_guard lock(mutex_);
      for (const PipelineKey& key : keys) {
        const auto queued = std::find(queue_.begin(), queue_.end(), key);
        if (queued != queue_.end()) {
          if (!urgent) continue;
          queue_.erase(queued);
        }
        if (urgent)
          queue_.push_front(key);
        else
          queue_.push_back(key);
      }
    }
    wake_.notify_one();
  }
  void run(std::function<void()> job) {
    {
      const std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    wake_.notify_one();
  }
  std::size_t queued() const {
    const std::lock_guard lock(mutex_);
    return queue_.size() + jobs_.size() + (busy_ ? 1 : 0);
  }

 private:
  void loop() {
    // Nice 10 for this thread alone (Linux gives each thread its own nice value).
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return stop_ || !queue_.empty() || !jobs_.empty(); });
      // Stopping drops the queued keys (whoever asks again builds them on its own thread) but
      // runs the queued jobs: a reload's finishRebuild() waits for its job's `done`.
      if (stop_ && jobs_.empty()) return;
      busy_ = true;
      if (!jobs_.empty()) {  // a reload before any key
        std::function<void()> job = std::move(jobs_.front());
        jobs_.pop_front();
        lock.unlock();
        job();
      } else {
        const PipelineKey key = queue_.front();
        queue_.pop_front();
        lock.unlock();
        owner_.buildInBackground(key);
      }
      lock.lock();
      busy_ = false;
    }
  }

  const ShadingPipelines& owner_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<PipelineKey> queue_;
  std::deque<std::function<void()>> jobs_;
  bool busy_ = false;
  bool stop_ = false;
  std::thread thread_;  // last: starts once the rest is constructed
};

void ShadingPipelines::buildInBackground(const PipelineKey& key) const {
  {
    const std::lock_guard lock(mutex_);
    if (pipelines_.contains(key) || failed_.contains(key)) return;
  }
  try {
    checkBuildable(key);
    store(key, create(key));
  } catch (const std::exception&) {
    const std::lock_guard lock(mutex_);
    failed_.insert(key);
  }
}

bool ShadingPipelines::ready(std::span<const PipelineKey> keys) const {
  if (!worker_) return true;
  std::vector<PipelineKey> missing;
  bool drawable = true;
  {
    const std::lock_guard lock(mutex_);
    for (const PipelineKey& key : keys) {
      if (pipelines_.contains(key) || failed_.contains(key)) continue;
      missing.push_back(key);
      PipelineKey anyCount = key;
      anyCount.oneLight = false;
      // A one-light key draws with the any-count pipeline meanwhile (the same pixels).
      if (!key.oneLight || !pipelines_.contains(anyCount)) drawable = false;
    }
  }
  if (!missing.empty()) worker_->ask(missing, true);
  return drawable;
}

void ShadingPipelines::prefetch(std::span<const PipelineKey> keys) const {
  if (worker_) worker_->ask(keys, false);
}

void ShadingPipelines::stopBackgroundBuilds() {
  worker_.reset();
}

std::size_t ShadingPipelines::queuedCount() const {
  return worker_ ? worker_->queued() : 0;
}

std::size_t ShadingPipelines::builtCount() const {
  const std::lock_guard lock(mutex_);
  return pipelines_.size();
}

PipelineHandle ShadingPipelines::createShadowCasterPipeline(VkShaderModule vertex,
                                                            VkShaderModule cutOutFragment) const {
  // The cut-out build also reads what the alpha comes from.
  const std::array<VkVertexInputAttributeDescription, 4> attributes{
      meshVertexAttribute(LOCATION_POSITION), meshVertexAttribute(LOCATION_TEXCOORD),
      meshVertexAttribute(LOCATION_COLOR), meshVertexAttribute(LOCATION_MATERIAL)};
  const bool cutOut = cutOutFragment != VK_NULL_HANDLE;
  // Culling per object (GpuScene::drawShadowCasters): closed meshes cast with their back
  // faces, open ones with both; the biases keep lit faces from shadowing themselves.
  return createGraphicsPipeline(
      device_, {.vertexShader = vertex,
                .fragmentShader = cutOutFragment,
                .vertexBindings = {&kMeshVertexBinding, 1},
                .vertexAttributes = {attributes.data(), cutOut ? 4u : 1u},
                .cullMode = VK_CULL_MODE_NONE,
                .dynamicCulling = true,
                .depthTest = true,
                .depthWrite = true,
                .depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL,
                .dynamicDepthBias = true,
                .depthFormat = formats_.shadowDepth,
                .layout = cutOut ? shadowCutOutLayout_.get() : shadowCasterLayout_.get(),
                .cache = cache_});
}

bool ShadingPipelines::hasShadowVariants() const {
  const std::lock_guard lock(mutex_);
  return hasShadows_;
}

void ShadingPipelines::addShadowVariants(const std::filesystem::path& shaderDirectory) {
  if (hasShadowVariants()) return;
  loadModules(shaderDirectory, true);
  const std::lock_guard lock(mutex_);
  hasShadows_ = true;
}

PipelineHandle ShadingPipelines::createShadingPipeline(VkShaderModule vertex,
                                                       VkShaderModule fragment,
                                                       const PipelineKey& key) const {
  // LIGHT_SLOTS (lighting.glsl: 1 in the one-light variants), TOON_FEATURES (toon.glsl) and
  // TEXTURE_SAMPLES (common.glsl); both stages get all, and a stage that does not declare
  // one ignores it.
  struct SpecializationData {
    uint32_t lightSlots;
    uint32_t toonFeatures;
    uint32_t textureSamples;
  };
  const std::array<VkSpecializationMapEntry, 3> specializationEntries{{
      {.constantID = SPEC_LIGHT_SLOTS,
       .offset = offsetof(SpecializationData, lightSlots),
       .size = sizeof(uint32_t)},
      {.constantID = SPEC_TOON_FEATURES,
       .offset = offsetof(SpecializationData, toonFeatures),
       .size = sizeof(uint32_t)},
      {.constantID = SPEC_TEXTURE_SAMPLES,
       .offset = offsetof(SpecializationData, textureSamples),
       .size = sizeof(uint32_t)},
  }};
  const SpecializationData data{.lightSlots = key.oneLight ? 1u : uint32_t(MAX_LIGHTS),
                                .toonFeatures = key.toonFeatures,
                                .textureSamples = key.textureSamples};
  const VkSpecializationInfo specialization{.mapEntryCount = specializationEntries.size(),
                                            .pMapEntries = specializationEntries.data(),
                                            .dataSize = sizeof(data),
                                            .pData = &data};
  // Attachment 0: the shaded colour; attachment 1 (outline variants only): normal and depth.
  const std::array<VkFormat, 2> colorFormats{formats_.color, formats_.normalDepth};
  // BLEND: colour "over" what is behind (premultiplied by the fragment's alpha), alpha
  // accumulated the same way, so over the opaque background the PNG stays opaque.
  // Normal and depth are written as they are, so the Sobel outline draws its edges.
  const VkPipelineColorBlendAttachmentState over{
      .blendEnable = VK_TRUE,
      .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
      .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
      .colorBlendOp = VK_BLEND_OP_ADD,
      .srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
      .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
      .alphaBlendOp = VK_BLEND_OP_ADD,
      .colorWriteMask = kNoBlend.colorWriteMask};
  const std::array<VkPipelineColorBlendAttachmentState, 2> blending{over, kNoBlend};
  // Cull mode and front face are dynamic so the paper's clockwise/counter-clockwise toggle
  // needs no extra pipelines.
  return createGraphicsPipeline(
      device_, {.vertexShader = vertex,
                .fragmentShader = fragment,
                .specialization = &specialization,
                .vertexBindings = {&kMeshVertexBinding, 1},
                .vertexAttributes = kVertexAttributes,
                .polygonMode = key.wireframe ? VK_POLYGON_MODE_LINE : VK_POLYGON_MODE_FILL,
                .cullMode = VK_CULL_MODE_BACK_BIT,
                .dynamicCulling = true,
                .depthTest = true,
                .depthWrite = !key.blend,
                .colorFormats = {colorFormats.data(), key.normalDepth ? 2u : 1u},
                .depthFormat = formats_.depth,
                .blend = key.blend ? std::span<const VkPipelineColorBlendAttachmentState>(
                                         blending.data(), key.normalDepth ? 2u : 1u)
                                   : std::span<const VkPipelineColorBlendAttachmentState>(),
                .layout = layout_.get(),
                .cache = cache_});
}

// What a reload builds before anything is swapped.
struct ShadingPipelines::PendingRebuild {
  const Context* context = nullptr;
  std::filesystem::path directory;
  std::set<std::string> files;
  // The files' modules before the reload, put back when a pipeline fails.
  std::map<std::string, std::shared_ptr<const ShaderModuleHandle>> oldModules;
  std::map<PipelineKey, PipelineHandle> pipelines;
  std::optional<OutlinePipelines> outline;
  std::optional<HullOutlinePipelines> hullOutline;
  std::string error;
  std::atomic<bool> done{false};
};

void ShadingPipelines::beginRebuild(const Context& context,
                                    const std::filesystem::path& shaderDirectory,
                                    const std::set<std::string>& changedFiles) {
  if (rebuild_) throw Error("a shader reload is still building (finishRebuild first)");
  {
    // Keys that failed against the old files get another chance with the new ones.
    const std::lock_guard lock(mutex_);
    std::erase_if(failed_, [&](const PipelineKey& key) { return usesAny(key, changedFiles); });
  }
  auto rebuild = std::make_unique<PendingRebuild>();
  rebuild->context = &context;
  rebuild->directory = shaderDirectory;
  rebuild->files = changedFiles;
  std::map<std::string, std::shared_ptr<const ShaderModuleHandle>> loaded;
  {
    const std::lock_guard lock(mutex_);
    for (const auto& [file, module] : modules_)
      if (changedFiles.contains(file)) loaded.emplace(file, nullptr);
  }
  for (auto& [file, module] : loaded)  // a missing or corrupt file throws here
    module = std::make_shared<const ShaderModuleHandle>(
        createShaderModule(device_, shaderDirectory / file));
  {
    const std::lock_guard lock(mutex_);
    for (auto& [file, module] : loaded) {
      rebuild->oldModules[file] = std::move(modules_[file]);
      modules_[file] = std::move(module);
    }
  }
  rebuild_ = std::move(rebuild);
  PendingRebuild* pending = rebuild_.get();
  if (worker_) {  // else (stopped, or another mode) built here
    worker_->run([this, pending] { buildRebuild(*pending); });
  } else {
    buildRebuild(*pending);
  }
}

// Every pipeline built so far that uses a changed file, from the new modules; on the worker
// (which builds one thing at a time, so every key it built before is in the list).
void ShadingPipelines::buildRebuild(PendingRebuild& rebuild) const {
  try {
    std::vector<PipelineKey> keys;
    {
      const std::lock_guard lock(mutex_);
      for (const auto& [key, pipeline] : pipelines_)
        if (usesAny(key, rebuild.files)) keys.push_back(key);
    }
    for (const PipelineKey& key : keys) rebuild.pipelines.emplace(key, create(key));
    const auto changed = [&](const char* file) { return rebuild.files.contains(file); };
    if (changed("fullscreen.vert.spv") || changed("outline.frag.spv"))
      rebuild.outline.emplace(*rebuild.context, rebuild.directory, formats_.color);
    if (changed("hull_outline.vert.spv") || changed("hull_outline.frag.spv"))
      rebuild.hullOutline.emplace(*rebuild.context, rebuild.directory, formats_.color,
                                  formats_.depth, frameSetLayout_.get(), materialSetLayout_.get());
  } catch (const std::exception& error) {
    rebuild.error = error.what();
  }
  rebuild.done = true;
}

std::optional<std::vector<PipelineHandle>> ShadingPipelines::finishRebuild() {
  if (!rebuild_ || !rebuild_->done) return std::nullopt;
  const std::unique_ptr<PendingRebuild> rebuild = std::move(rebuild_);
  std::vector<PipelineHandle> retired;
  const std::lock_guard lock(mutex_);
  if (!rebuild->error.empty()) {
    // The old files again, and another chance for the keys that failed against the new ones.
    // Pipelines built from the new files meanwhile stay: they were built, so they work.
    for (auto& [file, module] : rebuild->oldModules) modules_[file] = std::move(module);
    std::erase_if(failed_, [&](const PipelineKey& key) { return usesAny(key, rebuild->files); });
    throw Error(rebuild->error);
  }
  // Every key rebuilt was in the map when its job ran, and entries leave it only here: one
  // replaced pipeline per new one.
  for (auto& [key, pipeline] : rebuild->pipelines)
    retired.push_back(std::exchange(pipelines_[key], std::move(pipeline)));
  if (rebuild->outline)
    for (PipelineHandle& old : outline_.replacePipelines(std::move(*rebuild->outline)))
      retired.push_back(std::move(old));
  if (rebuild->hullOutline)
    retired.push_back(hullOutline_.replacePipeline(std::move(*rebuild->hullOutline)));
  return retired;
}

std::vector<PipelineHandle> ShadingPipelines::rebuild(const Context& context,
                                                      const std::filesystem::path& shaderDirectory,
                                                      const std::set<std::string>& changedFiles) {
  beginRebuild(context, shaderDirectory, changedFiles);
  while (true) {
    if (std::optional<std::vector<PipelineHandle>> retired = finishRebuild())
      return std::move(*retired);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace celvk

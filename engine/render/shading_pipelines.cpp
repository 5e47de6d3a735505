// Descriptor-set layouts (set 0 per frame, set 1 per material), the push-constant range,
// and one graphics pipeline per Shading for dynamic rendering into the scene targets.
#include "render/shading_pipelines.h"

#include <algorithm>
#include <string>

#include "core/check.h"
#include "core/context.h"
#include "core/shader_module.h"
#include "render/gpu_layout.h"
#include "render/graphics_pipeline.h"
#include "scene/toon.h"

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
                                   std::vector<uint32_t> toonVariants, PipelineBuild when,
                                   const std::set<std::string>* onlyFiles)
    : formats_(formats),
      device_(context.device()),
      build_(when),
      hasWireframe_(wireframe),
      outline_(context, shaderDirectory, formats.color) {
  toonMasks_.push_back(0);
  for (const uint32_t mask : toonVariants)
    if (std::find(toonMasks_.begin(), toonMasks_.end(), mask) == toonMasks_.end())
      toonMasks_.push_back(mask);
  pipelines_.resize(toonMasks_.size() * kPipelinesPerToonSlot);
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
                               {.binding = BINDING_BASE_COLOR_TEXTURE,
                                .descriptorType = kSampler,
                                .descriptorCount = 1,
                                .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT},
                               {.binding = BINDING_TOON_MATERIALS,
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
  hullOutline_ = HullOutlinePipelines(context, shaderDirectory, formats_.color, formats_.depth,
                                      frameSetLayout_.get(), materialSetLayout_.get());

  const VkPipelineCacheCreateInfo cacheInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  VkPipelineCache cache = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineCache(device, &cacheInfo, nullptr, &cache));
  cache_ = PipelineCacheHandle(device, cache);

  if (build_ == PipelineBuild::UpFront) {
    build(shaderDirectory, 0, onlyFiles);
    return;
  }
  loadModules(shaderDirectory, {false, true});
}

void ShadingPipelines::loadModules(const std::filesystem::path& shaderDirectory,
                                   std::initializer_list<bool> shadowModes) {
  // Into a copy first: a missing or corrupt file leaves the set as it was.
  std::map<std::string, ShaderModuleHandle> modules;
  auto load = [&](const std::string& file) {
    if (!modules_.contains(file) && !modules.contains(file))
      modules.emplace(file, createShaderModule(device_, shaderDirectory / file));
  };
  for (const bool shadows : shadowModes) {
    for (const StageFiles& files : kStageFiles) {
      if (shadows && !files.lit) continue;
      load(vertexFile(files, shadows));
      for (const bool normalDepth : {false, true}) load(fragmentFile(files, normalDepth, shadows));
    }
    if (shadows) load(kShadowCasterVertex);
  }
  modules_.merge(modules);
}

void ShadingPipelines::build(const std::filesystem::path& shaderDirectory,
                             std::size_t firstToonSlot, const std::set<std::string>* onlyFiles) {
  for (const bool lines : {false, true}) {
    if (lines && !hasWireframe_) break;
    for (const bool normalDepth : {false, true}) {
      for (const ShadingInfo& info : kShadings) {
        const StageFiles& files = kStageFiles[static_cast<std::size_t>(info.shading)];
        const std::string vertex = files.vertex;
        const std::string fragment = fragmentFile(files, normalDepth, false);
        if (onlyFiles && !onlyFiles->contains(vertex) && !onlyFiles->contains(fragment)) continue;
        const ShaderModuleHandle vertexModule =
            createShaderModule(device_, shaderDirectory / vertex);
        const ShaderModuleHandle fragmentModule =
            createShaderModule(device_, shaderDirectory / fragment);
        for (std::size_t toonSlot = firstToonSlot; toonSlot < toonMasks_.size(); ++toonSlot) {
          if (toonSlot > 0 && !takesToonOptions(info.shading)) break;
          for (const bool oneLight : {false, true}) {
            if (oneLight && !files.lit) break;
            pipelines_[index(info.shading, normalDepth, lines, oneLight, false, toonSlot)] =
                createShadingPipeline(vertexModule.get(), fragmentModule.get(), normalDepth, lines,
                                      oneLight, toonMasks_[toonSlot]);
          }
        }
      }
    }
  }
}

PipelineHandle ShadingPipelines::createShadowCasterPipeline(VkShaderModule vertex) const {
  const std::array<VkVertexInputAttributeDescription, 1> attributes{
      meshVertexAttribute(LOCATION_POSITION)};
  // Culling per object (GpuScene::drawShadowCasters): closed meshes cast with their back
  // faces, open ones with both; the biases keep lit faces from shadowing themselves.
  return createGraphicsPipeline(device_, {.vertexShader = vertex,
                                          .vertexBindings = {&kMeshVertexBinding, 1},
                                          .vertexAttributes = attributes,
                                          .cullMode = VK_CULL_MODE_NONE,
                                          .dynamicCulling = true,
                                          .depthTest = true,
                                          .depthWrite = true,
                                          .depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL,
                                          .dynamicDepthBias = true,
                                          .depthFormat = formats_.shadowDepth,
                                          .layout = shadowCasterLayout_.get(),
                                          .cache = cache_.get()});
}

bool ShadingPipelines::hasShadowVariants() const {
  return build_ == PipelineBuild::OnFirstUse || hasShadows_;
}

void ShadingPipelines::addShadowVariants(const std::filesystem::path& shaderDirectory) {
  if (hasShadowVariants()) return;
  loadModules(shaderDirectory, {true});
  hasShadows_ = true;
}

VkPipeline ShadingPipelines::shadowCasterPipeline() const {
  if (!shadowCaster_) {
    if (!hasShadowVariants())
      throw Error("the shadow pipelines were not built (ShadingPipelines::addShadowVariants)");
    shadowCaster_ = createShadowCasterPipeline(modules_.at(kShadowCasterVertex).get());
  }
  return shadowCaster_.get();
}

PipelineHandle ShadingPipelines::createShadingPipeline(VkShaderModule vertex,
                                                       VkShaderModule fragment, bool normalDepth,
                                                       bool lines, bool oneLight,
                                                       uint32_t toonFeatures) const {
  // LIGHT_SLOTS (lighting.glsl: 1 in the one-light variants) and TOON_FEATURES (toon.glsl);
  // both stages get both, and a stage that does not declare one ignores it.
  struct SpecializationData {
    uint32_t lightSlots;
    uint32_t toonFeatures;
  };
  const std::array<VkSpecializationMapEntry, 2> specializationEntries{{
      {.constantID = SPEC_LIGHT_SLOTS,
       .offset = offsetof(SpecializationData, lightSlots),
       .size = sizeof(uint32_t)},
      {.constantID = SPEC_TOON_FEATURES,
       .offset = offsetof(SpecializationData, toonFeatures),
       .size = sizeof(uint32_t)},
  }};
  const SpecializationData data{.lightSlots = oneLight ? 1u : uint32_t(MAX_LIGHTS),
                                .toonFeatures = toonFeatures};
  const VkSpecializationInfo specialization{.mapEntryCount = specializationEntries.size(),
                                            .pMapEntries = specializationEntries.data(),
                                            .dataSize = sizeof(data),
                                            .pData = &data};
  // Attachment 0: the shaded colour; attachment 1 (outline variants only): normal and depth.
  const std::array<VkFormat, 2> colorFormats{formats_.color, formats_.normalDepth};
  // Cull mode and front face are dynamic so the paper's clockwise/counter-clockwise toggle
  // needs no extra pipelines.
  return createGraphicsPipeline(device_,
                                {.vertexShader = vertex,
                                 .fragmentShader = fragment,
                                 .specialization = &specialization,
                                 .vertexBindings = {&kMeshVertexBinding, 1},
                                 .vertexAttributes = kVertexAttributes,
                                 .polygonMode = lines ? VK_POLYGON_MODE_LINE : VK_POLYGON_MODE_FILL,
                                 .cullMode = VK_CULL_MODE_BACK_BIT,
                                 .dynamicCulling = true,
                                 .depthTest = true,
                                 .depthWrite = true,
                                 .colorFormats = {colorFormats.data(), normalDepth ? 2u : 1u},
                                 .depthFormat = formats_.depth,
                                 .layout = layout_.get(),
                                 .cache = cache_.get()});
}

bool ShadingPipelines::hasToonVariant(uint32_t toonFeatures) const {
  return build_ == PipelineBuild::OnFirstUse ||
         std::find(toonMasks_.begin(), toonMasks_.end(), toonFeatures) != toonMasks_.end();
}

void ShadingPipelines::addToonVariant(const std::filesystem::path& shaderDirectory,
                                      uint32_t toonFeatures) {
  if (hasToonVariant(toonFeatures)) return;
  toonMasks_.push_back(toonFeatures);
  pipelines_.resize(toonMasks_.size() * kPipelinesPerToonSlot);
  try {
    build(shaderDirectory, toonMasks_.size() - 1, nullptr);
  } catch (...) {
    toonMasks_.pop_back();
    pipelines_.resize(toonMasks_.size() * kPipelinesPerToonSlot);
    throw;
  }
}

std::vector<PipelineHandle> ShadingPipelines::rebuild(const Context& context,
                                                      const std::filesystem::path& shaderDirectory,
                                                      const std::set<std::string>& changedFiles) {
  // Everything is built before anything is swapped: a failure leaves this set as it was.
  ShadingPipelines rebuilt(context, shaderDirectory, formats_, hasWireframe_, toonMasks_,
                           PipelineBuild::UpFront, &changedFiles);
  std::map<std::string, ShaderModuleHandle> changedModules;
  for (const auto& [file, module] : modules_)
    if (changedFiles.contains(file))
      changedModules.emplace(file, createShaderModule(device_, shaderDirectory / file));
  std::vector<PipelineHandle> retired;
  for (std::size_t i = 0; i < pipelines_.size(); ++i) {
    if (!rebuilt.pipelines_[i]) continue;
    retired.push_back(std::move(pipelines_[i]));
    pipelines_[i] = std::move(rebuilt.pipelines_[i]);
  }
  // Pipelines made on first use from now on come from the new files; the shadow variants
  // made from the old ones are dropped, to be made again from the new ones when next drawn.
  for (auto& [file, module] : changedModules) modules_[file] = std::move(module);
  for (std::size_t slot = 0; slot < toonMasks_.size(); ++slot)
    for (const ShadingInfo& info : kShadings) {
      const StageFiles& files = kStageFiles[static_cast<std::size_t>(info.shading)];
      for (const bool normalDepth : {false, true})
        for (const bool lines : {false, true})
          for (const bool oneLight : {false, true}) {
            PipelineHandle& entry =
                pipelines_[index(info.shading, normalDepth, lines, oneLight, true, slot)];
            if (entry && (changedFiles.contains(vertexFile(files, true)) ||
                          changedFiles.contains(fragmentFile(files, normalDepth, true))))
              retired.push_back(std::move(entry));
          }
    }
  if (shadowCaster_ && changedFiles.contains(kShadowCasterVertex))
    retired.push_back(std::move(shadowCaster_));
  if (changedFiles.contains("fullscreen.vert.spv") || changedFiles.contains("outline.frag.spv"))
    for (PipelineHandle& old : outline_.replacePipelines(std::move(rebuilt.outline_)))
      retired.push_back(std::move(old));
  if (changedFiles.contains("hull_outline.vert.spv") ||
      changedFiles.contains("hull_outline.frag.spv"))
    retired.push_back(hullOutline_.replacePipeline(std::move(rebuilt.hullOutline_)));
  return retired;
}

std::size_t ShadingPipelines::toonSlot(uint32_t toonFeatures) const {
  const auto slot = std::find(toonMasks_.begin(), toonMasks_.end(), toonFeatures);
  if (slot != toonMasks_.end()) return std::size_t(slot - toonMasks_.begin());
  if (build_ != PipelineBuild::OnFirstUse)
    throw Error("the cel pipelines with toon options " + toonFeatureNames(toonFeatures) +
                " were not built (ShadingPipelines(..., toonVariants))");
  toonMasks_.push_back(toonFeatures);
  pipelines_.resize(toonMasks_.size() * kPipelinesPerToonSlot);
  return toonMasks_.size() - 1;
}

VkPipeline ShadingPipelines::pipeline(Shading shading, bool normalDepth, bool wireframe,
                                      uint32_t lightCount, uint32_t toonFeatures,
                                      bool shadows) const {
  if (wireframe && !hasWireframe_)
    throw Error("wireframe pipelines were not built (ShadingPipelines(..., wireframe = true))");
  const StageFiles& files = kStageFiles[static_cast<std::size_t>(shading)];
  shadows = shadows && files.lit;  // flat reads no light, so it casts no shadow either
  if (shadows && !hasShadowVariants())
    throw Error("the shadow pipelines were not built (ShadingPipelines::addShadowVariants)");
  const bool oneLight = lightCount <= 1 && files.lit;
  if (!takesToonOptions(shading)) toonFeatures = 0;
  const std::size_t slot = toonSlot(toonFeatures);
  PipelineHandle& entry =
      pipelines_[index(shading, normalDepth, wireframe, oneLight, shadows, slot)];
  if (!entry && (build_ == PipelineBuild::OnFirstUse || shadows))
    entry = createShadingPipeline(modules_.at(vertexFile(files, shadows)).get(),
                                  modules_.at(fragmentFile(files, normalDepth, shadows)).get(),
                                  normalDepth, wireframe, oneLight, toonFeatures);
  return entry.get();
}

}  // namespace celvk

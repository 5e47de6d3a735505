// Descriptor-set layouts (set 0 per frame, set 1 per material), the push-constant range,
// and one graphics pipeline per Shading for dynamic rendering into the scene targets.
#include "render/shading_pipelines.h"

#include <algorithm>
#include <string>

#include "core/check.h"
#include "core/context.h"
#include "core/shader_module.h"
#include "render/gpu_layout.h"
#include "scene/toon.h"

namespace celvk {
namespace {

struct StageFiles {
  const char* vertex;
  const char* fragment;
  bool lit;  // reads the lights: also built with LIGHT_SLOTS = 1
};

// Indexed by Shading; the file names are the build's outputs for the shaders/ sources.
constexpr std::array<StageFiles, kShadings.size()> kStageFiles{{
    {"mesh.vert.spv", "flat.frag.spv", false},
    {"gouraud.vert.spv", "gouraud.frag.spv", true},
    {"mesh.vert.spv", "phong.frag.spv", true},
    {"cel.vert.spv", "cel.frag.spv", true},
    {"cel_vertex.vert.spv", "textured_color.frag.spv", true},
    {"mesh.vert.spv", "cel_pixel.frag.spv", true},
}};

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
                                   std::vector<uint32_t> toonVariants,
                                   const std::set<std::string>* onlyFiles)
    : formats_(formats),
      hasWireframe_(wireframe),
      outline_(context, shaderDirectory, formats.color) {
  toonMasks_.push_back(0);
  for (const uint32_t mask : toonVariants)
    if (std::find(toonMasks_.begin(), toonMasks_.end(), mask) == toonMasks_.end())
      toonMasks_.push_back(mask);
  pipelines_.resize(toonMasks_.size() * 8 * kShadings.size());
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
                                              .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT}});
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

  std::array<VkDescriptorSetLayout, 2> setLayouts{};
  setLayouts[SET_FRAME] = frameSetLayout_.get();
  setLayouts[SET_MATERIAL] = materialSetLayout_.get();
  const VkPushConstantRange pushRange{
      .stageFlags = VK_SHADER_STAGE_VERTEX_BIT, .offset = 0, .size = sizeof(gpu::DrawConstants)};
  const VkPipelineLayoutCreateInfo layoutInfo{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
      .setLayoutCount = setLayouts.size(),
      .pSetLayouts = setLayouts.data(),
      .pushConstantRangeCount = 1,
      .pPushConstantRanges = &pushRange};
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
  layout_ = PipelineLayoutHandle(device, layout);
  hullOutline_ = HullOutlinePipelines(context, shaderDirectory, formats_.color, formats_.depth,
                                      frameSetLayout_.get(), materialSetLayout_.get());

  const VkPipelineCacheCreateInfo cacheInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  VkPipelineCache cache = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineCache(device, &cacheInfo, nullptr, &cache));
  cache_ = PipelineCacheHandle(device, cache);

  build(context, shaderDirectory, 0, onlyFiles);
}

void ShadingPipelines::build(const Context& context, const std::filesystem::path& shaderDirectory,
                             std::size_t firstToonSlot, const std::set<std::string>* onlyFiles) {
  VkDevice device = context.device();
  const bool wireframe = hasWireframe_;
  // State shared by every shading pipeline.
  const VkVertexInputBindingDescription vertexBinding{
      .binding = 0, .stride = sizeof(gpu::Vertex), .inputRate = VK_VERTEX_INPUT_RATE_VERTEX};
  const std::array<VkVertexInputAttributeDescription, 5> vertexAttributes{{
      {.location = LOCATION_POSITION,
       .binding = 0,
       .format = VK_FORMAT_R32G32B32_SFLOAT,
       .offset = offsetof(gpu::Vertex, position)},
      {.location = LOCATION_NORMAL,
       .binding = 0,
       .format = VK_FORMAT_R32G32B32_SFLOAT,
       .offset = offsetof(gpu::Vertex, normal)},
      {.location = LOCATION_TEXCOORD,
       .binding = 0,
       .format = VK_FORMAT_R32G32_SFLOAT,
       .offset = offsetof(gpu::Vertex, texcoord)},
      // Packed RGBA8, red in the low byte: exactly R8G8B8A8_UNORM's memory order.
      {.location = LOCATION_COLOR,
       .binding = 0,
       .format = VK_FORMAT_R8G8B8A8_UNORM,
       .offset = offsetof(gpu::Vertex, color)},
      {.location = LOCATION_MATERIAL,
       .binding = 0,
       .format = VK_FORMAT_R32_UINT,
       .offset = offsetof(gpu::Vertex, material)},
  }};
  const VkPipelineVertexInputStateCreateInfo vertexInput{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
      .vertexBindingDescriptionCount = 1,
      .pVertexBindingDescriptions = &vertexBinding,
      .vertexAttributeDescriptionCount = vertexAttributes.size(),
      .pVertexAttributeDescriptions = vertexAttributes.data()};
  const VkPipelineInputAssemblyStateCreateInfo inputAssembly{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
      .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
  const VkPipelineViewportStateCreateInfo viewport{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
      .viewportCount = 1,
      .scissorCount = 1};
  // Cull mode and front face are dynamic so the paper's clockwise/counter-clockwise toggle
  // needs no extra pipelines.
  VkPipelineRasterizationStateCreateInfo rasterization{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
      .polygonMode = VK_POLYGON_MODE_FILL,
      .cullMode = VK_CULL_MODE_BACK_BIT,
      .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
      .lineWidth = 1.0f};
  // One sample, no blending: every pixel is the background or exactly one fragment's
  // value, which is what makes the cel output's colour set exactly predictable.
  const VkPipelineMultisampleStateCreateInfo multisample{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
      .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
  const VkPipelineDepthStencilStateCreateInfo depthStencil{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
      .depthTestEnable = VK_TRUE,
      .depthWriteEnable = VK_TRUE,
      .depthCompareOp = VK_COMPARE_OP_LESS};
  // Attachment 0: the shaded colour; attachment 1 (outline variants only): normal and depth.
  const VkPipelineColorBlendAttachmentState noBlend{
      .blendEnable = VK_FALSE,
      .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                        VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT};
  const std::array<VkPipelineColorBlendAttachmentState, 2> blendAttachments{noBlend, noBlend};
  const std::array<VkDynamicState, 4> dynamicStates{
      VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_CULL_MODE,
      VK_DYNAMIC_STATE_FRONT_FACE};
  const VkPipelineDynamicStateCreateInfo dynamicState{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
      .dynamicStateCount = dynamicStates.size(),
      .pDynamicStates = dynamicStates.data()};
  const std::array<VkFormat, 2> colorFormats{formats_.color, formats_.normalDepth};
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

  for (const bool lines : {false, true}) {
    if (lines && !wireframe) break;
    rasterization.polygonMode = lines ? VK_POLYGON_MODE_LINE : VK_POLYGON_MODE_FILL;
    for (const bool normalDepth : {false, true}) {
      const uint32_t attachments = normalDepth ? 2u : 1u;
      const VkPipelineColorBlendStateCreateInfo colorBlend{
          .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
          .attachmentCount = attachments,
          .pAttachments = blendAttachments.data()};
      const VkPipelineRenderingCreateInfo renderingInfo{
          .sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
          .colorAttachmentCount = attachments,
          .pColorAttachmentFormats = colorFormats.data(),
          .depthAttachmentFormat = formats_.depth};
      for (const ShadingInfo& info : kShadings) {
        const StageFiles& files = kStageFiles[static_cast<std::size_t>(info.shading)];
        // "x.frag.spv" -> "x.frag.normal-depth.spv": the build's second variant.
        std::string fragment = files.fragment;
        if (normalDepth) fragment.insert(fragment.size() - 4, ".normal-depth");
        if (onlyFiles && !onlyFiles->contains(files.vertex) && !onlyFiles->contains(fragment))
          continue;
        const ShaderModuleHandle vertexModule =
            createShaderModule(device, shaderDirectory / files.vertex);
        const ShaderModuleHandle fragmentModule =
            createShaderModule(device, shaderDirectory / fragment);
        for (std::size_t toonSlot = firstToonSlot; toonSlot < toonMasks_.size(); ++toonSlot) {
          if (toonSlot > 0 && !takesToonOptions(info.shading)) break;
          for (const bool oneLight : {false, true}) {
            if (oneLight && !files.lit) break;
            const SpecializationData data{.lightSlots = oneLight ? 1u : uint32_t(MAX_LIGHTS),
                                          .toonFeatures = toonMasks_[toonSlot]};
            const VkSpecializationInfo specializationInfo{
                .mapEntryCount = specializationEntries.size(),
                .pMapEntries = specializationEntries.data(),
                .dataSize = sizeof(data),
                .pData = &data};
            const VkSpecializationInfo* specialization = &specializationInfo;
            const std::array<VkPipelineShaderStageCreateInfo, 2> stages{{
                {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                 .stage = VK_SHADER_STAGE_VERTEX_BIT,
                 .module = vertexModule.get(),
                 .pName = "main",
                 .pSpecializationInfo = specialization},
                {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                 .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
                 .module = fragmentModule.get(),
                 .pName = "main",
                 .pSpecializationInfo = specialization},
            }};
            const VkGraphicsPipelineCreateInfo pipelineInfo{
                .sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                .pNext = &renderingInfo,
                .stageCount = stages.size(),
                .pStages = stages.data(),
                .pVertexInputState = &vertexInput,
                .pInputAssemblyState = &inputAssembly,
                .pViewportState = &viewport,
                .pRasterizationState = &rasterization,
                .pMultisampleState = &multisample,
                .pDepthStencilState = &depthStencil,
                .pColorBlendState = &colorBlend,
                .pDynamicState = &dynamicState,
                .layout = layout_.get()};
            VkPipeline pipeline = VK_NULL_HANDLE;
            VK_CHECK(vkCreateGraphicsPipelines(device, cache_.get(), 1, &pipelineInfo, nullptr,
                                               &pipeline));
            pipelines_[index(info.shading, normalDepth, lines, oneLight, toonSlot)] =
                PipelineHandle(device, pipeline);
          }
        }
      }
    }
  }
}

bool ShadingPipelines::hasToonVariant(uint32_t toonFeatures) const {
  return std::find(toonMasks_.begin(), toonMasks_.end(), toonFeatures) != toonMasks_.end();
}

void ShadingPipelines::addToonVariant(const Context& context,
                                      const std::filesystem::path& shaderDirectory,
                                      uint32_t toonFeatures) {
  if (hasToonVariant(toonFeatures)) return;
  toonMasks_.push_back(toonFeatures);
  pipelines_.resize(toonMasks_.size() * 8 * kShadings.size());
  try {
    build(context, shaderDirectory, toonMasks_.size() - 1, nullptr);
  } catch (...) {
    toonMasks_.pop_back();
    pipelines_.resize(toonMasks_.size() * 8 * kShadings.size());
    throw;
  }
}

std::vector<PipelineHandle> ShadingPipelines::rebuild(const Context& context,
                                                      const std::filesystem::path& shaderDirectory,
                                                      const std::set<std::string>& changedFiles) {
  // Everything is built before anything is swapped: a failure leaves this set as it was.
  ShadingPipelines rebuilt(context, shaderDirectory, formats_, hasWireframe_, toonMasks_,
                           &changedFiles);
  std::vector<PipelineHandle> retired;
  for (std::size_t i = 0; i < pipelines_.size(); ++i) {
    if (!rebuilt.pipelines_[i]) continue;
    retired.push_back(std::move(pipelines_[i]));
    pipelines_[i] = std::move(rebuilt.pipelines_[i]);
  }
  if (changedFiles.contains("fullscreen.vert.spv") || changedFiles.contains("outline.frag.spv"))
    for (PipelineHandle& old : outline_.replacePipelines(std::move(rebuilt.outline_)))
      retired.push_back(std::move(old));
  if (changedFiles.contains("hull_outline.vert.spv") ||
      changedFiles.contains("hull_outline.frag.spv"))
    retired.push_back(hullOutline_.replacePipeline(std::move(rebuilt.hullOutline_)));
  return retired;
}

VkPipeline ShadingPipelines::pipeline(Shading shading, bool normalDepth, bool wireframe,
                                      uint32_t lightCount, uint32_t toonFeatures) const {
  if (wireframe && !hasWireframe_)
    throw Error("wireframe pipelines were not built (ShadingPipelines(..., wireframe = true))");
  const bool oneLight = lightCount <= 1 && kStageFiles[static_cast<std::size_t>(shading)].lit;
  if (!takesToonOptions(shading)) toonFeatures = 0;
  const auto slot = std::find(toonMasks_.begin(), toonMasks_.end(), toonFeatures);
  if (slot == toonMasks_.end())
    throw Error("the cel pipelines with toon options " + toonFeatureNames(toonFeatures) +
                " were not built (ShadingPipelines(..., toonVariants))");
  return pipelines_[index(shading, normalDepth, wireframe, oneLight,
                          std::size_t(slot - toonMasks_.begin()))]
      .get();
}

}  // namespace celvk

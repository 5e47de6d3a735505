// Buffers, descriptor sets and the compute pipeline of the skin and morph pre-pass.
#include "engine/render/mesh_deformer.h"

#include <algorithm>
#include <array>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>

#include "engine/core/barriers.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/shader_module.h"
#include "engine/render/graphics_pipeline.h"
#include "shaders/shared/interface.h"

namespace celvk {
namespace {

constexpr VkDeviceSize kMinRange = 64;  // a binding with nothing to read still needs bytes
constexpr VkDeviceSize kJointBytes = 2 * sizeof(glm::mat4);

// A device buffer with `bytes` for the shader to read, or kMinRange zeros when empty.
Buffer storageWithData(const Context& context, const void* bytes, VkDeviceSize size) {
  if (size == 0) {
    const std::array<std::byte, kMinRange> zeros{};
    return createBufferWithData(context, zeros.data(), zeros.size(),
                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  }
  return createBufferWithData(context, bytes, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

}  // namespace

MeshDeformer::MeshDeformer(const Context& context, std::filesystem::path shaderDirectory,
                           uint32_t frameSlots)
    : context_(context), shaderDirectory_(std::move(shaderDirectory)), frameSlots_(frameSlots) {}

uint32_t MeshDeformer::add(const Mesh& mesh, const SceneObject& object, const Buffer& vertices,
                           const Buffer& welded) {
  Deformed deformed;
  deformed.vertexCount = static_cast<uint32_t>(mesh.vertices.size());
  deformed.jointCount = mesh.skin.empty() ? 0 : static_cast<uint32_t>(object.joints.size());
  deformed.targetCount = static_cast<uint32_t>(mesh.targets.size());
  deformed.baseVertices = vertices.get();
  deformed.baseWelded = welded.get();

  std::vector<gpu::SkinInfluence> influences;
  if (deformed.jointCount > 0) {
    influences.reserve(mesh.skin.size());
    for (const SkinInfluence& influence : mesh.skin)
      influences.push_back({influence.joints, influence.weights});
  }
  deformed.influences =
      storageWithData(context_, influences.data(), influences.size() * sizeof(gpu::SkinInfluence));
  // [target][vertex] pairs of (position, normal) offsets; a target without one offsets 0.
  std::vector<glm::vec4> targets(std::size_t(deformed.targetCount) * deformed.vertexCount * 2,
                                 glm::vec4(0.0f));
  for (std::size_t t = 0; t < mesh.targets.size(); ++t) {
    const MorphTarget& target = mesh.targets[t];
    for (std::size_t v = 0; v < deformed.vertexCount; ++v) {
      const std::size_t pair = (t * deformed.vertexCount + v) * 2;
      if (!target.positions.empty()) targets[pair] = glm::vec4(target.positions[v], 0.0f);
      if (!target.normals.empty()) targets[pair + 1] = glm::vec4(target.normals[v], 0.0f);
    }
  }
  deformed.targets = storageWithData(context_, targets.data(), targets.size() * sizeof(glm::vec4));

  const VkDeviceSize alignment = context_.properties().limits.minStorageBufferOffsetAlignment;
  const VkDeviceSize jointBytes = std::max(kMinRange, deformed.jointCount * kJointBytes);
  deformed.weightsOffset = alignUp(jointBytes, alignment);
  const VkDeviceSize poseBytes =
      deformed.weightsOffset + std::max(kMinRange, VkDeviceSize(deformed.targetCount) * 4);
  const VkDeviceSize vertexBytes = VkDeviceSize(deformed.vertexCount) * sizeof(Vertex);
  const VkDeviceSize weldedBytes = VkDeviceSize(deformed.vertexCount) * sizeof(glm::vec3);
  for (uint32_t slot = 0; slot < frameSlots_; ++slot) {
    SlotBuffers buffers;
    buffers.pose =
        createBuffer(context_, poseBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
    std::memset(buffers.pose.mapped, 0, poseBytes);
    const VkBufferUsageFlags drawn =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    buffers.vertices = createBuffer(context_, vertexBytes, drawn, MemoryUse::GpuOnly);
    buffers.welded = createBuffer(context_, weldedBytes, drawn, MemoryUse::GpuOnly);
    deformed.slots.push_back(std::move(buffers));
  }
  objects_.push_back(std::move(deformed));
  const auto index = static_cast<uint32_t>(objects_.size() - 1);
  for (uint32_t slot = 0; slot < frameSlots_; ++slot) updatePose(slot, index, object);
  return index;
}

void MeshDeformer::finish() {
  if (objects_.empty()) return;
  VkDevice device = context_.device();
  std::array<VkDescriptorSetLayoutBinding, DEFORM_BINDING_COUNT> bindings{};
  for (uint32_t b = 0; b < bindings.size(); ++b)
    bindings[b] = {.binding = b,
                   .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                   .descriptorCount = 1,
                   .stageFlags = VK_SHADER_STAGE_COMPUTE_BIT};
  const VkDescriptorSetLayoutCreateInfo layoutInfo{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
      .bindingCount = bindings.size(),
      .pBindings = bindings.data()};
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &layoutInfo, nullptr, &setLayout));
  setLayout_ = DescriptorSetLayoutHandle(device, setLayout);
  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::DeformConstants)};
  layout_ = createPipelineLayout(device, std::span(&setLayout, 1), push);

  const ShaderModuleHandle module =
      createShaderModule(device, shaderDirectory_ / "deform.comp.spv");
  const VkComputePipelineCreateInfo pipelineInfo{
      .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
      .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                .module = module.get(),
                .pName = "main"},
      .layout = layout_.get()};
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(device, context_.pipelineCache(), 1, &pipelineInfo, nullptr,
                                    &pipeline));
  pipeline_ = PipelineHandle(device, pipeline);

  const auto sets = static_cast<uint32_t>(objects_.size()) * frameSlots_;
  const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                      sets * DEFORM_BINDING_COUNT};
  const VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                            .maxSets = sets,
                                            .poolSizeCount = 1,
                                            .pPoolSizes = &poolSize};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
  pool_ = DescriptorPoolHandle(device, pool);

  for (Deformed& deformed : objects_) {
    for (SlotBuffers& buffers : deformed.slots) {
      const VkDescriptorSetAllocateInfo allocate{
          .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
          .descriptorPool = pool,
          .descriptorSetCount = 1,
          .pSetLayouts = &setLayout};
      VK_CHECK(vkAllocateDescriptorSets(device, &allocate, &buffers.set));
      const std::array<VkDescriptorBufferInfo, DEFORM_BINDING_COUNT> infos{{
          {deformed.baseVertices, 0, VK_WHOLE_SIZE},
          {deformed.baseWelded, 0, VK_WHOLE_SIZE},
          {deformed.influences.get(), 0, VK_WHOLE_SIZE},
          {deformed.targets.get(), 0, VK_WHOLE_SIZE},
          {buffers.pose.get(), 0, deformed.weightsOffset},
          {buffers.pose.get(), deformed.weightsOffset, VK_WHOLE_SIZE},
          {buffers.vertices.get(), 0, VK_WHOLE_SIZE},
          {buffers.welded.get(), 0, VK_WHOLE_SIZE},
      }};
      std::array<VkWriteDescriptorSet, DEFORM_BINDING_COUNT> writes{};
      for (uint32_t b = 0; b < writes.size(); ++b)
        writes[b] = {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                     .dstSet = buffers.set,
                     .dstBinding = b,
                     .descriptorCount = 1,
                     .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                     .pBufferInfo = &infos[b]};
      vkUpdateDescriptorSets(device, writes.size(), writes.data(), 0, nullptr);
    }
  }
}

void MeshDeformer::updatePose(uint32_t slot, uint32_t index, const SceneObject& object) {
  Deformed& deformed = objects_.at(index);
  SlotBuffers& buffers = deformed.slots.at(slot);
  // Written aside first: an unchanged pose (a paused clip, a still model) is not posed again.
  poseBytes_.assign(buffers.pose.size, 0);
  char* pose = poseBytes_.data();
  for (uint32_t j = 0; j < deformed.jointCount; ++j) {
    const glm::mat4 skin = j < object.joints.size() ? object.joints[j] : glm::mat4(1.0f);
    // Normals go through the inverse transpose, so that a joint that scales unevenly
    // keeps them perpendicular to the surface.
    const std::array<glm::mat4, 2> pair{skin, glm::mat4(glm::inverseTranspose(glm::mat3(skin)))};
    std::memcpy(pose + j * kJointBytes, pair.data(), kJointBytes);
  }
  auto* weights = reinterpret_cast<float*>(pose + deformed.weightsOffset);
  for (uint32_t t = 0; t < deformed.targetCount; ++t)
    weights[t] = t < object.morphWeights.size() ? object.morphWeights[t] : 0.0f;
  if (buffers.posed && std::memcmp(buffers.pose.mapped, pose, poseBytes_.size()) == 0) return;
  std::memcpy(buffers.pose.mapped, pose, poseBytes_.size());
  buffers.posed = false;
}

void MeshDeformer::record(VkCommandBuffer commands, uint32_t slot) const {
  const bool anyToPose = std::any_of(objects_.begin(), objects_.end(),
                                     [&](const Deformed& d) { return !d.slots.at(slot).posed; });
  if (!anyToPose) return;  // every output already holds this pose
  // The previous frame of this slot drew from the outputs: write after read.
  memoryDependency(commands, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, 0,
                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  for (const Deformed& deformed : objects_) {
    const SlotBuffers& buffers = deformed.slots.at(slot);
    if (buffers.posed) continue;
    buffers.posed = true;  // once this command buffer runs, which every frame's does
    const VkDescriptorSet set = buffers.set;
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set, 0,
                            nullptr);
    const gpu::DeformConstants constants{
        .counts = glm::uvec4(deformed.vertexCount, deformed.jointCount, deformed.targetCount, 0)};
    vkCmdPushConstants(commands, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants),
                       &constants);
    vkCmdDispatch(commands, (deformed.vertexCount + DEFORM_GROUP_SIZE - 1) / DEFORM_GROUP_SIZE, 1,
                  1);
  }
  memoryDependency(
      commands, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
      VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
}

}  // namespace celvk

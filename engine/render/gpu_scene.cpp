// Upload of a Scene and the per-frame UBO writes. Every struct written here is one of
// shared/interface.h, checked by render/gpu_layout.h.
#include "render/gpu_scene.h"

#include <cstring>
#include <string>

#include "core/check.h"
#include "core/context.h"
#include "render/gpu_layout.h"
#include "render/shading_pipelines.h"

namespace celvk {
namespace {

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

gpu::MaterialUniforms toGpu(const Material& material) {
  return {.ambient = glm::vec4(material.ambient, 1.0f),
          .diffuse = glm::vec4(material.diffuse, material.alpha),
          .specular = glm::vec4(material.specular, 1.0f),
          .params = glm::vec4(material.shininess, 0.0f, 0.0f, 0.0f)};
}

}  // namespace

GpuScene::GpuScene(const Context& context, const ShadingPipelines& pipelines, const Scene& scene,
                   uint32_t frameSlots)
    : context_(context), objects_(scene.objects) {
  VkDevice device = context.device();
  if (scene.lights.size() > MAX_LIGHTS)
    throw Error("the scene has " + std::to_string(scene.lights.size()) + " lights; at most " +
                std::to_string(MAX_LIGHTS) + " are supported");
  if (scene.materials.empty()) throw Error("the scene has no material");
  for (const SceneObject& object : scene.objects) {
    if (object.mesh >= scene.meshes.size() || object.material >= scene.materials.size())
      throw Error("a scene object refers to a mesh or material that does not exist");
  }

  const uint32_t materialCount = static_cast<uint32_t>(scene.materials.size());
  const std::array<VkDescriptorPoolSize, 1> poolSizes{
      {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, materialCount + 2 * frameSlots}}};
  const VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                            .maxSets = materialCount + frameSlots,
                                            .poolSizeCount = poolSizes.size(),
                                            .pPoolSizes = poolSizes.data()};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
  pool_ = DescriptorPoolHandle(device, pool);

  // Meshes: device-local vertex and index buffers, filled through staging.
  meshes_.reserve(scene.meshes.size());
  for (const Mesh& mesh : scene.meshes) {
    GpuMesh gpuMesh;
    if (!mesh.indices.empty() && !mesh.vertices.empty()) {
      gpuMesh.vertices =
          createBufferWithData(context, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex),
                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
      gpuMesh.indices =
          createBufferWithData(context, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t),
                               VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
      gpuMesh.indexCount = static_cast<uint32_t>(mesh.indices.size());
    }
    meshes_.push_back(std::move(gpuMesh));
  }
  for (const SceneObject& object : objects_) triangleCount_ += meshes_[object.mesh].indexCount / 3;

  const VkDeviceSize uboAlignment = context.properties().limits.minUniformBufferOffsetAlignment;

  // Materials: one UBO, one descriptor set per material.
  const VkDeviceSize materialStride = alignUp(sizeof(gpu::MaterialUniforms), uboAlignment);
  materials_ = createBuffer(context, materialStride * materialCount,
                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
  std::vector<VkDescriptorSetLayout> materialLayouts(materialCount, pipelines.materialSetLayout());
  materialSets_.resize(materialCount);
  const VkDescriptorSetAllocateInfo materialAllocate{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
      .descriptorPool = pool,
      .descriptorSetCount = materialCount,
      .pSetLayouts = materialLayouts.data()};
  VK_CHECK(vkAllocateDescriptorSets(device, &materialAllocate, materialSets_.data()));
  for (uint32_t i = 0; i < materialCount; ++i) {
    const gpu::MaterialUniforms uniforms = toGpu(scene.materials[i]);
    std::memcpy(static_cast<char*>(materials_.mapped) + i * materialStride, &uniforms,
                sizeof(uniforms));
    const VkDescriptorBufferInfo bufferInfo{.buffer = materials_.get(),
                                            .offset = i * materialStride,
                                            .range = sizeof(gpu::MaterialUniforms)};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = materialSets_[i],
                                     .dstBinding = BINDING_MATERIAL,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                     .pBufferInfo = &bufferInfo};
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
  }

  // Frame slots: camera + lights UBO and set 0 each.
  lightsOffset_ = alignUp(sizeof(gpu::FrameUniforms), uboAlignment);
  const VkDeviceSize frameBytes = lightsOffset_ + sizeof(gpu::LightsUniforms);
  frames_.resize(frameSlots);
  for (FrameSlot& slot : frames_) {
    slot.uniforms =
        createBuffer(context, frameBytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
    std::memset(slot.uniforms.mapped, 0, frameBytes);
    const VkDescriptorSetLayout frameLayout = pipelines.frameSetLayout();
    const VkDescriptorSetAllocateInfo frameAllocate{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
        .descriptorPool = pool,
        .descriptorSetCount = 1,
        .pSetLayouts = &frameLayout};
    VK_CHECK(vkAllocateDescriptorSets(device, &frameAllocate, &slot.set));
    const VkDescriptorBufferInfo frameInfo{
        .buffer = slot.uniforms.get(), .offset = 0, .range = sizeof(gpu::FrameUniforms)};
    const VkDescriptorBufferInfo lightsInfo{.buffer = slot.uniforms.get(),
                                            .offset = lightsOffset_,
                                            .range = sizeof(gpu::LightsUniforms)};
    const std::array<VkWriteDescriptorSet, 2> writes{{
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = slot.set,
         .dstBinding = BINDING_FRAME_UNIFORMS,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
         .pBufferInfo = &frameInfo},
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = slot.set,
         .dstBinding = BINDING_LIGHTS,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
         .pBufferInfo = &lightsInfo},
    }};
    vkUpdateDescriptorSets(device, writes.size(), writes.data(), 0, nullptr);
  }
}

void GpuScene::updateFrame(uint32_t slot, const Scene& scene, float aspect, uint32_t levels) {
  FrameSlot& frame = frames_.at(slot);
  frame.view = scene.camera.view();
  const gpu::FrameUniforms frameUniforms{.view = frame.view,
                                         .projection = scene.camera.projection(aspect),
                                         .shading = glm::uvec4(levels, 0, 0, 0)};
  gpu::LightsUniforms lights{};
  const std::size_t count = std::min<std::size_t>(scene.lights.size(), MAX_LIGHTS);
  lights.count = glm::uvec4(static_cast<uint32_t>(count), 0, 0, 0);
  for (std::size_t i = 0; i < count; ++i) {
    const Light& light = scene.lights[i];
    lights.lights[i] = {.eyePosition = glm::vec4(toEyeSpace(frame.view, light.position), 1.0f),
                        .ambient = glm::vec4(light.ambient, 1.0f),
                        .diffuse = glm::vec4(light.diffuse, 1.0f),
                        .specular = glm::vec4(light.specular, 1.0f),
                        .type = glm::uvec4(static_cast<uint32_t>(light.type), 0, 0, 0)};
  }
  char* mapped = static_cast<char*>(frame.uniforms.mapped);
  std::memcpy(mapped, &frameUniforms, sizeof(frameUniforms));
  std::memcpy(mapped + lightsOffset_, &lights, sizeof(lights));
}

void GpuScene::draw(VkCommandBuffer commands, uint32_t slot, VkPipelineLayout layout) const {
  const FrameSlot& frame = frames_.at(slot);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, SET_FRAME, 1,
                          &frame.set, 0, nullptr);
  for (const SceneObject& object : objects_) {
    const GpuMesh& mesh = meshes_[object.mesh];
    if (mesh.indexCount == 0) continue;
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, SET_MATERIAL, 1,
                            &materialSets_[object.material], 0, nullptr);
    const gpu::DrawConstants constants{
        .model = object.transform,
        .normalMatrix = glm::mat3x4(eyeNormalMatrix(frame.view, object.transform))};
    vkCmdPushConstants(commands, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(constants),
                       &constants);
    const VkDeviceSize offset = 0;
    const VkBuffer vertexBuffer = mesh.vertices.get();
    vkCmdBindVertexBuffers(commands, 0, 1, &vertexBuffer, &offset);
    vkCmdBindIndexBuffer(commands, mesh.indices.get(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(commands, mesh.indexCount, 1, 0, 0, 0);
  }
}

}  // namespace celvk

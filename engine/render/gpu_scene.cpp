// Upload of a Scene and the per-frame UBO writes. Every struct written here is one of
// shared/interface.h, checked by render/gpu_layout.h.
#include "engine/render/gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <tuple>

#include "engine/core/barriers.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/out_of_memory.h"
#include "engine/render/gpu_layout.h"
#include "engine/render/shading_pipelines.h"
#include "engine/render/toon_textures.h"
#include "engine/scene/face_shadow.h"
#include "engine/scene/mesh_clusters.h"
#include "engine/scene/mesh_processing.h"
#include "engine/scene/mesh_topology.h"
#include "engine/scene/rig.h"
#include "engine/scene/shadow_projection.h"

namespace celvk {
namespace {

// A toon lookup as the frame set's BINDING_TOON_RAMP / BINDING_TOON_XTOON reads it.
VkDescriptorImageInfo toonLookupInfo(const GpuTexture& texture) {
  return VkDescriptorImageInfo{.sampler = texture.sampler.get(),
                               .imageView = texture.image.view.get(),
                               .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}

gpu::MaterialUniforms toGpu(const Material& material) {
  const uint32_t flags =
      (material.texture(MaterialTexture::BaseColor).texture >= 0 ? MATERIAL_FLAG_BASE_COLOR_TEXTURE
                                                                 : 0u) |
      (material.alphaCutoff ? MATERIAL_FLAG_ALPHA_MASK : 0u) |
      (material.unlit ? MATERIAL_FLAG_UNLIT : 0u) | (material.blend ? MATERIAL_FLAG_BLEND : 0u) |
      (material.faceShadow >= 0 && material.faceShadow < MAX_FACE_SHADOWS
           ? MATERIAL_FLAG_FACE_SHADOW | uint32_t(material.faceShadow) << MATERIAL_FACE_SHADOW_SHIFT
           : 0u);
  // The emissive colour fills the fourth components (materialEmissive(), common.glsl).
  return {.ambient = glm::vec4(material.ambient, material.emissive.r),
          .diffuse = glm::vec4(material.diffuse, material.alpha),
          .specular = glm::vec4(material.specular, material.emissive.g),
          .params = glm::vec4(std::max(material.shininess, 1.0f), float(flags),
                              material.alphaCutoff.value_or(0.0f), material.emissive.b)};
}

gpu::ToonMaterialUniforms toonToGpu(const Material& material) {
  gpu::ToonMaterialUniforms toon{};
  if (material.shadeColor) toon.shade = glm::vec4(*material.shadeColor, 1.0f);
  if (const std::optional<MToonMaterial>& mtoon = material.mtoon) {
    toon.mtoon = glm::vec4(1.0f, mtoon->shadingShift, mtoon->shadingToony, mtoon->rimLightingMix);
    // MToon's own guard against pow(x, 0) at x = 0.
    toon.mtoonRim = glm::vec4(mtoon->rimColor, std::max(mtoon->rimFresnelPower, 1e-5f));
    const glm::uvec4 bytes(
        glm::round(glm::clamp(glm::vec4(mtoon->outlineColor, 1.0f), 0.0f, 1.0f) * 255.0f));
    const uint32_t packed = bytes.r | bytes.g << 8 | bytes.b << 16 | bytes.a << 24;
    float packedAsFloat;
    std::memcpy(&packedAsFloat, &packed, sizeof(packed));
    toon.mtoonOutline = glm::vec4(mtoon->rimLift, float(mtoon->outlineWidthMode),
                                  mtoon->outlineWidth, packedAsFloat);
  }
  return toon;
}

// The textures MToon's UV animation moves: all but the matcap (mapped by the normal) and
// the mask itself (VRMC_materials_mtoon-1.0, "UV Animation"); the face shadow's map is not
// MToon's.
constexpr bool uvAnimated(MaterialTexture slot) {
  return slot != MaterialTexture::Matcap && slot != MaterialTexture::UvAnimationMask &&
         slot != MaterialTexture::FaceShadow;
}

// How `material` reads its textures (null: the untextured materials' set, identity).
gpu::TextureSetUniforms textureSetToGpu(const Material* material) {
  gpu::TextureSetUniforms set{};
  const MToonMaterial* mtoon = material && material->mtoon ? &*material->mtoon : nullptr;
  const bool animated = mtoon && mtoon->animatesUv();
  for (std::size_t i = 0; i < kMaterialTextureCount; ++i) {
    const TextureBinding binding = material ? material->textures[i] : TextureBinding{};
    const glm::mat3& t = binding.transform;  // column-major: t[column][row]
    const bool moves = animated && binding.texture >= 0 && uvAnimated(MaterialTexture(i));
    set.slots[i].u = glm::vec4(t[0][0], t[1][0], t[2][0], float(binding.texcoord));
    set.slots[i].v = glm::vec4(t[0][1], t[1][1], t[2][1], moves ? 1.0f : 0.0f);
  }
  if (mtoon) {
    set.uvAnimation = glm::vec4(mtoon->uvScrollSpeed, mtoon->uvRotationSpeed, 0.0f);
    if (material->texture(MaterialTexture::ShadingShift).texture >= 0)
      set.mtoon.x = mtoon->shadingShiftTextureScale;
    // Without its texture the matcap is black (the specification): no term at all.
    if (material->texture(MaterialTexture::Matcap).texture >= 0)
      set.matcap = glm::vec4(mtoon->matcapFactor, 0.0f);
  }
  return set;
}

gpu::Light toGpu(const Light& light, const glm::mat4& view) {
  // A directional light has no position; eye space's origin keeps the UBO defined.
  const glm::vec3 eyePosition =
      light.type == LightType::Directional ? glm::vec3(0.0f) : toEyeSpace(view, light.position);
  const glm::vec3 direction =
      glm::normalize(glm::vec3(view * glm::vec4(lightDirection(light), 0.0f)));
  const float cutoff = glm::radians(std::clamp(light.cutoffDegrees, 0.0f, 90.0f));
  return {.eyePosition = glm::vec4(eyePosition, 1.0f),
          .eyeDirection = glm::vec4(direction, std::cos(cutoff)),
          .ambient = glm::vec4(light.ambient, 1.0f),
          .diffuse = glm::vec4(light.diffuse, 1.0f),
          .specular = glm::vec4(light.specular, 1.0f),
          .spot = glm::vec4(std::max(light.exponent, 0.0f), 0.0f, 0.0f, 0.0f),
          .type = glm::uvec4(static_cast<uint32_t>(light.type), 0, 0, 0)};
}

// X-Toon's parameters; near = far = 0 means the camera's planes.
glm::vec4 xtoonUniforms(const XToon& xtoon, const Camera& camera) {
  const bool own = xtoon.nearDistance > 0.0f && xtoon.farDistance > xtoon.nearDistance;
  return glm::vec4(float(static_cast<uint32_t>(xtoon.axis)),
                   own ? xtoon.nearDistance : camera.nearPlane,
                   own ? xtoon.farDistance : camera.farPlane, std::max(xtoon.power, 0.0f));
}

// About the most uploadMesh holds at once beside the mesh itself, for the out-of-memory
// message: at its end, the draw-order indices with their sort keys and the index buffer's
// staging and device copies (16 bytes an index) beside the device copies of the vertices and
// of the welded normals, and the welded normals themselves (64 bytes a vertex). The
// closed-surface check before them (scene/mesh_topology.cpp) needs less: a map of the
// positions (about 50 bytes a vertex) and the sorted directed edges (8 bytes an index).
std::uint64_t uploadPeakBytes(const Mesh& mesh) {
  return 64 * std::uint64_t(mesh.vertices.size()) + 16 * std::uint64_t(mesh.indices.size());
}

}  // namespace

GpuScene::GpuScene(const Context& context, const ShadingPipelines& pipelines, const Scene& scene,
                   uint32_t frameSlots)
    : context_(context),
      objects_(scene.objects),
      deformer_(context, pipelines.shaderDirectory(), frameSlots) {
  VkDevice device = context.device();
  if (scene.lights.size() > MAX_LIGHTS)
    throw Error("the scene has " + std::to_string(scene.lights.size()) + " lights; at most " +
                std::to_string(MAX_LIGHTS) + " are supported");
  if (scene.materials.empty()) throw Error("the scene has no material");
  if (scene.materials.size() > MAX_MATERIALS)
    throw Error("the scene has " + std::to_string(scene.materials.size()) + " materials; at most " +
                std::to_string(MAX_MATERIALS) + " are supported");
  for (const SceneObject& object : scene.objects)
    if (object.mesh >= scene.meshes.size())
      throw Error("a scene object refers to mesh " + std::to_string(object.mesh) + " of " +
                  std::to_string(scene.meshes.size()));
  for (const Material& material : scene.materials)
    for (const TextureBinding& binding : material.textures) {
      if (binding.texture >= int32_t(scene.textures.size()))
        throw Error("material '" + material.name + "' refers to a texture that does not exist");
      if (binding.texcoord > 1)
        throw Error("material '" + material.name + "' reads texture coordinate set " +
                    std::to_string(binding.texcoord) + "; a vertex has sets 0 and 1");
    }

  // Textures first: the material sets point at them.
  textures_.reserve(scene.textures.size() + 1);
  textures_.push_back(uploadTexture(context, whiteTexture()));
  for (const Texture& texture : scene.textures)
    textures_.push_back(uploadTexture(context, texture));

  toonTextures_ = uploadToonTextures(context, scene);

  // Material sets: [0] for every untextured material, then one per textured material (its
  // own textures and their transforms, TextureSetUniforms).
  materialSetOf_.assign(scene.materials.size(), 0);
  std::vector<const Material*> setMaterials{nullptr};
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& material = scene.materials[i];
    if (!material.textured()) continue;
    materialSetOf_[i] = static_cast<uint32_t>(setMaterials.size());
    setMaterials.push_back(&material);
    if (material.texture(MaterialTexture::Emissive).texture >= 0)
      textureSamples_ |= TEXTURE_SAMPLE_EMISSIVE;
  }
  if (scene.faceShadows.size() > MAX_FACE_SHADOWS)
    throw Error("the scene has " + std::to_string(scene.faceShadows.size()) +
                " face shadows; at most " + std::to_string(MAX_FACE_SHADOWS) + " are drawn");
  if (!scene.faceShadows.empty()) textureSamples_ |= TEXTURE_SAMPLE_FACE_SHADOW;
  const uint32_t setCount = static_cast<uint32_t>(setMaterials.size());
  const std::array<VkDescriptorPoolSize, 2> poolSizes{{
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 3 * setCount + 3 * frameSlots},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
       MATERIAL_TEXTURE_COUNT * setCount + 2 * frameSlots},
  }};
  const VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                            .maxSets = setCount + frameSlots,
                                            .poolSizeCount = poolSizes.size(),
                                            .pPoolSizes = poolSizes.data()};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
  pool_ = DescriptorPoolHandle(device, pool);

  // The material array: one UBO shared by every material set.
  // TRANSFER_DST: recordMaterialUpdate() rewrites them between frames in flight.
  materials_ = createBuffer(context, sizeof(gpu::MaterialsUniforms),
                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            MemoryUse::Upload);
  std::memset(materials_.mapped, 0, sizeof(gpu::MaterialsUniforms));
  auto* items = static_cast<gpu::MaterialsUniforms*>(materials_.mapped)->items;
  for (std::size_t i = 0; i < scene.materials.size(); ++i) items[i] = toGpu(scene.materials[i]);
  toonMaterials_ = createBuffer(
      context, sizeof(gpu::ToonMaterialsUniforms),
      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Upload);
  std::memset(toonMaterials_.mapped, 0, sizeof(gpu::ToonMaterialsUniforms));
  auto* toonItems = static_cast<gpu::ToonMaterialsUniforms*>(toonMaterials_.mapped)->items;
  for (std::size_t i = 0; i < scene.materials.size(); ++i)
    toonItems[i] = toonToGpu(scene.materials[i]);
  const VkDeviceSize setStride = alignUp(
      sizeof(gpu::TextureSetUniforms), context.properties().limits.minUniformBufferOffsetAlignment);
  textureSets_ = createBuffer(context, setStride * setCount, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                              MemoryUse::Upload);
  for (uint32_t i = 0; i < setCount; ++i) {
    const gpu::TextureSetUniforms set = textureSetToGpu(setMaterials[i]);
    std::memcpy(static_cast<char*>(textureSets_.mapped) + i * setStride, &set, sizeof(set));
  }

  std::vector<VkDescriptorSetLayout> materialLayouts(setCount, pipelines.materialSetLayout());
  materialSets_.resize(setCount);
  const VkDescriptorSetAllocateInfo materialAllocate{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
      .descriptorPool = pool,
      .descriptorSetCount = setCount,
      .pSetLayouts = materialLayouts.data()};
  VK_CHECK(vkAllocateDescriptorSets(device, &materialAllocate, materialSets_.data()));
  for (uint32_t i = 0; i < setCount; ++i) {
    const VkDescriptorBufferInfo bufferInfo{
        .buffer = materials_.get(), .offset = 0, .range = sizeof(gpu::MaterialsUniforms)};
    const VkDescriptorBufferInfo toonInfo{
        .buffer = toonMaterials_.get(), .offset = 0, .range = sizeof(gpu::ToonMaterialsUniforms)};
    const VkDescriptorBufferInfo setInfo{.buffer = textureSets_.get(),
                                         .offset = i * setStride,
                                         .range = sizeof(gpu::TextureSetUniforms)};
    std::array<VkDescriptorImageInfo, MATERIAL_TEXTURE_COUNT> imageInfos{};
    for (std::size_t slot = 0; slot < imageInfos.size(); ++slot) {
      const int32_t texture = setMaterials[i] ? setMaterials[i]->textures[slot].texture : -1;
      const GpuTexture& gpuTexture = textures_[std::size_t(texture + 1)];  // [0]: white
      imageInfos[slot] = {.sampler = gpuTexture.sampler.get(),
                          .imageView = gpuTexture.image.view.get(),
                          .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    }
    const std::array<VkWriteDescriptorSet, 4> writes{{
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = materialSets_[i],
         .dstBinding = BINDING_MATERIALS,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
         .pBufferInfo = &bufferInfo},
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = materialSets_[i],
         .dstBinding = BINDING_MATERIAL_TEXTURES,
         .descriptorCount = MATERIAL_TEXTURE_COUNT,
         .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
         .pImageInfo = imageInfos.data()},
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = materialSets_[i],
         .dstBinding = BINDING_TOON_MATERIALS,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
         .pBufferInfo = &toonInfo},
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = materialSets_[i],
         .dstBinding = BINDING_TEXTURE_SET,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
         .pBufferInfo = &setInfo},
    }};
    vkUpdateDescriptorSets(device, writes.size(), writes.data(), 0, nullptr);
  }

  meshes_.reserve(scene.meshes.size());
  for (const Mesh& mesh : scene.meshes)
    meshes_.push_back(explainOutOfMemory(
        "uploading mesh '" + mesh.name + "' (" + formatCount(mesh.vertices.size()) + " vertices, " +
            formatCount(mesh.indices.size() / 3) + " triangles)",
        "about " + formatBytes(uploadPeakBytes(mesh)) + " beside the mesh",
        [&] { return uploadMesh(mesh, scene); }));
  for (const SceneObject& object : objects_)
    for (const DrawRange& range : meshes_[object.mesh].ranges)
      triangleCount_ += range.indexCount / 3;

  // Objects that a skin or morph targets move get their posed copies (MeshDeformer).
  deformed_.assign(objects_.size(), kNotDeformed);
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const Mesh& mesh = scene.meshes[objects_[i].mesh];
    const GpuMesh& gpuMesh = meshes_[objects_[i].mesh];
    const bool skinned = !mesh.skin.empty() && !objects_[i].joints.empty();
    if (!gpuMesh.ranges.empty() && (skinned || !mesh.targets.empty()))
      deformed_[i] = deformer_.add(mesh, objects_[i], gpuMesh.vertices, gpuMesh.weldedNormals);
  }
  deformer_.finish();

  // Frame slots: camera + lights UBO and set 0 each.
  const VkDeviceSize uboAlignment = context.properties().limits.minUniformBufferOffsetAlignment;
  lightsOffset_ = alignUp(sizeof(gpu::FrameUniforms), uboAlignment);
  shadowsOffset_ = alignUp(lightsOffset_ + sizeof(gpu::LightsUniforms), uboAlignment);
  const VkDeviceSize frameBytes = shadowsOffset_ + sizeof(gpu::ShadowUniforms);
  frames_.resize(frameSlots);
  for (uint32_t index = 0; index < frameSlots; ++index) updatePoses(frames_[index], index, scene);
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
    const VkDescriptorImageInfo rampInfo = toonLookupInfo(toonTextures_.ramp);
    const VkDescriptorImageInfo xtoonInfo = toonLookupInfo(toonTextures_.xtoon);
    const VkDescriptorBufferInfo shadowsInfo{.buffer = slot.uniforms.get(),
                                             .offset = shadowsOffset_,
                                             .range = sizeof(gpu::ShadowUniforms)};
    const std::array<VkWriteDescriptorSet, 5> writes{{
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
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = slot.set,
         .dstBinding = BINDING_TOON_RAMP,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
         .pImageInfo = &rampInfo},
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = slot.set,
         .dstBinding = BINDING_TOON_XTOON,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
         .pImageInfo = &xtoonInfo},
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = slot.set,
         .dstBinding = BINDING_SHADOWS,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
         .pBufferInfo = &shadowsInfo},
    }};
    vkUpdateDescriptorSets(device, writes.size(), writes.data(), 0, nullptr);
  }
}

GpuScene::GpuMesh GpuScene::uploadMesh(const Mesh& mesh, const Scene& scene) const {
  GpuMesh gpuMesh;
  const std::size_t triangles = mesh.indices.size() / 3;
  if (triangles == 0 || mesh.vertices.empty()) return gpuMesh;
  gpuMesh.bounds = computeBounds(mesh);
  gpuMesh.closed = isClosedSurface(mesh);
  for (uint32_t index : mesh.indices)
    if (index >= mesh.vertices.size()) throw Error("mesh '" + mesh.name + "': index out of range");
  gpuMesh.clusters = clusterBounds(mesh, gpuMesh.bounds);

  // Group triangles by (blending, material set, sidedness), keeping their order within each
  // group: one draw per group, the blended ones last. The material of a triangle is that
  // of its first vertex.
  using Key = std::tuple<bool, uint32_t, bool>;
  auto keyOf = [&](std::size_t triangle) {
    const uint32_t material = mesh.vertices[mesh.indices[triangle * 3]].material;
    if (material >= scene.materials.size())
      throw Error("mesh '" + mesh.name + "' uses material " + std::to_string(material) + " of " +
                  std::to_string(scene.materials.size()));
    const Material& m = scene.materials[material];
    return Key(m.blend, materialSetOf_[material], m.doubleSided);
  };
  std::vector<Key> keys(triangles);
  for (std::size_t t = 0; t < triangles; ++t) keys[t] = keyOf(t);
  std::vector<uint32_t> order(triangles);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return keys[a] < keys[b]; });
  std::vector<uint32_t> indices;
  indices.reserve(mesh.indices.size());
  for (std::size_t i = 0; i < triangles; ++i) {
    const uint32_t t = order[i];
    if (i == 0 || keys[t] != keys[order[i - 1]])
      gpuMesh.ranges.push_back({.firstIndex = uint32_t(indices.size()),
                                .materialSet = std::get<1>(keys[t]),
                                .doubleSided = std::get<2>(keys[t]),
                                .blend = std::get<0>(keys[t])});
    indices.insert(indices.end(), mesh.indices.begin() + t * 3, mesh.indices.begin() + t * 3 + 3);
    gpuMesh.ranges.back().indexCount += 3;
  }
  gpuMesh.hasBlend = gpuMesh.ranges.back().blend;
  gpuMesh.cutsItsShadow =
      std::any_of(mesh.indices.begin(), mesh.indices.end(), [&](uint32_t index) {
        const Material& material = scene.materials[mesh.vertices[index].material];
        return material.alphaCutoff.has_value() || material.blend;
      });

  // A deformable mesh is also what the skin and morph pre-pass reads.
  const VkBufferUsageFlags usage =
      VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
      (mesh.deformable() ? VkBufferUsageFlags(VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) : 0);
  gpuMesh.vertices = createBufferWithData(context_, mesh.vertices.data(),
                                          mesh.vertices.size() * sizeof(Vertex), usage);
  const std::vector<glm::vec3> welded = weldedNormals(mesh);
  gpuMesh.weldedNormals =
      createBufferWithData(context_, welded.data(), welded.size() * sizeof(glm::vec3), usage);
  gpuMesh.indices =
      createBufferWithData(context_, indices.data(), indices.size() * sizeof(uint32_t),
                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  return gpuMesh;
}

void GpuScene::recordMaterialUpdate(VkCommandBuffer commands, const Scene& scene) const {
  const std::size_t count = std::min<std::size_t>(scene.materials.size(), MAX_MATERIALS);
  if (count == 0) return;
  std::vector<gpu::MaterialUniforms> items(count);
  std::vector<gpu::ToonMaterialUniforms> toonItems(count);
  for (std::size_t i = 0; i < count; ++i) {
    items[i] = toGpu(scene.materials[i]);
    toonItems[i] = toonToGpu(scene.materials[i]);
  }
  // The frames before this one read the buffers in their shaders: the copy waits for them
  // (write after read), and this frame's shaders wait for the copy.
  constexpr VkPipelineStageFlags2 kReaders =
      VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  memoryDependency(commands, kReaders, VK_ACCESS_2_UNIFORM_READ_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT);
  // Both fit vkCmdUpdateBuffer's 64 KiB (MAX_MATERIALS items of 64 bytes or fewer).
  vkCmdUpdateBuffer(commands, materials_.get(), 0, count * sizeof(gpu::MaterialUniforms),
                    items.data());
  vkCmdUpdateBuffer(commands, toonMaterials_.get(), 0, count * sizeof(gpu::ToonMaterialUniforms),
                    toonItems.data());
  memoryDependency(commands, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kReaders,
                   VK_ACCESS_2_UNIFORM_READ_BIT);
}

void GpuScene::replaceToonLookups(const Scene& scene) {
  ToonTextures replaced = uploadToonTextures(context_, scene);
  for (FrameSlot& frame : frames_) {
    const VkDescriptorImageInfo rampInfo = toonLookupInfo(replaced.ramp);
    const VkDescriptorImageInfo xtoonInfo = toonLookupInfo(replaced.xtoon);
    const std::array<VkWriteDescriptorSet, 2> writes{{
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = frame.set,
         .dstBinding = BINDING_TOON_RAMP,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
         .pImageInfo = &rampInfo},
        {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
         .dstSet = frame.set,
         .dstBinding = BINDING_TOON_XTOON,
         .descriptorCount = 1,
         .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
         .pImageInfo = &xtoonInfo},
    }};
    vkUpdateDescriptorSets(context_.device(), static_cast<uint32_t>(writes.size()), writes.data(),
                           0, nullptr);
  }
  toonTextures_ = std::move(replaced);
}

void GpuScene::updateFrame(uint32_t slot, const Scene& scene, float aspect, uint32_t levels,
                           const ToonSettings& toon, const ShadowSettings& shadows,
                           ObjectRange shadowCasters) {
  FrameSlot& frame = frames_.at(slot);
  updatePoses(frame, slot, scene);
  frame.view = scene.camera.view();
  frame.projection = scene.camera.projection(aspect);
  frame.eye = scene.camera.eye;
  const float tanHalf = std::tan(glm::radians(scene.camera.verticalFovDegrees) * 0.5f);
  frame.nearReach =
      scene.camera.nearPlane * std::sqrt(1.0f + tanHalf * tanHalf * (1.0f + aspect * aspect));
  const float size = glm::radians(toon.specular.sizeDegrees);
  const float end =
      glm::radians(std::min(toon.specular.sizeDegrees + toon.specular.softnessDegrees, 90.0f));
  gpu::FrameUniforms frameUniforms{
      .view = frame.view,
      .projection = frame.projection,
      .shading = glm::uvec4(levels, 0, 0, 0),
      .toonSpecularColor = glm::vec4(toon.specular.color, 0.0f),
      .toonSpecularShape = glm::vec4(std::cos(size), std::cos(end), 0.0f, 0.0f),
      .rim = glm::vec4(toon.rim.color, toon.rim.width),
      .toonShade = glm::vec4(toon.shade.color, toon.shade.override ? 1.0f : 0.0f),
      .xtoon = xtoonUniforms(toon.xtoon, scene.camera),
      .clock = glm::vec4(std::isfinite(scene.seconds) ? scene.seconds : 0.0f, 0.0f, 0.0f, 0.0f)};
  // The heads' axes as their nodes stand this frame, turned into eye space.
  const glm::mat3 toEye(frame.view);
  for (std::size_t k = 0; k < scene.faceShadows.size() && k < MAX_FACE_SHADOWS; ++k) {
    const FaceShadow& face = scene.faceShadows[k];
    const auto [forward, right] = faceShadowAxes(scene, face);
    const float softness =
        std::isfinite(face.softness) ? std::clamp(face.softness, 0.0f, 1.0f) : 0.0f;
    frameUniforms.faceShadows[k] = {.forward = glm::vec4(glm::normalize(toEye * forward), softness),
                                    .right = glm::vec4(glm::normalize(toEye * right), 0.0f)};
  }
  gpu::LightsUniforms lights{};
  const std::size_t count = std::min<std::size_t>(scene.lights.size(), MAX_LIGHTS);
  frame.lightCount = static_cast<uint32_t>(count);
  lights.count = glm::uvec4(frame.lightCount, 0, 0, 0);
  for (std::size_t i = 0; i < count; ++i) lights.lights[i] = toGpu(scene.lights[i], frame.view);

  // Shadows: the maps' plan for the shadow pass, and what the lit shaders read of it
  // (nothing to plan with shadows off: the casters' box is not even needed).
  frame.shadowCasters = shadowCasters;
  frame.shadowPlan = {};
  if (shadows.enabled) {
    ShadowSettings plannable = shadows;  // a resolution out of range fails in the Renderer
    plannable.resolution =
        std::clamp(shadows.resolution, kMinShadowResolution, kMaxShadowResolution);
    frame.shadowPlan = planShadowMaps(std::span(scene.lights).first(count), plannable,
                                      worldBounds(frame, shadowCasters), scene.camera, aspect);
  }
  lights.count.y = validShadowPcf(shadows.pcf) ? (shadows.pcf - 1) / 2 : 0;
  gpu::ShadowUniforms shadowUniforms{};
  const glm::mat4 worldFromEye = glm::inverse(frame.view);
  shadowUniforms.worldFromEye = glm::mat4(glm::mat3(worldFromEye));
  for (const LightShadowMaps& maps : frame.shadowPlan.lights) {
    gpu::Light& light = lights.lights[maps.light];
    light.shadow = glm::vec4(float(maps.firstLayer), float(maps.layerCount), maps.bias,
                             maps.perspective ? 1.0f : 0.0f);
    light.shadowDepthRange = glm::vec4(maps.nearPlane, maps.farPlane, 0.0f, 0.0f);
    if (maps.layerCount == 1)
      shadowUniforms.lights[maps.light] = frame.shadowPlan.layers[maps.firstLayer] * worldFromEye;
  }
  char* mapped = static_cast<char*>(frame.uniforms.mapped);
  std::memcpy(mapped, &frameUniforms, sizeof(frameUniforms));
  std::memcpy(mapped + lightsOffset_, &lights, sizeof(lights));
  std::memcpy(mapped + shadowsOffset_, &shadowUniforms, sizeof(shadowUniforms));
}

void GpuScene::updatePoses(FrameSlot& frame, uint32_t slot, const Scene& scene) {
  if (scene.objects.size() != objects_.size())
    throw Error("the scene has " + std::to_string(scene.objects.size()) + " objects, " +
                std::to_string(objects_.size()) + " were uploaded");
  frame.transforms.resize(objects_.size());
  frame.bounds.resize(objects_.size());
  frame.mirrored.resize(objects_.size());
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    frame.transforms[i] = object.transform;
    const uint32_t mesh = objects_[i].mesh;
    // A skinned vertex's winding turns with its joints' matrices: a skeleton scaled by -1
    // mirrors the whole character. One front face per draw, so the joints vote.
    bool mirrored = glm::determinant(glm::mat3(object.transform)) < 0.0f;
    if (!scene.meshes[mesh].skin.empty() && !object.joints.empty()) {
      const auto flipping = std::count_if(
          object.joints.begin(), object.joints.end(),
          [](const glm::mat4& joint) { return glm::determinant(glm::mat3(joint)) < 0.0f; });
      if (2 * std::size_t(flipping) > object.joints.size()) mirrored = !mirrored;
    }
    frame.mirrored[i] = mirrored;
    if (deformed_[i] == kNotDeformed) {
      frame.bounds[i] = meshes_[mesh].bounds;
      continue;
    }
    frame.bounds[i] = deformedBounds(scene.meshes[mesh], meshes_[mesh].bounds, object);
    deformer_.updatePose(slot, deformed_[i], object);
  }
}

std::array<VkBuffer, 2> GpuScene::vertexBuffers(uint32_t slot, std::size_t i) const {
  if (deformed_[i] != kNotDeformed)
    return {deformer_.vertices(slot, deformed_[i]), deformer_.welded(slot, deformed_[i])};
  const GpuMesh& mesh = meshes_[objects_[i].mesh];
  return {mesh.vertices.get(), mesh.weldedNormals.get()};
}

Bounds GpuScene::worldBounds(const FrameSlot& frame, ObjectRange objects) const {
  Bounds bounds{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  const auto [first, end] = objectSpan(objects);
  for (std::size_t i = first; i < end; ++i) {
    const GpuMesh& mesh = meshes_[objects_[i].mesh];
    if (mesh.ranges.empty()) continue;
    const Bounds box = transformedBounds(frame.transforms[i], frame.bounds[i]);
    bounds.min = glm::min(bounds.min, box.min);
    bounds.max = glm::max(bounds.max, box.max);
  }
  if (glm::any(glm::greaterThan(bounds.min, bounds.max))) return Bounds{};
  return bounds;
}

bool GpuScene::hasCutOutCasters(uint32_t slot) const {
  const auto [first, end] = objectSpan(frames_.at(slot).shadowCasters);
  for (std::size_t i = first; i < end; ++i)
    if (meshes_[objects_[i].mesh].cutsItsShadow) return true;
  return false;
}

void GpuScene::drawShadowCasters(VkCommandBuffer commands, uint32_t slot, uint32_t layer,
                                 const ShadowCasterPipelines& pipelines) const {
  const FrameSlot& frame = frames_.at(slot);
  const glm::mat4& clipFromWorld = frame.shadowPlan.layers.at(layer);
  const auto [first, end] = objectSpan(frame.shadowCasters);
  VkPipeline bound = VK_NULL_HANDLE;
  bool frameBound = false;
  for (std::size_t i = first; i < end; ++i) {
    const GpuMesh& mesh = meshes_[objects_[i].mesh];
    if (mesh.ranges.empty()) continue;
    const bool cutOut = mesh.cutsItsShadow && pipelines.cutOut != VK_NULL_HANDLE;
    const VkPipeline pipeline = cutOut ? pipelines.cutOut : pipelines.opaque;
    const VkPipelineLayout layout = cutOut ? pipelines.cutOutLayout : pipelines.opaqueLayout;
    if (pipeline != bound) {
      vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
      // The cut-out reads the frame's clock, should MToon's UV animation move its alpha.
      if (cutOut && !frameBound)
        vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, SET_FRAME, 1,
                                &frame.set, 0, nullptr);
      frameBound = frameBound || cutOut;
    }
    bound = pipeline;
    const glm::mat4& transform = frame.transforms[i];
    const gpu::ShadowConstants constants{.clipFromObject = clipFromWorld * transform};
    vkCmdPushConstants(commands, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(constants),
                       &constants);
    // A closed mesh's far side from the light makes the same shadow as its near side, with
    // half the fragments of both and no lit face comparing against itself: front faces
    // culled. An open one (a floor, a leaf) casts with both.
    vkCmdSetFrontFace(
        commands, frame.mirrored[i] ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdSetCullMode(commands, mesh.closed ? VK_CULL_MODE_FRONT_BIT : VK_CULL_MODE_NONE);
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = vertexBuffers(slot, i)[0];
    vkCmdBindVertexBuffers(commands, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(commands, mesh.indices.get(), 0, VK_INDEX_TYPE_UINT32);
    if (cutOut) {
      // Each range with its material set: the cut-out reads the texture's alpha.
      for (const DrawRange& range : mesh.ranges) {
        vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, SET_MATERIAL, 1,
                                &materialSets_[range.materialSet], 0, nullptr);
        vkCmdDrawIndexed(commands, range.indexCount, 1, range.firstIndex, 0, 0);
      }
      continue;
    }
    // The ranges split the index buffer by material; depth needs none of that: one draw.
    const DrawRange& last = mesh.ranges.back();
    vkCmdDrawIndexed(commands, last.firstIndex + last.indexCount, 1, 0, 0, 0);
  }
}

std::pair<std::size_t, std::size_t> GpuScene::objectSpan(ObjectRange objects) const {
  const std::size_t first = std::min<std::size_t>(objects.first, objects_.size());
  return {first, first + std::min<std::size_t>(objects.count, objects_.size() - first)};
}

void GpuScene::markCoverage(uint32_t slot, ObjectRange objects, int32_t margin,
                            TileCover& cover) const {
  const FrameSlot& frame = frames_.at(slot);
  const glm::mat4 clipFromWorld = frame.projection * frame.view;
  const auto [first, end] = objectSpan(objects);
  for (std::size_t i = first; i < end; ++i) {
    const GpuMesh& mesh = meshes_[objects_[i].mesh];
    if (mesh.ranges.empty()) continue;
    // A posed mesh's clusters moved with it: only its whole box is known.
    const std::span<const Bounds> clusters = deformed_[i] == kNotDeformed
                                                 ? std::span<const Bounds>(mesh.clusters)
                                                 : std::span<const Bounds>();
    if (!markProjected(cover, clipFromWorld * frame.transforms[i], frame.bounds[i], clusters,
                       margin)) {
      cover.markAll();
      return;
    }
  }
}

namespace {

// A closed mesh hides its back faces behind its front faces from any eye outside it, as
// long as the near plane does not cut it open: so when the eye is farther than the near
// plane's reach from the object's world box, culling the back faces of a double-sided
// mesh changes no pixel and halves the triangles the rasterizer sets up (Venus, one
// closed double-sided mesh of 31K triangles: docs/performance.md).
bool backFacesHidden(const glm::vec3& eye, float nearReach, const glm::mat4& transform,
                     const Bounds& bounds) {
  const Bounds world = transformedBounds(transform, bounds);
  const glm::vec3 margin(nearReach * 1.01f + 1e-4f);
  return glm::any(glm::lessThan(eye, world.min - margin)) ||
         glm::any(glm::greaterThan(eye, world.max + margin));
}

}  // namespace

bool GpuScene::hasBlendedSurfaces(ObjectRange objects) const {
  const auto [first, end] = objectSpan(objects);
  for (std::size_t i = first; i < end; ++i)
    if (meshes_[objects_[i].mesh].hasBlend) return true;
  return false;
}

std::vector<std::size_t> GpuScene::drawOrder(const FrameSlot& frame,
                                             const DrawOptions& options) const {
  const auto [first, end] = objectSpan(options.objects);
  std::vector<std::size_t> order;
  for (std::size_t i = first; i < end; ++i)
    if (options.surfaces != DrawnSurfaces::Blended || meshes_[objects_[i].mesh].hasBlend)
      order.push_back(i);
  if (options.surfaces == DrawnSurfaces::Blended) {
    // Eye-space z of each box centre: the most negative is the farthest, drawn first.
    std::vector<float> depth(objects_.size(), 0.0f);
    for (const std::size_t i : order)
      depth[i] = (frame.view * frame.transforms[i] * glm::vec4(frame.bounds[i].center(), 1.0f)).z;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  }
  return order;
}

void GpuScene::draw(VkCommandBuffer commands, uint32_t slot, VkPipelineLayout layout,
                    const DrawOptions& options) const {
  const FrameSlot& frame = frames_.at(slot);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, SET_FRAME, 1,
                          &frame.set, 0, nullptr);
  for (const std::size_t i : drawOrder(frame, options)) {
    const GpuMesh& mesh = meshes_[objects_[i].mesh];
    if (mesh.ranges.empty()) continue;
    const glm::mat4& transform = frame.transforms[i];
    const gpu::DrawConstants constants{
        .model = transform, .normalMatrix = glm::mat3x4(eyeNormalMatrix(frame.view, transform))};
    vkCmdPushConstants(commands, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(constants),
                       &constants);
    // A mirroring transform (or skin) turns counter-clockwise triangles clockwise on screen.
    const bool mirrored = frame.mirrored[i];
    vkCmdSetFrontFace(commands, options.clockwiseFrontFaces != mirrored
                                    ? VK_FRONT_FACE_CLOCKWISE
                                    : VK_FRONT_FACE_COUNTER_CLOCKWISE);
    const std::array<VkDeviceSize, 2> offsets{0, 0};
    const std::array<VkBuffer, 2> buffers = vertexBuffers(slot, i);
    vkCmdBindVertexBuffers(commands, 0, options.weldedNormals ? 2 : 1, buffers.data(),
                           offsets.data());
    vkCmdBindIndexBuffer(commands, mesh.indices.get(), 0, VK_INDEX_TYPE_UINT32);
    // With the winding toggled, "back" faces are the near side: never culled when
    // double-sided, or the picture would change.
    const bool cullDoubleSided =
        options.cullBackFaces && !options.clockwiseFrontFaces && mesh.closed &&
        backFacesHidden(frame.eye, frame.nearReach, transform, frame.bounds[i]);
    for (const DrawRange& range : mesh.ranges) {
      if ((options.surfaces == DrawnSurfaces::Opaque && range.blend) ||
          (options.surfaces == DrawnSurfaces::Blended && !range.blend))
        continue;
      vkCmdSetCullMode(commands, options.cullFrontFaces ? VK_CULL_MODE_FRONT_BIT
                                 : options.cullBackFaces && (!range.doubleSided || cullDoubleSided)
                                     ? VK_CULL_MODE_BACK_BIT
                                     : VK_CULL_MODE_NONE);
      vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, SET_MATERIAL, 1,
                              &materialSets_[range.materialSet], 0, nullptr);
      vkCmdDrawIndexed(commands, range.indexCount, 1, range.firstIndex, 0, 0);
    }
  }
}

}  // namespace celvk

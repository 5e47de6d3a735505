// CPU-side triangle mesh: what the GPU upload reads. No Vulkan here.
// Triangles are indexed lists, counter-clockwise when seen from the side the normal
// points to (the front face the pipelines cull against). Each vertex carries the index of
// its material, as in the paper's data structure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shaders/shared/interface.h"

namespace celvk {

using Vertex = gpu::Vertex;

inline constexpr std::uint32_t kWhite = 0xFFFFFFFFu;  // Vertex::color when a model has none

// A vertex at `position` with `normal`, no texture coordinates, white, material 0.
inline Vertex makeVertex(const glm::vec3& position, const glm::vec3& normal) {
  return Vertex{position, normal, glm::vec2(0.0f), glm::vec2(0.0f), kWhite, 0u};
}

// A vertex's skin: up to four joints (indices into its object's SceneObject::joints) and
// their weights, which sum to 1.
struct SkinInfluence {
  glm::uvec4 joints{0u};
  glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};
};

// A morph target: per-vertex offsets added, times the target's weight, to the base mesh.
// An empty array offsets nothing.
struct MorphTarget {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

struct Mesh {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle
  // Deformation (scene/rig.h poses it, the GPU applies it): one influence per vertex or
  // none; morph targets with one offset per vertex in each array they have.
  std::vector<SkinInfluence> skin;
  std::vector<MorphTarget> targets;

  bool deformable() const { return !skin.empty() || !targets.empty(); }

  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};

  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
  // Corner i of 8: bit 0 picks max.x, bit 1 max.y, bit 2 max.z.
  glm::vec3 corner(int i) const {
    return {(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
  }
};

// Axis-aligned bounds of the vertex positions; a zero box at the origin when empty.
Bounds computeBounds(const Mesh& mesh);

// The box of `box`'s eight corners under the affine `transform`: holds every point of
// `box` transformed.
Bounds transformedBounds(const glm::mat4& transform, const Bounds& box);

}  // namespace celvk

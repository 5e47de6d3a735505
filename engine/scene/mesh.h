// CPU-side triangle mesh: what the GPU upload reads. No Vulkan here.
// Triangles are indexed lists, counter-clockwise when seen from the side the normal
// points to (the front face the pipelines cull against).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shared/interface.h"

namespace celvk {

using Vertex = gpu::Vertex;

struct Mesh {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle

  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};

  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
};

// Axis-aligned bounds of the vertex positions; a zero box at the origin when empty.
Bounds computeBounds(const Mesh& mesh);

}  // namespace celvk

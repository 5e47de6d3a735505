// Mesh helpers that only read a Mesh: its axis-aligned bounds. Generators live in
// builtin_meshes.cpp, file loaders in io/.
#include "engine/scene/mesh.h"

#include <cmath>

#include <glm/common.hpp>

namespace celvk {

Bounds computeBounds(const Mesh& mesh) {
  // An empty mesh keeps the default zero box: callers frame the camera on center() and
  // radius(), and infinities from an "inverted" box would poison those.
  if (mesh.vertices.empty()) return Bounds{};
  Bounds bounds{mesh.vertices.front().position, mesh.vertices.front().position};
  for (const Vertex& vertex : mesh.vertices) {
    bounds.min = glm::min(bounds.min, vertex.position);
    bounds.max = glm::max(bounds.max, vertex.position);
  }
  return bounds;
}

Bounds transformedBounds(const glm::mat4& transform, const Bounds& box) {
  Bounds result{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p = glm::vec3(transform * glm::vec4(box.corner(corner), 1.0f));
    result.min = glm::min(result.min, p);
    result.max = glm::max(result.max, p);
  }
  return result;
}

}  // namespace celvk

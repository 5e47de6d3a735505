#include "engine/scene/mesh_clusters.h"

#include <algorithm>
#include <cmath>

namespace celvk {

std::vector<Bounds> clusterBounds(const Mesh& mesh, const Bounds& bounds, int cellsAlongLongest) {
  const std::size_t triangles = mesh.triangleCount();
  if (triangles == 0) return {};
  const glm::vec3 extent = bounds.max - bounds.min;
  const float longest = std::max({extent.x, extent.y, extent.z});
  const int cells = std::max(cellsAlongLongest, 1);
  // A flat or point-like mesh gets one cell along its thin sides.
  const float cell = longest > 0.0f ? longest / float(cells) : 1.0f;
  glm::ivec3 dims;
  for (int axis = 0; axis < 3; ++axis)
    dims[axis] = std::clamp(int(std::ceil(extent[axis] / cell)), 1, cells);

  struct Bucket {
    Bounds box{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    bool used = false;
  };
  std::vector<Bucket> buckets(std::size_t(dims.x) * dims.y * dims.z);
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::vec3& a = mesh.vertices[mesh.indices[t * 3]].position;
    const glm::vec3& b = mesh.vertices[mesh.indices[t * 3 + 1]].position;
    const glm::vec3& c = mesh.vertices[mesh.indices[t * 3 + 2]].position;
    const glm::vec3 cellOf = ((a + b + c) / 3.0f - bounds.min) / cell;
    const glm::ivec3 index = glm::clamp(glm::ivec3(glm::floor(cellOf)), glm::ivec3(0), dims - 1);
    Bucket& bucket = buckets[(std::size_t(index.z) * dims.y + index.y) * dims.x + index.x];
    bucket.used = true;
    bucket.box.min = glm::min(bucket.box.min, glm::min(a, glm::min(b, c)));
    bucket.box.max = glm::max(bucket.box.max, glm::max(a, glm::max(b, c)));
  }
  std::vector<Bounds> clusters;
  for (const Bucket& bucket : buckets)
    if (bucket.used) clusters.push_back(bucket.box);
  return clusters;
}

}  // namespace celvk

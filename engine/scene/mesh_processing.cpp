// Validation, degenerate-triangle removal and normal generation for loaded meshes.
#include "engine/scene/mesh_processing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>

#include "engine/core/check.h"

namespace celvk {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Twice the triangle's area times its unit normal.
glm::vec3 areaNormal(const Mesh& mesh, std::size_t triangle) {
  const glm::vec3& a = mesh.vertices[mesh.indices[triangle * 3 + 0]].position;
  const glm::vec3& b = mesh.vertices[mesh.indices[triangle * 3 + 1]].position;
  const glm::vec3& c = mesh.vertices[mesh.indices[triangle * 3 + 2]].position;
  return glm::cross(b - a, c - a);
}

struct PositionHash {
  std::size_t operator()(const glm::vec3& p) const {
    const std::hash<float> h;
    return h(p.x) ^ (h(p.y) * 31u) ^ (h(p.z) * 131u);
  }
};

}  // namespace

MeshRepairs validateMesh(Mesh& mesh, std::uint32_t materialCount) {
  if (mesh.vertices.size() > kMaxMeshVertices)
    throw Error("mesh '" + mesh.name + "' has " + std::to_string(mesh.vertices.size()) +
                " vertices, more than the " + std::to_string(kMaxMeshVertices) + " allowed");
  if (mesh.indices.size() > kMaxMeshIndices)
    throw Error("mesh '" + mesh.name + "' has " + std::to_string(mesh.indices.size() / 3) +
                " triangles, more than the " + std::to_string(kMaxMeshIndices / 3) + " allowed");
  if (mesh.indices.size() % 3 != 0)
    throw Error("mesh '" + mesh.name + "' has " + std::to_string(mesh.indices.size()) +
                " indices, not a multiple of 3");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vertex& vertex = mesh.vertices[i];
    if (!finite(vertex.position))
      throw Error("mesh '" + mesh.name + "': vertex " + std::to_string(i) +
                  " has a NaN or infinite position");
    if (!finite(vertex.normal))
      throw Error("mesh '" + mesh.name + "': vertex " + std::to_string(i) +
                  " has a NaN or infinite normal");
    if (!std::isfinite(vertex.texcoord.x) || !std::isfinite(vertex.texcoord.y))
      throw Error("mesh '" + mesh.name + "': vertex " + std::to_string(i) +
                  " has a NaN or infinite texture coordinate");
    if (vertex.material >= materialCount)
      throw Error("mesh '" + mesh.name + "': vertex " + std::to_string(i) + " uses material " +
                  std::to_string(vertex.material) + " of " + std::to_string(materialCount));
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.vertices.size())
      throw Error("mesh '" + mesh.name + "': index " + std::to_string(mesh.indices[i]) +
                  " is out of range (" + std::to_string(mesh.vertices.size()) + " vertices)");
  }

  // Zero-area triangles draw nothing but break normal generation and edge detection.
  MeshRepairs repairs;
  std::size_t kept = 0;
  for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const glm::vec3 normal = areaNormal(mesh, t);
    if (glm::dot(normal, normal) <= 0.0f || !finite(normal)) {
      repairs.degenerateTrianglesRemoved++;
      continue;
    }
    for (int k = 0; k < 3; ++k) mesh.indices[kept * 3 + k] = mesh.indices[t * 3 + k];
    kept++;
  }
  mesh.indices.resize(kept * 3);
  return repairs;
}

void generateSmoothNormals(Mesh& mesh) {
  std::unordered_map<glm::vec3, glm::vec3, PositionHash> byPosition;
  byPosition.reserve(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const glm::vec3 normal = areaNormal(mesh, t);  // area weighting: big faces count more
    for (int k = 0; k < 3; ++k)
      byPosition[mesh.vertices[mesh.indices[t * 3 + k]].position] += normal;
  }
  for (Vertex& vertex : mesh.vertices) {
    const auto found = byPosition.find(vertex.position);
    const glm::vec3 sum = found == byPosition.end() ? glm::vec3(0.0f) : found->second;
    const float length = glm::length(sum);
    vertex.normal = length > 0.0f && std::isfinite(length) ? sum / length : glm::vec3(0, 0, 1);
  }
}

std::vector<glm::vec3> weldedNormals(const Mesh& mesh) {
  // Only vertices that share their position with another one can tear the hull: a vertex
  // alone at its position keeps its own normal, shared by every triangle that uses it.
  // Sorting by position finds the shared ones without hashing every corner.
  const std::size_t count = mesh.vertices.size();
  std::vector<uint32_t> order(count);
  for (uint32_t i = 0; i < count; ++i) order[i] = i;
  auto position = [&](uint32_t i) {
    const glm::vec3& p = mesh.vertices[i].position;
    return std::array<float, 3>{p.x, p.y, p.z};
  };
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return position(a) < position(b); });
  std::vector<uint32_t> group(count);  // the first vertex (in `order`) at the same position
  std::vector<bool> shared(count, false);
  for (std::size_t i = 0; i < count; ++i) {
    const bool same =
        i > 0 && mesh.vertices[order[i]].position == mesh.vertices[order[i - 1]].position;
    group[order[i]] = same ? group[order[i - 1]] : order[i];
    if (same) shared[order[i]] = shared[order[i - 1]] = true;
  }

  // Shared positions: the angle-weighted face normals around the position (a cube corner
  // then averages its three faces equally, however each face is split into triangles).
  std::vector<glm::vec3> sums(count, glm::vec3(0.0f));
  for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const uint32_t* corner = &mesh.indices[t * 3];
    if (!shared[corner[0]] && !shared[corner[1]] && !shared[corner[2]]) continue;
    const glm::vec3 normal = areaNormal(mesh, t);
    const float length = glm::length(normal);
    if (!(length > 0.0f) || !std::isfinite(length)) continue;
    for (int k = 0; k < 3; ++k) {
      if (!shared[corner[k]]) continue;
      const glm::vec3& p = mesh.vertices[corner[k]].position;
      const glm::vec3 a = mesh.vertices[corner[(k + 1) % 3]].position - p;
      const glm::vec3 b = mesh.vertices[corner[(k + 2) % 3]].position - p;
      const float cosine = glm::dot(a, b) / std::sqrt(glm::dot(a, a) * glm::dot(b, b));
      const float angle = std::acos(std::clamp(cosine, -1.0f, 1.0f));
      if (std::isfinite(angle)) sums[group[corner[k]]] += normal / length * angle;
    }
  }
  std::vector<glm::vec3> normals(count);
  for (std::size_t v = 0; v < count; ++v) {
    // Where opposite faces cancel (a two-sided sheet) the vertex keeps its own normal.
    const glm::vec3 sum = shared[v] ? sums[group[v]] : mesh.vertices[v].normal;
    const float length = glm::length(sum);
    normals[v] = length > 1e-6f && std::isfinite(length) ? sum / length : mesh.vertices[v].normal;
  }
  return normals;
}

void normalizeNormals(Mesh& mesh) {
  std::vector<glm::vec3> faceNormal(mesh.vertices.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const glm::vec3 normal = areaNormal(mesh, t);
    for (int k = 0; k < 3; ++k) faceNormal[mesh.indices[t * 3 + k]] = normal;
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    glm::vec3& normal = mesh.vertices[i].normal;
    float length = glm::length(normal);
    if (!(length > 1e-12f) || !std::isfinite(length)) {
      normal = faceNormal[i];
      length = glm::length(normal);
    }
    normal = length > 0.0f && std::isfinite(length) ? normal / length : glm::vec3(0, 0, 1);
  }
}

}  // namespace celvk

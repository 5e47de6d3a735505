// Validation, degenerate-triangle removal and normal generation for loaded meshes.
#include "scene/mesh_processing.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/check.h"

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
  std::unordered_map<glm::vec3, glm::vec3, PositionHash> byPosition;
  byPosition.reserve(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const glm::vec3 normal = areaNormal(mesh, t);
    const float length = glm::length(normal);
    if (!(length > 0.0f) || !std::isfinite(length)) continue;
    for (int k = 0; k < 3; ++k) {
      // The angle at this corner: a cube corner then averages its three faces equally,
      // however each face is split into triangles.
      const glm::vec3& p = mesh.vertices[mesh.indices[t * 3 + k]].position;
      const glm::vec3 a = mesh.vertices[mesh.indices[t * 3 + (k + 1) % 3]].position - p;
      const glm::vec3 b = mesh.vertices[mesh.indices[t * 3 + (k + 2) % 3]].position - p;
      const float cosine = glm::dot(a, b) / (glm::length(a) * glm::length(b));
      const float angle = std::acos(std::clamp(cosine, -1.0f, 1.0f));
      if (std::isfinite(angle)) byPosition[p] += normal / length * angle;
    }
  }
  std::vector<glm::vec3> normals(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto found = byPosition.find(mesh.vertices[i].position);
    const glm::vec3 sum = found == byPosition.end() ? glm::vec3(0.0f) : found->second;
    const float length = glm::length(sum);
    // A vertex of no triangle, or where opposite faces cancel (a two-sided sheet), keeps
    // its own normal.
    normals[i] = length > 1e-6f && std::isfinite(length) ? sum / length : mesh.vertices[i].normal;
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

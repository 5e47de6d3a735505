#include "engine/scene/mesh_topology.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace celvk {
namespace {

// Exact positions: seams split in the file repeat the same floats bit for bit.
struct PositionKey {
  std::uint32_t bits[3];
  bool operator==(const PositionKey& other) const {
    return std::memcmp(bits, other.bits, sizeof(bits)) == 0;
  }
};

struct PositionKeyHash {
  std::size_t operator()(const PositionKey& key) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t word : key.bits) h = (h ^ word) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

PositionKey keyOf(const glm::vec3& p) {
  // -0.0 and 0.0 are the same point.
  const glm::vec3 q = p + glm::vec3(0.0f);
  PositionKey key;
  std::memcpy(key.bits, &q, sizeof(key.bits));
  return key;
}

}  // namespace

bool isClosedSurface(const Mesh& mesh) {
  if (mesh.indices.size() < 3) return false;
  std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> ids;
  ids.reserve(mesh.vertices.size());
  std::vector<std::uint32_t> welded(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    welded[i] =
        ids.emplace(keyOf(mesh.vertices[i].position), std::uint32_t(ids.size())).first->second;

  // Closed and consistently wound: every directed edge a->b appears once, and its twin b->a
  // too. Sorted keys rather than a hash map of counts: a third of the time on a 30k-triangle
  // model, which celvk-demo spends before its first frame.
  std::vector<std::uint64_t> directed;
  directed.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t corner[3] = {welded[mesh.indices[t]], welded[mesh.indices[t + 1]],
                                     welded[mesh.indices[t + 2]]};
    // A triangle with two corners at one position (a sphere's pole) covers no area.
    if (corner[0] == corner[1] || corner[1] == corner[2] || corner[2] == corner[0]) continue;
    for (int k = 0; k < 3; ++k)
      directed.push_back((std::uint64_t(corner[k]) << 32) | corner[(k + 1) % 3]);
  }
  if (directed.empty()) return false;
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) return false;
  for (const std::uint64_t edge : directed)
    if (!std::binary_search(directed.begin(), directed.end(), (edge << 32) | (edge >> 32)))
      return false;
  return true;
}

}  // namespace celvk

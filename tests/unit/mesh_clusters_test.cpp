// Unit tests for clusterBounds(): every triangle must lie inside a cluster box (or the
// outline would lose the lines around it), the boxes must be much tighter than the mesh's
// box, and their number must stay bounded however many triangles there are. Pure CPU.
#include "engine/scene/mesh_clusters.h"

#include <gtest/gtest.h>

#include "engine/scene/builtin_meshes.h"

namespace celvk {
namespace {

bool inside(const glm::vec3& p, const Bounds& box) {
  return glm::all(glm::greaterThanEqual(p, box.min)) && glm::all(glm::lessThanEqual(p, box.max));
}

float volume(const Bounds& box) {
  const glm::vec3 size = box.max - box.min;
  return size.x * size.y * size.z;
}

void expectEveryTriangleInsideACluster(const Mesh& mesh, const std::vector<Bounds>& clusters) {
  std::size_t outside = 0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    bool found = false;
    for (const Bounds& box : clusters) {
      bool all = true;
      for (int v = 0; v < 3; ++v)
        all = all && inside(mesh.vertices[mesh.indices[t * 3 + v]].position, box);
      if (all) {
        found = true;
        break;
      }
    }
    outside += !found;
  }
  EXPECT_EQ(outside, 0u) << mesh.name;
}

TEST(MeshClusters, HoldEveryTriangleAndAreTighterThanTheBox) {
  for (const char* name : {"sphere", "torus", "cube", "knot"}) {
    const Mesh mesh = *makeBuiltinMesh(name);
    const Bounds bounds = computeBounds(mesh);
    const std::vector<Bounds> clusters = clusterBounds(mesh, bounds);
    ASSERT_FALSE(clusters.empty()) << name;
    EXPECT_LE(clusters.size(), std::size_t(kClusterCells * kClusterCells * kClusterCells));
    expectEveryTriangleInsideACluster(mesh, clusters);
    float total = 0.0f;
    for (const Bounds& box : clusters) {
      EXPECT_TRUE(inside(box.min, bounds) && inside(box.max, bounds)) << name;
      total += volume(box);
    }
    // Surfaces: the boxes hug the surface (with the triangles reaching out of their cells), far
    // from filling the mesh's box.
    EXPECT_LT(total, 0.5f * volume(bounds)) << name;
  }
}

TEST(MeshClusters, StayBoundedOnAMillionTriangles) {
  const Mesh knot = *makeBuiltinMesh("knot", 256);
  ASSERT_GE(knot.triangleCount(), 1000000u);
  const std::vector<Bounds> clusters = clusterBounds(knot, computeBounds(knot));
  // A surface meets about 6 x 16^2 of the 16^3 cells at most.
  EXPECT_LE(clusters.size(), 6u * kClusterCells * kClusterCells);
  EXPECT_GT(clusters.size(), 100u);
}

TEST(MeshClusters, FlatAndEmptyMeshes) {
  Mesh quad;
  quad.name = "quad";
  for (const glm::vec3 p :
       {glm::vec3(0, 0, 0), glm::vec3(4, 0, 0), glm::vec3(4, 1, 0), glm::vec3(0, 1, 0)})
    quad.vertices.push_back(makeVertex(p, glm::vec3(0, 0, 1)));
  quad.indices = {0, 1, 2, 0, 2, 3};
  const std::vector<Bounds> clusters = clusterBounds(quad, computeBounds(quad), 4);
  ASSERT_FALSE(clusters.empty());
  EXPECT_LE(clusters.size(), 2u);  // two triangles, one grid layer in y and z
  expectEveryTriangleInsideACluster(quad, clusters);

  EXPECT_TRUE(clusterBounds(Mesh{}, Bounds{}).empty());
}

}  // namespace
}  // namespace celvk

// Unit tests for the built-in mesh generators and computeBounds: topology (closed, consistently
// wound), geometry (unit normals that agree with the winding, exact surfaces) and the documented
// tessellation formulas. Pure CPU, no Vulkan.
#include "engine/scene/builtin_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

namespace celvk {
namespace {

constexpr float kUnitTolerance = 1e-4f;

glm::vec3 corner(const Mesh& mesh, std::size_t triangle, int k) {
  return mesh.vertices[mesh.indices[3 * triangle + k]].position;
}

glm::vec3 geometricNormal(const Mesh& mesh, std::size_t triangle) {
  const glm::vec3 a = corner(mesh, triangle, 0);
  return glm::cross(corner(mesh, triangle, 1) - a, corner(mesh, triangle, 2) - a);
}

// Maps each vertex to the first vertex at the same (quantized) position, so duplicated seam or
// hard-edge vertices count as one for the edge checks.
std::vector<std::uint32_t> weldByPosition(const Mesh& mesh) {
  constexpr float kCellsPerUnit = 1e4f;
  std::map<std::tuple<long, long, long>, std::uint32_t> firstAt;
  std::vector<std::uint32_t> welded(mesh.vertices.size());
  for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
    const glm::vec3 p = mesh.vertices[v].position * kCellsPerUnit;
    const auto key = std::make_tuple(std::lround(p.x), std::lround(p.y), std::lround(p.z));
    welded[v] = firstAt.try_emplace(key, v).first->second;
  }
  return welded;
}

// Volume by the divergence theorem: positive only if the triangles face outward.
double signedVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::dvec3 a{corner(mesh, t, 0)}, b{corner(mesh, t, 1)}, c{corner(mesh, t, 2)};
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

void expectWellFormed(const Mesh& mesh) {
  SCOPED_TRACE(mesh.name);
  ASSERT_FALSE(mesh.vertices.empty());
  ASSERT_FALSE(mesh.indices.empty());
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertices.size());

  for (const Vertex& vertex : mesh.vertices) {
    ASSERT_NEAR(glm::length(vertex.normal), 1.0f, kUnitTolerance);
  }

  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::vec3 geometric = geometricNormal(mesh, t);
    ASSERT_GT(glm::length(geometric), 1e-9f) << "zero-area triangle " << t;
    glm::vec3 averageNormal{0.0f};
    for (int k = 0; k < 3; ++k) averageNormal += mesh.vertices[mesh.indices[3 * t + k]].normal;
    ASSERT_GT(glm::dot(geometric, averageNormal), 0.0f) << "triangle " << t << " wound backwards";
  }
}

// Closed and consistently wound: every undirected edge (by position) borders exactly two
// triangles, and they traverse it in opposite directions.
void expectClosed(const Mesh& mesh) {
  SCOPED_TRACE(mesh.name);
  const std::vector<std::uint32_t> welded = weldByPosition(mesh);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> undirected;
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t from = welded[mesh.indices[3 * t + k]];
      const std::uint32_t to = welded[mesh.indices[3 * t + (k + 1) % 3]];
      ASSERT_NE(from, to) << "triangle " << t << " has coincident corners";
      ++undirected[std::minmax(from, to)];
      ASSERT_TRUE(directed.insert({from, to}).second)
          << "edge used twice in the same direction, triangle " << t;
    }
  }
  for (const auto& [edge, count] : undirected) {
    ASSERT_EQ(count, 2) << "edge " << edge.first << "-" << edge.second;
  }
}

Mesh builtin(std::string_view name, std::uint32_t detail = 0) {
  std::optional<Mesh> mesh = makeBuiltinMesh(name, detail);
  EXPECT_TRUE(mesh.has_value()) << name;
  return mesh ? std::move(*mesh) : Mesh{};
}

TEST(BuiltinMeshes, ListsTheFourMeshes) {
  std::vector<std::string> names;
  for (const BuiltinMeshInfo& info : builtinMeshes()) {
    names.emplace_back(info.name);
    EXPECT_FALSE(info.description.empty()) << info.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"sphere", "torus", "cube", "knot"}));
}

TEST(BuiltinMeshes, EveryMeshIsWellFormedAndClosed) {
  for (const BuiltinMeshInfo& info : builtinMeshes()) {
    for (std::uint32_t detail : {0u, 1u, 3u, 7u, 16u}) {
      SCOPED_TRACE(detail);
      const Mesh mesh = builtin(info.name, detail);
      EXPECT_EQ(mesh.name, info.name);
      expectWellFormed(mesh);
      expectClosed(mesh);
      EXPECT_GT(signedVolume(mesh), 0.0) << info.name << " faces inward";
    }
  }
}

TEST(BuiltinMeshes, UnknownNameIsNullopt) {
  EXPECT_FALSE(makeBuiltinMesh("nope").has_value());
  EXPECT_FALSE(makeBuiltinMesh("").has_value());
  EXPECT_FALSE(makeBuiltinMesh("Sphere").has_value());
}

TEST(Sphere, VerticesOnTheUnitSphereWithNormalEqualToPosition) {
  const Mesh mesh = builtin("sphere");
  for (const Vertex& vertex : mesh.vertices) {
    EXPECT_NEAR(glm::length(vertex.position), 1.0f, 1e-5f);
    EXPECT_LT(glm::length(vertex.normal - vertex.position), 1e-6f);
  }
  // A fine sphere's volume approaches 4/3 pi from below (inscribed polyhedron).
  const double volume = signedVolume(mesh);
  EXPECT_LT(volume, 4.0 / 3.0 * std::numbers::pi);
  EXPECT_GT(volume, 0.99 * 4.0 / 3.0 * std::numbers::pi);
}

TEST(Sphere, BoundsAreTheUnitCube) {
  const Bounds bounds = computeBounds(builtin("sphere"));
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(bounds.min[axis], -1.0f, 1e-5f);
    EXPECT_NEAR(bounds.max[axis], 1.0f, 1e-5f);
  }
  EXPECT_LT(glm::length(bounds.center()), 1e-5f);
}

TEST(Sphere, TriangleCountFollowsTheFormula) {
  for (auto [segments, rings] : {std::pair{3u, 2u}, {4u, 3u}, {10u, 7u}, {64u, 32u}}) {
    const Mesh mesh = makeSphere(segments, rings);
    EXPECT_EQ(mesh.triangleCount(), 2u * segments * (rings - 1));
    EXPECT_EQ(mesh.vertices.size(), 2u + segments * (rings - 1));
    expectWellFormed(mesh);
    expectClosed(mesh);
  }
  // Below the minimums the counts clamp to 3 x 2.
  EXPECT_EQ(makeSphere(0, 0).triangleCount(), 2u * 3u * 1u);
  EXPECT_EQ(builtin("sphere").triangleCount(), 2u * 64u * 31u);
  EXPECT_EQ(builtin("sphere", 40).triangleCount(), 2u * 40u * 19u);
}

TEST(Torus, VerticesOnTheTorusSurface) {
  const float major = 1.5f, minor = 0.25f;
  const Mesh mesh = makeTorus(major, minor, 48, 24);
  expectWellFormed(mesh);
  expectClosed(mesh);
  for (const Vertex& vertex : mesh.vertices) {
    const glm::vec3 p = vertex.position;
    const glm::vec3 core = major * glm::normalize(glm::vec3{p.x, 0.0f, p.z});
    EXPECT_NEAR(glm::length(p - core), minor, 1e-5f);
    EXPECT_LT(glm::length(vertex.normal - (p - core) / minor), 1e-4f);
  }
  const Bounds bounds = computeBounds(mesh);
  EXPECT_NEAR(bounds.max.y, minor, 1e-5f);
  EXPECT_NEAR(bounds.min.y, -minor, 1e-5f);
  EXPECT_NEAR(bounds.max.x, major + minor, 1e-5f);
  const double exact = 2.0 * std::numbers::pi * std::numbers::pi * major * minor * minor;
  EXPECT_NEAR(signedVolume(mesh), exact, 0.05 * exact);
}

TEST(Torus, TriangleCountFollowsTheFormula) {
  EXPECT_EQ(makeTorus(1.0f, 0.4f, 5, 4).triangleCount(), 2u * 5u * 4u);
  EXPECT_EQ(makeTorus(1.0f, 0.4f, 1, 1).triangleCount(), 2u * 3u * 3u);
  EXPECT_EQ(builtin("torus").triangleCount(), 2u * 64u * 32u);
  EXPECT_EQ(builtin("torus", 20).triangleCount(), 2u * 20u * 10u);
}

TEST(Cube, TwentyFourVerticesTwelveTrianglesSixNormals) {
  const Mesh mesh = makeCube(0.5f);
  EXPECT_EQ(mesh.vertices.size(), 24u);
  EXPECT_EQ(mesh.triangleCount(), 12u);
  std::set<std::tuple<float, float, float>> normals;
  for (const Vertex& vertex : mesh.vertices) {
    normals.insert({vertex.normal.x, vertex.normal.y, vertex.normal.z});
    // Flat faces: the normal's axis is the one coordinate at +-halfExtent with that sign.
    EXPECT_FLOAT_EQ(glm::dot(vertex.position, vertex.normal), 0.5f);
  }
  EXPECT_EQ(normals.size(), 6u);
  const Bounds bounds = computeBounds(mesh);
  EXPECT_EQ(bounds.min, glm::vec3(-0.5f));
  EXPECT_EQ(bounds.max, glm::vec3(0.5f));
  EXPECT_NEAR(signedVolume(mesh), 1.0, 1e-6);
  expectWellFormed(mesh);
  expectClosed(mesh);
}

TEST(TorusKnot, TubeIsCircularAroundTheCurveAndFitsTheDocumentedRadius) {
  const std::uint32_t tubular = 128, radial = 12;
  const float tubeRadius = 0.3f;
  const Mesh mesh = makeTorusKnot(2, 3, tubeRadius, tubular, radial);
  ASSERT_EQ(mesh.vertices.size(), std::size_t{tubular} * radial);

  // Ring i is the contiguous block [i * radial, (i + 1) * radial); its centroid is the curve point.
  auto ringCenter = [&](std::uint32_t i) {
    glm::vec3 sum{0.0f};
    for (std::uint32_t j = 0; j < radial; ++j)
      sum += mesh.vertices[(i % tubular) * radial + j].position;
    return sum / static_cast<float>(radial);
  };
  for (std::uint32_t i = 0; i < tubular; ++i) {
    const glm::vec3 center = ringCenter(i);
    // Central difference of neighbouring ring centres approximates the tube's direction.
    const glm::vec3 direction = glm::normalize(ringCenter(i + 1) - ringCenter(i + tubular - 1));
    EXPECT_LT(glm::length(center), 1.0f + 1e-4f);  // the curve is scaled into the unit ball
    for (std::uint32_t j = 0; j < radial; ++j) {
      const Vertex& vertex = mesh.vertices[i * radial + j];
      EXPECT_NEAR(glm::length(vertex.position - center), tubeRadius, 1e-4f);
      EXPECT_LT(glm::length(vertex.normal - (vertex.position - center) / tubeRadius), 1e-3f);
      EXPECT_NEAR(glm::dot(vertex.normal, direction), 0.0f, 0.02f);
    }
  }
  const Bounds bounds = computeBounds(builtin("knot"));
  EXPECT_LE(bounds.radius(), std::sqrt(3.0f) * 1.3f);
  for (const Vertex& vertex : builtin("knot").vertices) {
    EXPECT_LE(glm::length(vertex.position), 1.3f + 1e-4f);
  }
}

TEST(TorusKnot, OtherKnotsAreClosedToo) {
  for (auto [p, q] : {std::pair{3u, 2u}, {3u, 4u}, {1u, 1u}, {5u, 2u}, {2u, 7u}}) {
    SCOPED_TRACE(testing::Message() << p << "," << q);
    // The minimum tubular count is where folds are most likely.
    const Mesh mesh = makeTorusKnot(p, q, 0.1f, 0, 8);
    EXPECT_EQ(mesh.triangleCount(), 2u * 12u * (p + q) * 8u);
    expectWellFormed(mesh);
    expectClosed(mesh);
    EXPECT_GT(signedVolume(mesh), 0.0);
  }
}

TEST(TorusKnot, TriangleCountFollowsTheFormula) {
  EXPECT_EQ(makeTorusKnot(2, 3, 0.3f, 70, 5).triangleCount(), 2u * 70u * 5u);
  EXPECT_EQ(makeTorusKnot(2, 3, 0.3f, 10, 5).triangleCount(), 2u * 60u * 5u);  // clamped
  EXPECT_EQ(makeTorusKnot(2, 3, 0.3f, 0, 0).triangleCount(), 2u * 60u * 3u);
  EXPECT_EQ(builtin("knot").triangleCount(), 2u * 256u * 24u);
  EXPECT_EQ(builtin("knot", 4).triangleCount(), 2u * 60u * 4u);  // tubular clamped
  EXPECT_EQ(builtin("knot", 8).triangleCount(), 16u * 8u * 8u);
  EXPECT_EQ(builtin("knot", 50).triangleCount(), 16u * 50u * 50u);
}

TEST(TorusKnot, Detail256ExceedsAMillionTriangles) {
  const Mesh mesh = builtin("knot", 256);
  EXPECT_EQ(mesh.triangleCount(), 1'048'576u);
  EXPECT_GT(mesh.triangleCount(), 1'000'000u);
  EXPECT_EQ(mesh.vertices.size(), 2048u * 256u);
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertices.size());
  EXPECT_GT(signedVolume(mesh), 0.0);
}

TEST(ComputeBounds, EmptyMeshIsAZeroBoxAtTheOrigin) {
  const Bounds bounds = computeBounds(Mesh{});
  EXPECT_EQ(bounds.min, glm::vec3(0.0f));
  EXPECT_EQ(bounds.max, glm::vec3(0.0f));
}

TEST(ComputeBounds, OffsetMesh) {
  Mesh mesh;
  mesh.vertices = {{{1, 2, 3}, {0, 0, 1}}, {{4, -5, 6}, {0, 0, 1}}, {{2, 0, 7}, {0, 0, 1}}};
  const Bounds bounds = computeBounds(mesh);
  EXPECT_EQ(bounds.min, glm::vec3(1, -5, 3));
  EXPECT_EQ(bounds.max, glm::vec3(4, 2, 7));
}

}  // namespace
}  // namespace celvk

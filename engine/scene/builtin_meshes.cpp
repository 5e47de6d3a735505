// Generators for the built-in meshes and the name -> mesh table. Everything is computed from
// closed-form parametric surfaces; no vertex is duplicated except the cube's (hard edges), so
// seams close by index wrap-around and positions match exactly.
#include "engine/scene/builtin_meshes.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include <glm/geometric.hpp>

#include "engine/core/out_of_memory.h"

namespace celvk {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

// Index buffers are uint32, so every vertex must be addressable by one. Every generator
// reserves its exact counts here first: the only allocations that grow with the detail, so
// running out of memory is found (and explained) before any vertex is computed.
void reserveMesh(Mesh& mesh, std::uint64_t vertexCount, std::uint64_t triangleCount) {
  assert(vertexCount <= std::numeric_limits<std::uint32_t>::max());
  try {
    mesh.vertices.reserve(static_cast<std::size_t>(vertexCount));
    mesh.indices.reserve(static_cast<std::size_t>(3 * triangleCount));
  } catch (const std::bad_alloc&) {
    throw OutOfMemoryError(
        formatCount(vertexCount) + " vertices and " + formatCount(triangleCount) +
        " triangles need " + formatBytes(vertexCount * sizeof(Vertex)) + " of vertices and " +
        formatBytes(3 * triangleCount * sizeof(std::uint32_t)) + " of indices: out of memory");
  }
}

// One grid cell with corners a = (i, j), b = (i, j + 1), c = (i + 1, j), d = (i + 1, j + 1).
// It faces outward (counter-clockwise seen from outside) when cross(dP/dj, dP/di) points out;
// each generator picks its (i, j) parameters so that holds.
void appendQuad(std::vector<std::uint32_t>& indices, std::uint32_t a, std::uint32_t b,
                std::uint32_t c, std::uint32_t d) {
  indices.insert(indices.end(), {a, b, c, b, d, c});
}

}  // namespace

Mesh makeSphere(std::uint32_t segments, std::uint32_t rings) {
  segments = std::max(segments, 3u);
  rings = std::max(rings, 2u);
  const std::uint32_t innerRings = rings - 1;  // latitude circles between the poles
  Mesh mesh;
  reserveMesh(mesh, 2 + std::uint64_t{segments} * innerRings,
              2 * std::uint64_t{segments} * innerRings);

  // i = latitude from the north pole (+Y), j = longitude: cross(dP/dj, dP/di) points out.
  mesh.vertices.push_back(makeVertex({0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}));
  for (std::uint32_t i = 1; i <= innerRings; ++i) {
    const float polar =
        std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(rings);
    const float y = std::cos(polar);
    const float ringRadius = std::sin(polar);
    for (std::uint32_t j = 0; j < segments; ++j) {
      const float azimuth = kTwoPi * static_cast<float>(j) / static_cast<float>(segments);
      const glm::vec3 point{ringRadius * std::cos(azimuth), y, ringRadius * std::sin(azimuth)};
      mesh.vertices.push_back(makeVertex(point, point));
    }
  }
  mesh.vertices.push_back(makeVertex({0.0f, -1.0f, 0.0f}, {0.0f, -1.0f, 0.0f}));

  const std::uint32_t northPole = 0;
  const std::uint32_t southPole = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  auto ringVertex = [&](std::uint32_t i, std::uint32_t j) {
    return 1 + (i - 1) * segments + j % segments;
  };
  for (std::uint32_t j = 0; j < segments; ++j) {
    // The cell's top edge collapses into the pole, leaving only its (b, d, c) triangle.
    mesh.indices.insert(mesh.indices.end(), {northPole, ringVertex(1, j + 1), ringVertex(1, j)});
  }
  for (std::uint32_t i = 1; i < innerRings; ++i) {
    for (std::uint32_t j = 0; j < segments; ++j) {
      appendQuad(mesh.indices, ringVertex(i, j), ringVertex(i, j + 1), ringVertex(i + 1, j),
                 ringVertex(i + 1, j + 1));
    }
  }
  for (std::uint32_t j = 0; j < segments; ++j) {
    // The bottom edge collapses into the pole, leaving only the (a, b, c) triangle.
    mesh.indices.insert(mesh.indices.end(),
                        {ringVertex(innerRings, j), ringVertex(innerRings, j + 1), southPole});
  }
  return mesh;
}

Mesh makeTorus(float majorRadius, float minorRadius, std::uint32_t majorSegments,
               std::uint32_t minorSegments) {
  assert(minorRadius > 0.0f && minorRadius < majorRadius);
  majorSegments = std::max(majorSegments, 3u);
  minorSegments = std::max(minorSegments, 3u);
  Mesh mesh;
  const std::uint64_t vertexCount = std::uint64_t{majorSegments} * minorSegments;
  reserveMesh(mesh, vertexCount, 2 * vertexCount);

  // i = angle around Y, j = angle around the tube: cross(dP/dj, dP/di) points out.
  for (std::uint32_t i = 0; i < majorSegments; ++i) {
    const float major = kTwoPi * static_cast<float>(i) / static_cast<float>(majorSegments);
    const glm::vec3 radial{std::cos(major), 0.0f, std::sin(major)};
    for (std::uint32_t j = 0; j < minorSegments; ++j) {
      const float minor = kTwoPi * static_cast<float>(j) / static_cast<float>(minorSegments);
      const glm::vec3 normal = std::cos(minor) * radial + glm::vec3{0.0f, std::sin(minor), 0.0f};
      mesh.vertices.push_back(makeVertex(majorRadius * radial + minorRadius * normal, normal));
    }
  }
  auto vertex = [&](std::uint32_t i, std::uint32_t j) {
    return (i % majorSegments) * minorSegments + j % minorSegments;
  };
  for (std::uint32_t i = 0; i < majorSegments; ++i) {
    for (std::uint32_t j = 0; j < minorSegments; ++j) {
      appendQuad(mesh.indices, vertex(i, j), vertex(i, j + 1), vertex(i + 1, j),
                 vertex(i + 1, j + 1));
    }
  }
  return mesh;
}

Mesh makeCube(float halfExtent) {
  assert(halfExtent > 0.0f);
  // Per face: outward normal n and in-plane axes with cross(u, v) == n, so the corners
  // -u-v, +u-v, +u+v, -u+v run counter-clockwise seen from outside.
  struct Face {
    glm::vec3 normal, u, v;
  };
  constexpr std::array<Face, 6> kFaces{{
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
  }};
  constexpr std::array<glm::vec2, 4> kCorners{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
  Mesh mesh;
  reserveMesh(mesh, 24, 12);
  for (const Face& face : kFaces) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const glm::vec2& corner : kCorners) {
      const glm::vec3 position = halfExtent * (face.normal + corner.x * face.u + corner.y * face.v);
      mesh.vertices.push_back(makeVertex(position, face.normal));
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return mesh;
}

Mesh makeTorusKnot(std::uint32_t p, std::uint32_t q, float tubeRadius,
                   std::uint32_t tubularSegments, std::uint32_t radialSegments) {
  // Non-coprime p, q trace the same curve several times and would overlap the tube on itself.
  assert(p >= 1 && q >= 1 && std::gcd(p, q) == 1);
  assert(tubeRadius > 0.0f);
  tubularSegments = std::max(tubularSegments, 12 * (p + q));
  radialSegments = std::max(radialSegments, 3u);
  Mesh mesh;
  const std::uint64_t vertexCount = std::uint64_t{tubularSegments} * radialSegments;
  reserveMesh(mesh, vertexCount, 2 * vertexCount);

  // The cross-section angles repeat on every ring; precompute them once.
  std::vector<glm::vec2> circle(radialSegments);
  for (std::uint32_t j = 0; j < radialSegments; ++j) {
    const float angle = kTwoPi * static_cast<float>(j) / static_cast<float>(radialSegments);
    circle[j] = {std::cos(angle), std::sin(angle)};
  }

  // The curve and its first two derivatives in double: at a million vertices the frame must not
  // pick up float noise where C' and C'' are nearly parallel.
  const double pd = p;
  const double qd = q;
  const double scale = kTorusKnotScale;
  for (std::uint32_t i = 0; i < tubularSegments; ++i) {
    const double t = 2.0 * std::numbers::pi * i / tubularSegments;
    const double cp = std::cos(pd * t), sp = std::sin(pd * t);
    const double cq = std::cos(qd * t), sq = std::sin(qd * t);
    const double r = 2.0 + cq, dr = -qd * sq, ddr = -qd * qd * cq;  // r(t) and derivatives
    const glm::dvec3 curve = scale * glm::dvec3{r * cp, sq, r * sp};
    const glm::dvec3 first =
        scale * glm::dvec3{dr * cp - pd * r * sp, qd * cq, dr * sp + pd * r * cp};
    const glm::dvec3 second =
        scale * glm::dvec3{ddr * cp - 2.0 * pd * dr * sp - pd * pd * r * cp, -qd * qd * sq,
                           ddr * sp + 2.0 * pd * dr * cp - pd * pd * r * sp};
    // Frenet frame: periodic in t like the curve, so the tube closes at t = 2pi without a twist.
    // Curvature never vanishes on a torus knot, so the normal is well defined everywhere.
    const glm::dvec3 tangent = glm::normalize(first);
    const glm::dvec3 normal = glm::normalize(second - glm::dot(second, tangent) * tangent);
    const glm::dvec3 binormal = glm::cross(tangent, normal);  // (T, N, B) right-handed
    const glm::vec3 center{curve};
    for (const glm::vec2& c : circle) {
      const glm::vec3 outward{glm::normalize(double{c.x} * normal + double{c.y} * binormal)};
      mesh.vertices.push_back(makeVertex(center + tubeRadius * outward, outward));
    }
  }

  // i along the curve, j around the tube: with (T, N, B) right-handed, cross(dP/dj, dP/di) is
  // along +outward, as long as tubeRadius is below the radius of curvature.
  auto vertex = [&](std::uint32_t i, std::uint32_t j) {
    return (i % tubularSegments) * radialSegments + j % radialSegments;
  };
  for (std::uint32_t i = 0; i < tubularSegments; ++i) {
    for (std::uint32_t j = 0; j < radialSegments; ++j) {
      appendQuad(mesh.indices, vertex(i, j), vertex(i, j + 1), vertex(i + 1, j),
                 vertex(i + 1, j + 1));
    }
  }
  return mesh;
}

namespace {

constexpr std::array<BuiltinMeshInfo, 4> kBuiltinMeshes{{
    {"sphere", "UV sphere of radius 1, smooth normals"},
    {"torus", "torus around Y, radii 1 and 0.4, smooth normals"},
    {"cube", "cube of half extent 1, flat face normals"},
    {"knot", "(2,3) torus knot tube, radius 0.3, fits within radius 1.3"},
}};

}  // namespace

std::span<const BuiltinMeshInfo> builtinMeshes() {
  return kBuiltinMeshes;
}

std::optional<Mesh> makeBuiltinMesh(std::string_view name, std::uint32_t detail) try {
  // Each count is linear in detail; see the header for the resulting triangle counts.
  std::optional<Mesh> mesh;
  if (name == "sphere") {
    mesh = detail == 0 ? makeSphere(64, 32) : makeSphere(detail, detail / 2);
  } else if (name == "torus") {
    mesh = detail == 0 ? makeTorus(1.0f, 0.4f, 64, 32) : makeTorus(1.0f, 0.4f, detail, detail / 2);
  } else if (name == "cube") {
    mesh = makeCube(1.0f);
  } else if (name == "knot") {
    // 8 d in 64-bit so a huge detail trips the vertex-count assertion instead of wrapping.
    const std::uint64_t tubular = std::uint64_t{8} * detail;
    assert(tubular <= std::numeric_limits<std::uint32_t>::max());
    mesh = detail == 0 ? makeTorusKnot(2, 3, 0.3f, 256, 24)
                       : makeTorusKnot(2, 3, 0.3f, static_cast<std::uint32_t>(tubular), detail);
  } else {
    return std::nullopt;
  }
  mesh->name = name;
  return mesh;
} catch (const OutOfMemoryError& error) {
  throw OutOfMemoryError("building builtin:" + std::string(name) +
                         (detail == 0 ? std::string(" at its default detail")
                                      : " at detail " + std::to_string(detail)) +
                         ": " + error.what());
}

}  // namespace celvk

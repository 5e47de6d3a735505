// Procedural meshes built in code (sphere, torus, cube, torus knot) and the by-name lookup
// the apps and the benchmark use. All are centred at the origin, closed, with unit normals and
// counter-clockwise front faces (see mesh.h). File formats are not here: see io/.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "engine/scene/mesh.h"

namespace celvk {

// How scene files and the apps name a built-in mesh as a model source: "builtin:knot".
inline constexpr std::string_view kBuiltinPrefix = "builtin:";

// Argument policy: tessellation counts are clamped up to the minimum stated per function, so
// every call yields a valid closed mesh; geometric arguments (radii, p/q) are asserted, since a
// wrong one is a programming error. Vertex counts must stay below 2^32 (asserted).

// UV sphere of radius 1 around the Y axis, smooth normals (normal == position).
// segments >= 3 around Y, rings >= 2 latitude bands from pole to pole. Each pole is a single
// vertex closed by a triangle fan, so no zero-area triangles.
// Vertices: 2 + segments * (rings - 1). Triangles: 2 * segments * (rings - 1).
Mesh makeSphere(std::uint32_t segments, std::uint32_t rings);

// Torus around the Y axis (lying in the XZ plane), smooth normals. Requires
// 0 < minorRadius < majorRadius. majorSegments >= 3 around Y, minorSegments >= 3 around the tube.
// Vertices: majorSegments * minorSegments. Triangles: 2 * majorSegments * minorSegments.
Mesh makeTorus(float majorRadius, float minorRadius, std::uint32_t majorSegments,
               std::uint32_t minorSegments);

// Axis-aligned cube [-halfExtent, halfExtent]^3 with flat per-face normals (hard edges):
// 24 vertices (4 per face), 12 triangles. Requires halfExtent > 0.
Mesh makeCube(float halfExtent);

// Tube of radius tubeRadius around the (p, q) torus knot
//   C(t) = kTorusKnotScale * ((2 + cos qt) cos pt, sin qt, (2 + cos qt) sin pt),  t in [0, 2pi),
// which winds p times around the Y axis and q times through the hole. The scale is 1/3, so the
// curve lies within radius 1 of the origin and the mesh within 1 + tubeRadius (1.3 at the default
// tube). tubeRadius is in mesh units (after scaling) and must stay below the curve's smallest
// radius of curvature to avoid folds (about 0.48 for p=2, q=3). Requires p, q >= 1 and coprime,
// so the curve closes once, at t = 2pi. tubularSegments >= 12 * (p + q) along the curve (fewer
// rings are so far apart that the tube's quads fold over; about 4 per p + q is where that starts),
// radialSegments >= 3 around the tube. Layout: ring i (t = 2pi i / tubularSegments) holds vertices
// [i * radialSegments, (i + 1) * radialSegments); the last ring connects back to ring 0, so the
// seam shares vertices. Vertices: tubular * radial. Triangles: 2 * tubular * radial.
inline constexpr float kTorusKnotScale = 1.0f / 3.0f;
Mesh makeTorusKnot(std::uint32_t p, std::uint32_t q, float tubeRadius,
                   std::uint32_t tubularSegments, std::uint32_t radialSegments);

struct BuiltinMeshInfo {
  std::string_view name;
  std::string_view description;
};

// The meshes makeBuiltinMesh knows, in a stable order: "sphere", "torus", "cube", "knot".
std::span<const BuiltinMeshInfo> builtinMeshes();

// Builds a built-in mesh by name, with Mesh::name set to that name; std::nullopt for an unknown
// name. detail 0 picks the default tessellation; detail d > 0 scales each tessellation count
// linearly in d (so triangle counts grow as d^2), clamped up to the minimums above:
//   sphere: segments = d,     rings = d / 2          default 64 x 32  (triangles 2 s (r - 1))
//   torus:  major    = d,     minor = d / 2          default 64 x 32  (triangles 2 M m)
//           radii 1 and 0.4
//   knot:   tubular  = 8 d,   radial = d             default 256 x 24 (triangles 16 d^2)
//           p = 2, q = 3, tube radius 0.3; tubular clamps to >= 60, so the formula is exact
//           from d = 8; d = 256 gives 1,048,576 triangles
//   cube:   ignores detail, half extent 1 (12 triangles)
// Throws OutOfMemoryError (core/out_of_memory.h) naming the mesh, its detail, its counts and
// bytes when they do not fit in memory.
std::optional<Mesh> makeBuiltinMesh(std::string_view name, std::uint32_t detail = 0);

}  // namespace celvk

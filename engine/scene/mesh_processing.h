// Checks and repairs every loader runs on what it read, before anything reaches the GPU:
// the file formats' libraries parse, these functions decide whether the result is a mesh
// celvk can draw. Errors are celvk::Error with a message the caller prefixes with the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/scene/mesh.h"

namespace celvk {

// Limits beyond which a model is refused rather than uploaded ("absurd sizes").
inline constexpr std::size_t kMaxMeshVertices = 1u << 26;  // 64 Mi vertices, 2.5 GiB
inline constexpr std::size_t kMaxMeshIndices = 3u << 26;   // 64 Mi triangles

struct MeshRepairs {
  std::size_t degenerateTrianglesRemoved = 0;  // zero-area or repeated-index triangles
};

// Throws celvk::Error when an index is out of range, a position or normal is NaN or
// infinite, a material index is >= materialCount, the index count is not a multiple of 3,
// or the mesh exceeds the limits above. Removes zero-area triangles and reports how many.
// A mesh left with no triangle is not an error here: the caller decides (skip or refuse).
MeshRepairs validateMesh(Mesh& mesh, std::uint32_t materialCount);

// Smooth normals: each vertex gets the area-weighted average of the face normals of every
// triangle touching its position (vertices at the same position are welded for this, so
// seams of split vertices stay smooth). Vertices of no triangle get +Z.
void generateSmoothNormals(Mesh& mesh);

// The inverted-hull outline's normals: a vertex that shares its position with others gets
// the angle-weighted average of the face normals around that position (so a hull extruded
// along them does not tear at hard edges such as a cube's); a vertex alone at its position
// keeps its own normal. Computed when the mesh is uploaded; the mesh is untouched.
std::vector<glm::vec3> weldedNormals(const Mesh& mesh);

// Flat-shading fallback and repair: normalizes every normal, replacing zero-length ones
// with the face normal of a triangle that uses the vertex.
void normalizeNormals(Mesh& mesh);

}  // namespace celvk

// One glTF primitive turned into a celvk Mesh: attributes read and checked, strips and fans
// made into lists, indices generated when absent, then scene/mesh_processing.h run on it.
// Private to the glTF loader; errors are celvk::Error without the file name.
#pragma once

#include <cstddef>
#include <optional>

#include <tiny_gltf.h>

#include "engine/io/gltf_materials.h"
#include "engine/scene/mesh.h"

namespace celvk::gltf {

// What the loader reports once per file rather than once per primitive.
struct PrimitiveStats {
  std::size_t withoutNormals = 0;       // smooth normals generated
  std::size_t notTriangles = 0;         // points and lines: skipped
  std::size_t withoutPositions = 0;     // skipped, as the spec says
  std::size_t degenerateTriangles = 0;  // removed by validateMesh
  std::size_t withMorphTargets = 0;     // drawn as their weights say
  std::size_t extraJointSets = 0;       // JOINTS_1 and up: only the first four influences
  std::size_t leftoverIndices = 0;      // of triangle lists not a multiple of 3: dropped
};

struct PrimitiveOptions {
  bool quantized = false;  // KHR_mesh_quantization: integer positions, normals, texcoords
};

// Primitive `primitive` of mesh `mesh` as a triangle list whose vertices use materials from
// `materials`; nothing when it draws no triangle. `mesh` and `primitive` must exist.
std::optional<Mesh> buildPrimitive(const tinygltf::Model& model, int mesh, int primitive,
                                   MaterialConverter& materials, const PrimitiveOptions& options,
                                   PrimitiveStats& stats);

}  // namespace celvk::gltf

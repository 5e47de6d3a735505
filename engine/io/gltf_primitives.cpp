// Primitive to Mesh for the glTF loader: attribute encodings from the spec's table, every
// attribute's count matched against POSITION, strips and fans unrolled with the winding the
// spec defines, and the mesh validated and given unit normals before anyone draws it.
#include "io/gltf_primitives.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/check.h"
#include "io/gltf_accessors.h"
#include "scene/mesh_processing.h"

namespace celvk::gltf {
namespace {

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

AttributeRule positionRule(const PrimitiveOptions& options) {
  AttributeRule rule{"POSITION", {TINYGLTF_TYPE_VEC3}, {{kFloat, false}}};
  if (options.quantized)
    for (int type : {kByte, kUnsignedByte, kShort, kUnsignedShort})
      rule.encodings.insert(rule.encodings.end(), {{type, false}, {type, true}});
  return rule;
}

AttributeRule normalRule(const PrimitiveOptions& options) {
  AttributeRule rule{"NORMAL", {TINYGLTF_TYPE_VEC3}, {{kFloat, false}}};
  if (options.quantized)
    rule.encodings.insert(rule.encodings.end(), {{kByte, true}, {kShort, true}});
  return rule;
}

AttributeRule texcoordRule(const PrimitiveOptions& options, const char* name) {
  AttributeRule rule{
      name, {TINYGLTF_TYPE_VEC2}, {{kFloat, false}, {kUnsignedByte, true}, {kUnsignedShort, true}}};
  if (options.quantized)
    rule.encodings.insert(rule.encodings.end(), {{kByte, true},
                                                 {kShort, true},
                                                 {kByte, false},
                                                 {kUnsignedByte, false},
                                                 {kShort, false},
                                                 {kUnsignedShort, false}});
  return rule;
}

const AttributeRule kColorRule{"COLOR_0",
                               {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                               {{kFloat, false}, {kUnsignedByte, true}, {kUnsignedShort, true}}};

// RGBA8 with red in the low byte, as Vertex::color; values outside 0..1 are clamped.
std::uint32_t packColor(const FloatArray& colors, std::size_t i) {
  std::uint32_t packed = 0;
  for (int c = 0; c < 4; ++c) {
    const float value = c < colors.components ? colors.at(i, c) : 1.0f;
    if (!std::isfinite(value))
      throw Error("COLOR_0 of vertex " + std::to_string(i) + " is NaN or infinite");
    const auto byte =
        static_cast<std::uint32_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
    packed |= byte << (8 * c);
  }
  return packed;
}

// A triangle list from the primitive's index sequence. Strips alternate their winding so
// every triangle keeps the first one's orientation: the spec's {v_i, v_i+(1+i%2), v_i+(2-i%2)}.
// Fans are {v_0, v_i+1, v_i+2}, the same orientation as the spec's {v_i+1, v_i+2, v_0}.
std::vector<std::uint32_t> triangleList(std::vector<std::uint32_t> sequence, int mode,
                                        PrimitiveStats& stats) {
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    stats.leftoverIndices += sequence.size() % 3;  // a broken last triangle: drawn without it
    sequence.resize(sequence.size() - sequence.size() % 3);
    return sequence;
  }
  std::vector<std::uint32_t> list;
  if (sequence.size() < 3) return list;
  const std::size_t triangles = sequence.size() - 2;
  if (triangles > kMaxMeshIndices / 3)
    throw Error(std::to_string(triangles) + " triangles, more than the " +
                std::to_string(kMaxMeshIndices / 3) + " allowed");
  list.reserve(triangles * 3);
  for (std::size_t i = 0; i < triangles; ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      const std::size_t odd = i % 2;
      list.insert(list.end(), {sequence[i], sequence[i + 1 + odd], sequence[i + 2 - odd]});
    } else {
      list.insert(list.end(), {sequence[0], sequence[i + 1], sequence[i + 2]});
    }
  }
  return list;
}

std::string meshName(const tinygltf::Mesh& mesh, int meshIndex, int primitive) {
  std::string name = mesh.name.empty() ? "mesh " + std::to_string(meshIndex) : mesh.name;
  if (mesh.primitives.size() > 1) name += " #" + std::to_string(primitive);
  return name;
}

// The primitive's vertices and triangle list, before validation.
Mesh readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                   MaterialConverter& materials, const PrimitiveOptions& options,
                   PrimitiveStats& stats, bool& hasNormals) {
  const int positionIndex = primitive.attributes.at("POSITION");
  const std::size_t count = accessorAt(model, positionIndex, "POSITION").count;
  if (count > kMaxMeshVertices)
    throw Error(std::to_string(count) + " vertices, more than the " +
                std::to_string(kMaxMeshVertices) + " allowed");
  for (const auto& [name, index] : primitive.attributes) {
    const std::size_t attributeCount = accessorAt(model, index, name.c_str()).count;
    if (attributeCount != count)
      throw Error("attribute " + name + " has " + std::to_string(attributeCount) +
                  " elements but POSITION has " + std::to_string(count));
  }
  if (!primitive.targets.empty()) stats.withMorphTargets++;

  const std::uint32_t material = materials.material(primitive.material);
  const std::string texcoordName =
      "TEXCOORD_" + std::to_string(materials.texcoordSet(primitive.material));
  const glm::mat3 texcoordTransform = materials.texcoordTransform(primitive.material);
  const bool opaque = materials.opaque(primitive.material);
  auto attribute = [&](const std::string& name) {
    const auto found = primitive.attributes.find(name);
    return found == primitive.attributes.end() ? -1 : found->second;
  };

  const FloatArray positions = readFloats(model, positionIndex, positionRule(options));
  FloatArray normals, texcoords, colors;
  hasNormals = attribute("NORMAL") >= 0;
  if (hasNormals) normals = readFloats(model, attribute("NORMAL"), normalRule(options));
  if (attribute(texcoordName) >= 0)
    texcoords =
        readFloats(model, attribute(texcoordName), texcoordRule(options, texcoordName.c_str()));
  if (attribute("COLOR_0") >= 0) colors = readFloats(model, attribute("COLOR_0"), kColorRule);

  Mesh mesh;
  mesh.vertices.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    Vertex& vertex = mesh.vertices[i];
    vertex.position = {positions.at(i, 0), positions.at(i, 1), positions.at(i, 2)};
    vertex.normal = hasNormals ? glm::vec3(normals.at(i, 0), normals.at(i, 1), normals.at(i, 2))
                               : glm::vec3(0.0f);
    vertex.texcoord =
        texcoords.count
            ? glm::vec2(texcoordTransform * glm::vec3(texcoords.at(i, 0), texcoords.at(i, 1), 1.0f))
            : glm::vec2(0.0f);
    vertex.color = colors.count ? packColor(colors, i) : kWhite;
    if (opaque) vertex.color |= 0xFF000000u;  // alpha in the high byte, ignored when OPAQUE
    vertex.material = material;
  }

  std::vector<std::uint32_t> sequence;
  if (primitive.indices >= 0) {
    sequence = readIndices(model, primitive.indices);
  } else {
    sequence.resize(count);
    std::iota(sequence.begin(), sequence.end(), 0u);
  }
  mesh.indices = triangleList(std::move(sequence), primitive.mode, stats);
  return mesh;
}

}  // namespace

std::optional<Mesh> buildPrimitive(const tinygltf::Model& model, int meshIndex, int primitiveIndex,
                                   MaterialConverter& materials, const PrimitiveOptions& options,
                                   PrimitiveStats& stats) {
  const tinygltf::Mesh& source = model.meshes[static_cast<std::size_t>(meshIndex)];
  const tinygltf::Primitive& primitive =
      source.primitives[static_cast<std::size_t>(primitiveIndex)];
  const std::string where =
      "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primitiveIndex);
  switch (primitive.mode) {
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
      stats.notTriangles++;
      return std::nullopt;
    case TINYGLTF_MODE_TRIANGLES:
    case TINYGLTF_MODE_TRIANGLE_STRIP:
    case TINYGLTF_MODE_TRIANGLE_FAN:
      break;
    default:
      throw Error(where + " has the invalid mode " + std::to_string(primitive.mode));
  }
  if (primitive.attributes.count("POSITION") == 0) {
    stats.withoutPositions++;
    return std::nullopt;
  }

  Mesh mesh;
  bool hasNormals = false;
  try {
    mesh = readPrimitive(model, primitive, materials, options, stats, hasNormals);
  } catch (const Error& error) {
    throw Error(where + ": " + error.what());
  }
  mesh.name = meshName(source, meshIndex, primitiveIndex);
  // Messages from here name the mesh themselves.
  const MeshRepairs repairs = validateMesh(mesh, static_cast<std::uint32_t>(materials.count()));
  stats.degenerateTriangles += repairs.degenerateTrianglesRemoved;
  if (mesh.indices.empty()) return std::nullopt;
  if (hasNormals) {
    normalizeNormals(mesh);  // quantized or sloppy exporters: not unit length
  } else {
    generateSmoothNormals(mesh);
    stats.withoutNormals++;
  }
  return mesh;
}

}  // namespace celvk::gltf

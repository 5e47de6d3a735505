// Primitive to Mesh for the glTF loader: attribute encodings from the spec's table, every
// attribute's count matched against POSITION, strips and fans unrolled with the winding the
// spec defines, and the mesh validated and given unit normals before anyone draws it.
#include "engine/io/gltf_primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "engine/core/check.h"
#include "engine/io/gltf_accessors.h"
#include "engine/scene/mesh_processing.h"

namespace celvk::gltf {
namespace {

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

const AttributeRule kJointsRule{
    "JOINTS_0", {TINYGLTF_TYPE_VEC4}, {{kUnsignedByte, false}, {kUnsignedShort, false}}};
const AttributeRule kWeightsRule{"WEIGHTS_0",
                                 {TINYGLTF_TYPE_VEC4},
                                 {{kFloat, false}, {kUnsignedByte, true}, {kUnsignedShort, true}}};

// JOINTS_0 and WEIGHTS_0 (both or neither; the file's skin checks the joint indices). The
// weights must be finite and non-negative; a sum off 1 (exporters round, or normalize
// bytes badly) is renormalized, a sum of 0 refused.
std::vector<SkinInfluence> readSkin(const tinygltf::Model& model, int joints, int weights) {
  if (joints < 0 && weights < 0) return {};
  if (joints < 0 || weights < 0)
    throw Error(joints < 0 ? "has WEIGHTS_0 without JOINTS_0" : "has JOINTS_0 without WEIGHTS_0");
  const FloatArray jointValues = readFloats(model, joints, kJointsRule);
  const FloatArray weightValues = readFloats(model, weights, kWeightsRule);
  std::vector<SkinInfluence> skin(jointValues.count);
  for (std::size_t i = 0; i < skin.size(); ++i) {
    float sum = 0.0f;
    for (int k = 0; k < 4; ++k) {
      skin[i].joints[k] = static_cast<std::uint32_t>(jointValues.at(i, k));
      const float weight = weightValues.at(i, k);
      if (!std::isfinite(weight) || weight < 0.0f)
        throw Error("WEIGHTS_0 (accessor " + std::to_string(weights) + ") of vertex " +
                    std::to_string(i) + " has a negative, NaN or infinite weight");
      skin[i].weights[k] = weight;
      sum += weight;
    }
    if (!(sum > 1e-6f))
      throw Error("WEIGHTS_0 (accessor " + std::to_string(weights) + ") of vertex " +
                  std::to_string(i) + " sum to 0");
    skin[i].weights /= sum;
  }
  return skin;
}

// The primitive's morph targets: POSITION and NORMAL offsets, one per vertex (TANGENT and
// the rest are not drawn).
std::vector<MorphTarget> readTargets(const tinygltf::Model& model,
                                     const tinygltf::Primitive& primitive, std::size_t count,
                                     const PrimitiveOptions& options) {
  std::vector<MorphTarget> targets;
  for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
    MorphTarget& target = targets.emplace_back();
    for (const auto& [name, index] : primitive.targets[t]) {
      if (name != "POSITION" && name != "NORMAL") continue;
      const std::string what = "morph target " + std::to_string(t) + " " + name;
      AttributeRule rule{what.c_str(), {TINYGLTF_TYPE_VEC3}, {{kFloat, false}}};
      if (options.quantized)
        for (int type : {kByte, kShort}) rule.encodings.push_back({type, true});
      const FloatArray values = readFloats(model, index, rule);
      if (values.count != count)
        throw Error(what + " has " + std::to_string(values.count) + " elements but POSITION has " +
                    std::to_string(count));
      std::vector<glm::vec3>& offsets = name == "POSITION" ? target.positions : target.normals;
      offsets.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        offsets[i] = {values.at(i, 0), values.at(i, 1), values.at(i, 2)};
        if (!std::isfinite(offsets[i].x + offsets[i].y + offsets[i].z))
          throw Error(what + " (accessor " + std::to_string(index) + ") of vertex " +
                      std::to_string(i) + " is NaN or infinite");
      }
    }
  }
  return targets;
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

  const std::uint32_t material = materials.material(primitive.material);
  const std::array<int, 2> texcoordSets = materials.texcoordSets(primitive.material);
  const bool opaque = materials.opaque(primitive.material);
  auto attribute = [&](const std::string& name) {
    const auto found = primitive.attributes.find(name);
    return found == primitive.attributes.end() ? -1 : found->second;
  };

  const FloatArray positions = readFloats(model, positionIndex, positionRule(options));
  FloatArray normals, colors;
  std::array<FloatArray, 2> texcoords;
  hasNormals = attribute("NORMAL") >= 0;
  if (hasNormals) normals = readFloats(model, attribute("NORMAL"), normalRule(options));
  for (std::size_t set = 0; set < texcoords.size(); ++set) {
    if (texcoordSets[set] < 0) continue;
    const std::string name = "TEXCOORD_" + std::to_string(texcoordSets[set]);
    if (attribute(name) >= 0)
      texcoords[set] = readFloats(model, attribute(name), texcoordRule(options, name.c_str()));
  }
  if (attribute("COLOR_0") >= 0) colors = readFloats(model, attribute("COLOR_0"), kColorRule);

  Mesh mesh;
  mesh.vertices.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    Vertex& vertex = mesh.vertices[i];
    vertex.position = {positions.at(i, 0), positions.at(i, 1), positions.at(i, 2)};
    vertex.normal = hasNormals ? glm::vec3(normals.at(i, 0), normals.at(i, 1), normals.at(i, 2))
                               : glm::vec3(0.0f);
    // As they are in the file: each texture's KHR_texture_transform is applied on the GPU.
    const auto texcoord = [&](const FloatArray& set) {
      return set.count ? glm::vec2(set.at(i, 0), set.at(i, 1)) : glm::vec2(0.0f);
    };
    vertex.texcoord = texcoord(texcoords[0]);
    vertex.texcoord1 = texcoord(texcoords[1]);
    vertex.color = colors.count ? packColor(colors, i) : kWhite;
    if (opaque) vertex.color |= 0xFF000000u;  // alpha in the high byte, ignored when OPAQUE
    vertex.material = material;
  }

  mesh.skin = readSkin(model, attribute("JOINTS_0"), attribute("WEIGHTS_0"));
  mesh.targets = readTargets(model, primitive, count, options);
  if (!mesh.targets.empty()) stats.withMorphTargets++;
  if (attribute("JOINTS_1") >= 0) stats.extraJointSets++;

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

// loadGltf on small skinned and morphed files written here (one base64 data-URI buffer):
// a skinned quad gets a rig, joint matrices and its JOINTS_0 / WEIGHTS_0 in every encoding
// glTF allows (weights renormalized), morph targets and their weights, and each malformed
// skin or morph input fails in one line that starts with the file's path and names it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "engine/scene/rig.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using nlohmann::json;
using test_support::errorOf;
using test_support::ScratchDir;

constexpr float kSkinTolerance = 1e-5f;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

using test_support::base64;

// A .gltf built in memory: each accessor call appends its data to the one buffer as a
// buffer view and returns the accessor's index; the test fills in nodes, meshes and skins.
class GltfFile {
 public:
  GltfFile() { json_["asset"] = {{"version", "2.0"}}; }

  int floats(const std::vector<float>& values, const char* type, int components) {
    return add(values.data(), values.size(), sizeof(float), TINYGLTF_COMPONENT_TYPE_FLOAT, false,
               type, components);
  }
  int ubytes(const std::vector<std::uint8_t>& values, const char* type, int components,
             bool normalized) {
    return add(values.data(), values.size(), 1, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, normalized,
               type, components);
  }
  int ushorts(const std::vector<std::uint16_t>& values, const char* type, int components,
              bool normalized) {
    return add(values.data(), values.size(), 2, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, normalized,
               type, components);
  }
  // A SCALAR float accessor with the min and max animation inputs must declare.
  int times(const std::vector<float>& values) {
    const int index = floats(values, "SCALAR", 1);
    json_["accessors"][index]["min"] = {values.front()};
    json_["accessors"][index]["max"] = {values.back()};
    return index;
  }

  json& operator[](const char* key) { return json_[key]; }

  std::string text() const {
    json out = json_;
    out["buffers"] = {{{"byteLength", bytes_.size()},
                       {"uri", "data:application/octet-stream;base64," + base64(bytes_)}}};
    return out.dump();
  }

 private:
  int add(const void* data, std::size_t count, std::size_t size, int componentType, bool normalized,
          const char* type, int components) {
    const std::size_t offset = bytes_.size();
    const std::size_t length = count * size;
    bytes_.resize(offset + ((length + 3) & ~std::size_t(3)), 0);  // 4-byte aligned views
    std::memcpy(bytes_.data() + offset, data, length);
    json_["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}});
    json accessor = {{"bufferView", json_["bufferViews"].size() - 1},
                     {"componentType", componentType},
                     {"count", count / static_cast<std::size_t>(components)},
                     {"type", type}};
    if (normalized) accessor["normalized"] = true;
    json_["accessors"].push_back(std::move(accessor));
    return static_cast<int>(json_["accessors"].size()) - 1;
  }

  json json_;
  std::vector<unsigned char> bytes_;
};

// The accessors skinnedQuad() makes, in this order.
enum Accessor { kPosition, kNormal, kIndices, kJoints, kWeights, kInverseBind };

// A unit quad in z = 0 (v0 (0,0), v1 (1,0), v2 (1,1), v3 (0,1)) named "quad", facing +z,
// skinned to two joints: v0, v1 joint 0; v2 0.5 joint 0 + 0.5 joint 1; v3 joint 1.
//   node 0: the quad's node (mesh 0, skin 0); node 1: joint 0 at the origin, the parent of
//   node 2: joint 1 at (0,1,0). Skin 0: joints [1, 2], inverse binds I and T(0,-1,0).
// JOINTS_0 are unsigned bytes, WEIGHTS_0 floats.
GltfFile skinnedQuad() {
  GltfFile file;
  file.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", 3);
  file.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3);
  file.ushorts({0, 1, 2, 0, 2, 3}, "SCALAR", 1, false);
  file.ubytes({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, "VEC4", 4, false);
  file.floats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0}, "VEC4", 4);
  file.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
               1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
              "MAT4", 16);
  file["meshes"] = {{{"name", "quad"},
                     {"primitives",
                      {{{"attributes",
                         {{"POSITION", kPosition},
                          {"NORMAL", kNormal},
                          {"JOINTS_0", kJoints},
                          {"WEIGHTS_0", kWeights}}},
                        {"indices", kIndices}}}}}};
  file["nodes"] = {{{"mesh", 0}, {"skin", 0}}, {{"children", {2}}}, {{"translation", {0, 1, 0}}}};
  file["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", kInverseBind}}};
  file["scenes"] = {{{"nodes", {0, 1}}}};
  file["scene"] = 0;
  return file;
}

json& primitive(GltfFile& file, int index = 0) {
  return file["meshes"][0]["primitives"][index];
}

// The same quad, not skinned, with one morph target that moves v2 by (0,0,2) and the
// mesh's weight 0.5. Accessors: POSITION, NORMAL, indices, then the target's offsets (3).
constexpr int kTargetOffsets = 3;
GltfFile morphedQuad() {
  GltfFile file;
  file.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", 3);
  file.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3);
  file.ushorts({0, 1, 2, 0, 2, 3}, "SCALAR", 1, false);
  file.floats({0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0}, "VEC3", 3);
  file["meshes"] = {{{"name", "quad"},
                     {"weights", {0.5}},
                     {"primitives",
                      {{{"attributes", {{"POSITION", kPosition}, {"NORMAL", kNormal}}},
                        {"indices", kIndices},
                        {"targets", {{{"POSITION", kTargetOffsets}}}}}}}}};
  file["nodes"] = {{{"mesh", 0}}};
  return file;
}

LoadedModel load(const ScratchDir& dir, const GltfFile& file) {
  return loadGltf(dir.write("model.gltf", file.text()));
}

// The error loading `file`, checked to be one line starting with the file's path, with
// the path taken off.
std::string errorFor(const ScratchDir& dir, const GltfFile& file) {
  const std::filesystem::path path = dir.write("model.gltf", file.text());
  const std::string message = errorOf([&] { loadGltf(path); });
  const std::string prefix = path.string() + ": ";
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

void expectVec4(const glm::vec4& actual, const glm::vec4& expected, const std::string& what,
                float tolerance = kSkinTolerance) {
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(actual[i], expected[i], tolerance) << what << "[" << i << "]";
}

void expectMat4(const glm::mat4& actual, const glm::mat4& expected, const std::string& what) {
  for (int c = 0; c < 4; ++c)
    expectVec4(actual[c], expected[c], what + " column " + std::to_string(c));
}

// The four influences of skinnedQuad(), as it writes them.
void expectQuadInfluences(const Mesh& mesh) {
  ASSERT_EQ(mesh.skin.size(), 4u);
  EXPECT_EQ(mesh.skin[0].joints, glm::uvec4(0, 0, 0, 0));
  EXPECT_EQ(mesh.skin[2].joints, glm::uvec4(0, 1, 0, 0));
  EXPECT_EQ(mesh.skin[3].joints, glm::uvec4(1, 0, 0, 0));
  expectVec4(mesh.skin[0].weights, {1, 0, 0, 0}, "v0 weights");
  expectVec4(mesh.skin[1].weights, {1, 0, 0, 0}, "v1 weights");
  expectVec4(mesh.skin[2].weights, {0.5f, 0.5f, 0, 0}, "v2 weights");
  expectVec4(mesh.skin[3].weights, {1, 0, 0, 0}, "v3 weights");
}

TEST(SkinLoader, SkinnedQuadLoadsWithARigAndJointMatrices) {
  ScratchDir dir;
  const LoadedModel model = load(dir, skinnedQuad());
  test_support::expectDrawable(model);
  ASSERT_NE(model.rig, nullptr);
  ASSERT_EQ(model.meshes.size(), 1u);
  expectQuadInfluences(model.meshes[0]);
  ASSERT_EQ(model.objects.size(), 1u);
  ASSERT_EQ(model.objects[0].joints.size(), 2u) << "one matrix per joint of skin 0";
  // At rest: joint 0 is I * I; joint 1 is T(0,1,0) * T(0,-1,0) = I.
  expectMat4(model.objects[0].joints[0], glm::mat4(1.0f), "joint 0");
  expectMat4(model.objects[0].joints[1], glm::mat4(1.0f), "joint 1");
  ASSERT_EQ(model.rig->skins.size(), 1u);
  EXPECT_EQ(model.rig->skins[0].joints.size(), 2u);
  // Skins used to be dropped with "skins and morph targets are ignored; ...".
  EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
  for (const std::string& warning : model.warnings)
    EXPECT_EQ(warning.find("ignored"), std::string::npos) << warning;
}

TEST(SkinLoader, UnsignedShortJointsAndNormalizedWeights) {
  ScratchDir dir;
  {
    // JOINTS_0 as unsigned shorts, WEIGHTS_0 as normalized unsigned bytes: 255 is 1;
    // v2's 128 and 127 are 128/255 = 0.5019608 and 127/255 = 0.4980392, summing to 1.
    GltfFile file = skinnedQuad();
    primitive(file)["attributes"]["JOINTS_0"] =
        file.ushorts({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, "VEC4", 4, false);
    primitive(file)["attributes"]["WEIGHTS_0"] =
        file.ubytes({255, 0, 0, 0, 255, 0, 0, 0, 128, 127, 0, 0, 255, 0, 0, 0}, "VEC4", 4, true);
    const LoadedModel model = load(dir, file);
    const Mesh& mesh = model.meshes.at(0);
    ASSERT_EQ(mesh.skin.size(), 4u);
    EXPECT_EQ(mesh.skin[2].joints, glm::uvec4(0, 1, 0, 0));
    EXPECT_EQ(mesh.skin[3].joints, glm::uvec4(1, 0, 0, 0));
    expectVec4(mesh.skin[2].weights, {0.5019608f, 0.4980392f, 0, 0}, "normalized bytes");
    expectVec4(mesh.skin[0].weights, {1, 0, 0, 0}, "255 is 1");
    EXPECT_TRUE(model.warnings.empty());
  }
  {
    // Normalized unsigned shorts: 65535 is 1, 32768 + 32767 = 65535 is 1 too.
    GltfFile file = skinnedQuad();
    primitive(file)["attributes"]["WEIGHTS_0"] = file.ushorts(
        {65535, 0, 0, 0, 65535, 0, 0, 0, 32768, 32767, 0, 0, 65535, 0, 0, 0}, "VEC4", 4, true);
    const Mesh mesh = load(dir, file).meshes.at(0);
    // 32768 / 65535 = 0.50000763, 32767 / 65535 = 0.49999237.
    expectVec4(mesh.skin[2].weights, {0.50000763f, 0.49999237f, 0, 0}, "normalized shorts");
  }
  {
    // A joint index above 255: a skin of 258 joints (nodes 1..258, outside the drawn
    // scene) and v3 on joint 257, which only 16 bits hold.
    GltfFile file = skinnedQuad();
    primitive(file)["attributes"]["JOINTS_0"] =
        file.ushorts({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 257, 0, 0, 0}, "VEC4", 4, false);
    json joints = json::array();
    for (int node = 1; node <= 258; ++node) {
      joints.push_back(node);
      if (node > 2) file["nodes"].push_back({{"translation", {0, 0, 0}}});
    }
    file["skins"][0] = {{"joints", joints}};
    file["scenes"][0]["nodes"] = {0};
    const LoadedModel model = load(dir, file);
    EXPECT_EQ(model.meshes.at(0).skin[3].joints, glm::uvec4(257, 0, 0, 0));
    EXPECT_EQ(model.objects.at(0).joints.size(), 258u);
  }
}

TEST(SkinLoader, WeightsThatSumToAHalfAreRenormalized) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  // Every vertex's weights sum to 0.5; divided by the sum: (1,0,0,0), (1,0,0,0),
  // (0.5,0.5,0,0), (1,0,0,0), as skinnedQuad() writes them.
  primitive(file)["attributes"]["WEIGHTS_0"] =
      file.floats({0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0.25f, 0.25f, 0, 0, 0.5f, 0, 0, 0}, "VEC4", 4);
  primitive(file)["attributes"]["JOINTS_0"] =
      file.ubytes({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, "VEC4", 4, false);
  const LoadedModel model = load(dir, file);
  const Mesh& mesh = model.meshes.at(0);
  ASSERT_EQ(mesh.skin.size(), 4u);
  expectVec4(mesh.skin[0].weights, {1, 0, 0, 0}, "v0");
  expectVec4(mesh.skin[1].weights, {0, 1, 0, 0}, "v1 (0, 0.5, 0, 0)");
  expectVec4(mesh.skin[2].weights, {0.5f, 0.5f, 0, 0}, "v2");
  expectVec4(mesh.skin[3].weights, {1, 0, 0, 0}, "v3");
  EXPECT_TRUE(model.warnings.empty());
}

TEST(SkinLoader, MissingInverseBindMatricesAreIdentity) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  file["skins"][0].erase("inverseBindMatrices");
  file["nodes"][1]["translation"] = {0, 3, 0};
  const LoadedModel model = load(dir, file);
  ASSERT_EQ(model.objects.at(0).joints.size(), 2u);
  // Identity inverse binds: each joint matrix is its joint's world transform,
  // T(0,3,0) for joint 0 and T(0,3,0) T(0,1,0) = T(0,4,0) for joint 1.
  glm::mat4 expected(1.0f);
  expected[3] = {0, 3, 0, 1};
  expectMat4(model.objects[0].joints[0], expected, "joint 0");
  expected[3] = {0, 4, 0, 1};
  expectMat4(model.objects[0].joints[1], expected, "joint 1");
  for (const std::string& warning : model.warnings)
    EXPECT_EQ(warning.find("ignored"), std::string::npos) << warning;
}

// inverseBindMatrices is optional (the skin schema does not require it), but tinygltf 2.7's
// ParseSkin reads it as a required property and appends "'inverseBindMatrices' property is
// missing in Skin." to its error text, which load() (engine/io/gltf_loader.cpp) drops
// instead of passing it on as a warning.
TEST(SkinLoader, MissingInverseBindMatricesGiveNoWarning) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  file["skins"][0].erase("inverseBindMatrices");
  const LoadedModel model = load(dir, file);
  for (const std::string& warning : model.warnings) ADD_FAILURE() << warning;
}

TEST(SkinLoader, AnAnimatedJointMovesTheQuad) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  // "bend": joint 1 (node 2) from the identity to 90 degrees about z at t = 1.
  const int input = file.times({0.0f, 1.0f});
  const int output = file.floats({0, 0, 0, 1, 0, 0, 0.70710678f, 0.70710678f}, "VEC4", 4);
  file["animations"] = {
      {{"name", "bend"},
       {"samplers", {{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}}}}};
  LoadedModel model = load(dir, file);
  ASSERT_NE(model.rig, nullptr);
  ASSERT_EQ(model.rig->animations.size(), 1u);
  EXPECT_EQ(findAnimation(*model.rig, "bend"), std::optional<std::uint32_t>(0));
  poseRig(*model.rig, 0, 1.0f, glm::mat4(1.0f), model.objects);
  // J1 = T(0,1,0) Rz(90) T(0,-1,0), a quarter turn about (0,1,0): v3 (0,1,0) is the pivot;
  // v2 (1,1,0) goes to (0,2,0) under J1 and stays under joint 0: half of each, (0.5,1.5,0).
  const Mesh& mesh = model.meshes.at(0);
  const glm::vec3 v2 = deformedPosition(mesh, model.objects[0], 2);
  const glm::vec3 v3 = deformedPosition(mesh, model.objects[0], 3);
  expectVec4(glm::vec4(v2, 1), {0.5f, 1.5f, 0, 1}, "v2");
  expectVec4(glm::vec4(v3, 1), {0, 1, 0, 1}, "v3");
}

TEST(SkinLoader, MorphTargetsAndTheirWeightsLoad) {
  ScratchDir dir;
  {
    const LoadedModel model = load(dir, morphedQuad());
    ASSERT_NE(model.rig, nullptr) << "a mesh with morph targets can move";
    const Mesh& mesh = model.meshes.at(0);
    ASSERT_EQ(mesh.targets.size(), 1u);
    ASSERT_EQ(mesh.targets[0].positions.size(), 4u);
    EXPECT_EQ(mesh.targets[0].positions[2], glm::vec3(0, 0, 2));
    EXPECT_TRUE(mesh.targets[0].normals.empty());
    EXPECT_TRUE(mesh.skin.empty());
    EXPECT_EQ(model.objects.at(0).morphWeights, (std::vector<float>{0.5f})) << "the mesh's";
    EXPECT_TRUE(model.objects[0].joints.empty());
    // 0.5 of (0,0,2) on v2 (1,1,0).
    const glm::vec3 v2 = deformedPosition(mesh, model.objects[0], 2);
    expectVec4(glm::vec4(v2, 1), {1, 1, 1, 1}, "v2 at weight 0.5");
    EXPECT_TRUE(model.warnings.empty());
  }
  {
    GltfFile file = morphedQuad();
    file["nodes"][0]["weights"] = {0.25};
    EXPECT_EQ(load(dir, file).objects.at(0).morphWeights, (std::vector<float>{0.25f}))
        << "the node's weights win over the mesh's";
  }
  {
    GltfFile file = morphedQuad();
    file["meshes"][0].erase("weights");
    EXPECT_EQ(load(dir, file).objects.at(0).morphWeights, (std::vector<float>{0.0f}))
        << "no weights: 0";
  }
}

// --- malformed skins -----------------------------------------------------------------------

TEST(SkinLoaderErrors, JointIndexBeyondTheSkin) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  primitive(file)["attributes"]["JOINTS_0"] =
      file.ubytes({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 0, 0}, "VEC4", 4, false);
  EXPECT_EQ(errorFor(dir, file), "mesh 'quad' uses joint 2 but skin 0 has 2 joints");
}

TEST(SkinLoaderErrors, WeightsSummingToZero) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  const int weights =
      file.floats({1, 0, 0, 0, 0, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0}, "VEC4", 4);
  primitive(file)["attributes"]["WEIGHTS_0"] = weights;
  EXPECT_EQ(errorFor(dir, file), "mesh 0 primitive 0: WEIGHTS_0 (accessor " +
                                     std::to_string(weights) + ") of vertex 1 sum to 0");
}

TEST(SkinLoaderErrors, NegativeOrNaNWeight) {
  ScratchDir dir;
  for (const float bad : {-0.25f, kNaN}) {
    SCOPED_TRACE(bad);
    GltfFile file = skinnedQuad();
    const int weights =
        file.floats({1, 0, 0, 0, 1, 0, 0, 0, 1.25f, bad, 0, 0, 1, 0, 0, 0}, "VEC4", 4);
    primitive(file)["attributes"]["WEIGHTS_0"] = weights;
    EXPECT_EQ(errorFor(dir, file), "mesh 0 primitive 0: WEIGHTS_0 (accessor " +
                                       std::to_string(weights) +
                                       ") of vertex 2 has a negative, NaN or infinite weight");
  }
}

TEST(SkinLoaderErrors, JointsWithoutWeights) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  primitive(file)["attributes"].erase("WEIGHTS_0");
  EXPECT_EQ(errorFor(dir, file), "mesh 0 primitive 0: has JOINTS_0 without WEIGHTS_0");
  GltfFile weightsOnly = skinnedQuad();
  primitive(weightsOnly)["attributes"].erase("JOINTS_0");
  EXPECT_EQ(errorFor(dir, weightsOnly), "mesh 0 primitive 0: has WEIGHTS_0 without JOINTS_0");
}

TEST(SkinLoaderErrors, SkinWithoutJoints) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  file["skins"][0] = {{"joints", json::array()}};
  EXPECT_EQ(errorFor(dir, file), "skin 0 has no joints");
}

TEST(SkinLoaderErrors, SkinJointNodeOutOfRange) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  file["skins"][0]["joints"] = {1, 99};
  EXPECT_EQ(errorFor(dir, file), "skin 0 has joint 99, which does not exist (3 nodes)");
  file["skins"][0]["joints"] = {-1, 2};
  EXPECT_EQ(errorFor(dir, file), "skin 0 has joint -1, which does not exist (3 nodes)");
}

TEST(SkinLoaderErrors, NodeSkinOutOfRange) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  file["nodes"][0]["skin"] = 5;
  EXPECT_EQ(errorFor(dir, file), "node 0 uses skin 5, which does not exist (1 skins)");
}

TEST(SkinLoaderErrors, FewerInverseBindMatricesThanJoints) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  const int one = file.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, "MAT4", 16);
  file["skins"][0]["inverseBindMatrices"] = one;
  EXPECT_EQ(errorFor(dir, file), "skin 0 inverseBindMatrices (accessor " + std::to_string(one) +
                                     ") has 1 matrices for 2 joints");
}

TEST(SkinLoaderErrors, NaNInverseBindMatrix) {
  ScratchDir dir;
  GltfFile file = skinnedQuad();
  const int matrices = file.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,    0, 1,  //
                                    1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, kNaN, 0, 1},
                                   "MAT4", 16);
  file["skins"][0]["inverseBindMatrices"] = matrices;
  EXPECT_EQ(errorFor(dir, file), "skin 0 inverseBindMatrices (accessor " +
                                     std::to_string(matrices) + ") matrix 1 is NaN or infinite");
}

// --- malformed morph targets ---------------------------------------------------------------

TEST(SkinLoaderErrors, MorphTargetCountOtherThanTheVertices) {
  ScratchDir dir;
  GltfFile file = morphedQuad();
  const int three = file.floats({0, 0, 0, 0, 0, 0, 0, 0, 2}, "VEC3", 3);
  primitive(file)["targets"][0]["POSITION"] = three;
  EXPECT_EQ(errorFor(dir, file),
            "mesh 0 primitive 0: morph target 0 POSITION has 3 elements but POSITION has 4");
}

TEST(SkinLoaderErrors, NaNMorphTargetOffset) {
  ScratchDir dir;
  GltfFile file = morphedQuad();
  const int offsets = file.floats({0, 0, 0, 0, 0, 0, 0, 0, 2, 0, kNaN, 0}, "VEC3", 3);
  primitive(file)["targets"][0]["POSITION"] = offsets;
  EXPECT_EQ(errorFor(dir, file), "mesh 0 primitive 0: morph target 0 POSITION (accessor " +
                                     std::to_string(offsets) + ") of vertex 3 is NaN or infinite");
}

TEST(SkinLoaderErrors, MeshWeightsOtherThanTheTargets) {
  ScratchDir dir;
  GltfFile file = morphedQuad();
  file["meshes"][0]["weights"] = {0.5, 0.5};
  EXPECT_EQ(errorFor(dir, file), "mesh 0 has 2 morph weights for 1 morph targets");
  file["meshes"][0].erase("weights");
  file["nodes"][0]["weights"] = {0.5, 0.5, 0.5};
  EXPECT_EQ(errorFor(dir, file), "node 0 has 3 morph weights for 1 morph targets");
}

TEST(SkinLoaderErrors, PrimitivesWithDifferentTargetCounts) {
  ScratchDir dir;
  GltfFile file = morphedQuad();
  json second = primitive(file);
  second.erase("targets");
  file["meshes"][0]["primitives"].push_back(second);
  EXPECT_EQ(errorFor(dir, file), "mesh 0 primitive 1 has 0 morph targets, primitive 0 has 1");
}

TEST(SkinLoaderErrors, InfiniteNodeWeight) {
  // JSON has no NaN; 1e40 is past the largest float and reads as infinity.
  ScratchDir dir;
  GltfFile file = morphedQuad();
  file["nodes"][0]["weights"] = {1e40};
  EXPECT_EQ(errorFor(dir, file), "node 0 has a NaN or infinite morph weight");
  file["nodes"][0].erase("weights");
  file["meshes"][0]["weights"] = {-1e40};
  EXPECT_EQ(errorFor(dir, file), "mesh 0 has a NaN or infinite morph weight");
}

}  // namespace
}  // namespace celvk

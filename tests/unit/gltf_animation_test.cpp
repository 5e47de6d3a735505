// Reading glTF animations (io/gltf_animation.h): readAnimations on the Khronos
// InterpolationTest asset (nine animations, STEP/LINEAR/CUBICSPLINE on translation,
// rotation and scale), sampled against values worked out by hand, and on small files
// written here, valid and malformed, each malformed one failing in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include "engine/io/gltf_animation.h"
#include "engine/scene/animation.h"
#include "tests/unit/animation_test_support.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::assetsDir;
using test_support::errorOf;
using namespace animation_test_support;

// --- readAnimations on InterpolationTest ----------------------------------------------

// Parses a .gltf with tinygltf, its images left undecoded (animations do not need them).
tinygltf::Model parseFile(const std::filesystem::path& file) {
  tinygltf::TinyGLTF parser;
  parser.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int,
                           const unsigned char*, int, void*) { return true; },
                        nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = file.extension() == ".glb";
  const bool parsed = binary ? parser.LoadBinaryFromFile(&model, &err, &warn, file.string())
                             : parser.LoadASCIIFromFile(&model, &err, &warn, file.string());
  if (!parsed) ADD_FAILURE() << file << ": " << err;
  return model;
}

std::optional<std::filesystem::path> interpolationTestFile() {
  const std::optional<std::filesystem::path> assets = assetsDir();
  if (!assets) return std::nullopt;
  const std::filesystem::path file = *assets / "InterpolationTest/glTF/InterpolationTest.gltf";
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(file, ignored)) return std::nullopt;
  return file;
}

#define REQUIRE_INTERPOLATION_TEST(file)                                      \
  const std::optional<std::filesystem::path> file = interpolationTestFile();  \
  if (!file)                                                                  \
  GTEST_SKIP() << "InterpolationTest not found under the assets folder (set " \
                  "CELVK_ASSETS_DIR or the CMake cache variable CELVK_ASSETS_DIR)"

TEST(AnimationInterpolationTest, ReadsTheNineAnimations) {
  REQUIRE_INTERPOLATION_TEST(file);
  const std::vector<Animation> animations = gltf::readAnimations(parseFile(*file));
  struct Expected {
    const char* name;
    std::uint32_t node;
    AnimatedProperty property;
    Interpolation interpolation;
    float duration;  // the last input time, from the file's input accessor max
  };
  using P = AnimatedProperty;
  using I = Interpolation;
  const Expected expected[] = {
      {"Step Scale", 0, P::Scale, I::Step, 1.6666666f},
      {"Linear Scale", 3, P::Scale, I::Linear, 1.6666666f},
      {"CubicSpline Scale", 4, P::Scale, I::CubicSpline, 1.6666666f},
      {"Step Rotation", 5, P::Rotation, I::Step, 1.7083334f},
      {"CubicSpline Rotation", 6, P::Rotation, I::CubicSpline, 1.7083334f},
      {"Linear Rotation", 7, P::Rotation, I::Linear, 1.7083334f},
      {"Step Translation", 8, P::Translation, I::Step, 1.7083334f},
      {"CubicSpline Translation", 9, P::Translation, I::CubicSpline, 1.6666666f},
      {"Linear Translation", 10, P::Translation, I::Linear, 1.6666666f},
  };
  ASSERT_EQ(animations.size(), std::size(expected));
  for (std::size_t i = 0; i < animations.size(); ++i) {
    const Animation& animation = animations[i];
    SCOPED_TRACE(expected[i].name);
    EXPECT_EQ(animation.name, expected[i].name);
    ASSERT_EQ(animation.channels.size(), 1u);
    ASSERT_EQ(animation.samplers.size(), 1u);
    EXPECT_EQ(animation.channels[0].node, expected[i].node);
    EXPECT_EQ(animation.channels[0].property, expected[i].property);
    EXPECT_EQ(animation.channels[0].sampler, 0u);
    const AnimationSampler& sampler = animation.samplers[0];
    EXPECT_EQ(sampler.interpolation, expected[i].interpolation);
    EXPECT_EQ(sampler.times.size(), 5u);
    EXPECT_EQ(sampler.components, expected[i].property == P::Rotation ? 4u : 3u);
    const std::size_t rows = expected[i].interpolation == I::CubicSpline ? 15 : 5;
    EXPECT_EQ(sampler.values.size(), rows * sampler.components);
    EXPECT_NEAR(animation.duration, expected[i].duration, 1e-6f);
  }
}

// The keyframes, as a script printed them from interpolation.bin (float32):
//   Scale inputs (all three):  0.0416667, 0.4166667, 0.875, 1.25, 1.6666666
//   Scale values:              1, 0.5, 1, 0.5, 1 (each x = y = z); the CUBICSPLINE tangents 0
//   Rotation inputs (all):     0, 0.4166667, 0.875, 1.25, 1.7083334
//   Rotation values about z:   0, -45, -90, -135, -180 degrees: (0, 0, -sin(a/2), cos(a/2))
//   CUBICSPLINE rotation tangents (in = out) per key, (0, 0, z, w): key 1 (-0.0478909,
//     0.9988527), key 2 (-0.0354643, 0.9993710), key 3 (-0.0503189, 0.9987332), else (0,0,0,1)
//   Step translation inputs:   0, 0.4583333, 0.8333333, 1.2916666, 1.7083334
//   Other translation inputs:  0, 0.4166667, 0.8333333, 1.25, 1.6666666
//   Step translation y:        6.665226, 10, 6, 10, 6 (x = 0, z = 0)
//   CUBICSPLINE translation:   x = 3.3051798, y = 6.640117, 10, 6, 10, 6; tangents 0
//   Linear translation:        x = -3.2975807, y = 6.621015, 10, 6, 10, 6
TEST(AnimationInterpolationTest, SamplesMatchTheSpecificationFormulas) {
  REQUIRE_INTERPOLATION_TEST(file);
  const std::vector<Animation> animations = gltf::readAnimations(parseFile(*file));
  ASSERT_EQ(animations.size(), 9u);
  const auto at = [&](std::size_t animation, float time) {
    const bool rotation = animations[animation].channels[0].property == AnimatedProperty::Rotation;
    return sample(animations[animation].samplers[0], time, rotation);
  };

  // Step Scale: before the first key (0.0417) its value; t = 0.5 holds key 1 (0.4167);
  // exactly at key 2 (t = 0.875) key 2; after the end the last.
  expectNear(at(0, 0.0f), {1, 1, 1}, "Step Scale t = 0");
  expectNear(at(0, 0.5f), {0.5f, 0.5f, 0.5f}, "Step Scale t = 0.5");
  expectNear(at(0, 0.875f), {1, 1, 1}, "Step Scale t = 0.875");
  expectNear(at(0, 5.0f), {1, 1, 1}, "Step Scale t = 5");

  // Linear Scale, t = 0.6: s = (0.6 - 0.4166667) / (0.875 - 0.4166667) = 0.4;
  // 0.6 * 0.5 + 0.4 * 1 = 0.7.
  expectNear(at(1, 0.6f), {0.7f, 0.7f, 0.7f}, "Linear Scale t = 0.6");

  // CubicSpline Scale, t = 0.6, s = 0.4, zero tangents: h00 = 2*0.064 - 3*0.16 + 1 = 0.648,
  // h01 = 0.352; 0.648 * 0.5 + 0.352 * 1 = 0.676.
  expectNear(at(2, 0.6f), {0.676f, 0.676f, 0.676f}, "CubicSpline Scale t = 0.6");

  // Step Rotation, t = 0.5: key 1, -45 degrees about z.
  expectNear(at(3, 0.5f), {0, 0, -0.38268346f, 0.92387956f}, "Step Rotation t = 0.5");

  // CubicSpline Rotation, t = 0.6: segment 1..2, td = 0.4583333, s = 0.4; h00 = 0.648,
  // h10 = 0.144, h01 = 0.352, h11 = -0.096:
  //   z = 0.648*-0.3826835 + 0.4583333*0.144*-0.0478909 + 0.352*-0.7071068
  //       + 0.4583333*-0.096*-0.0354643 = -0.4984809
  //   w = 0.648*0.9238796 + 0.066*0.9988527 + 0.352*0.7071068 - 0.044*0.9993710 = 0.8695276
  //   normalized (length 1.0022784): (0, 0, -0.4973479, 0.8675512).
  expectNear(at(4, 0.6f), {0, 0, -0.4973479f, 0.8675512f}, "CubicSpline Rotation t = 0.6");

  // Linear Rotation, t = 0.6, s = 0.4 between -45 and -90 degrees: slerp turns at constant
  // speed, so -63 degrees: (0, 0, -sin 31.5, cos 31.5).
  expectNear(at(5, 0.6f), {0, 0, -0.52249856f, 0.85264016f}, "Linear Rotation t = 0.6");
  // t = 1.5: s = (1.5 - 1.25) / (1.7083334 - 1.25) = 0.5454545 between -135 and -180:
  // -159.545 degrees: (0, 0, -sin 79.773, cos 79.773).
  expectNear(at(5, 1.5f), {0, 0, -0.9841112f, 0.1775532f}, "Linear Rotation t = 1.5");

  // Step Translation, t = 1: key 2 (t = 0.8333333), y = 6.
  expectNear(at(6, 1.0f), {0, 6, 0}, "Step Translation t = 1");

  // CubicSpline Translation, t = 0.5: s = (0.5 - 0.4166667) / 0.4166667 = 0.2, zero
  // tangents: h00 = 2*0.008 - 3*0.04 + 1 = 0.896, h01 = 0.104; y = 0.896*10 + 0.104*6 = 9.584.
  expectNear(at(7, 0.5f), {3.3051798f, 9.584f, 0}, "CubicSpline Translation t = 0.5");

  // Linear Translation, t = 0.5: s = 0.2; y = 0.8*10 + 0.2*6 = 9.2.
  expectNear(at(8, 0.5f), {-3.2975807f, 9.2f, 0}, "Linear Translation t = 0.5");
  // Before the first key is impossible (t = 0 is the first); at it the first value.
  expectNear(at(8, 0.0f), {-3.2975807f, 6.6210146f, 0}, "Linear Translation t = 0");
}

// The animated Khronos samples in the assets folder read without error (Fox's animation
// buffer views have a byteStride, which readFloats follows).
TEST(AnimationAssets, AnimatedSampleModelsRead) {
  const std::optional<std::filesystem::path> assets = assetsDir();
  if (!assets) GTEST_SKIP() << "assets folder not found (set CELVK_ASSETS_DIR)";
  struct Sample {
    const char* file;
    std::size_t animations;
  };
  const Sample samples[] = {{"BoxAnimated/glTF/BoxAnimated.gltf", 1},
                            {"AnimatedMorphCube/glTF/AnimatedMorphCube.gltf", 1},
                            {"CesiumMan/glTF-Binary/CesiumMan.glb", 1},
                            {"Fox/glTF/Fox.gltf", 3}};
  std::size_t found = 0;
  for (const Sample& sample : samples) {
    const std::filesystem::path file = *assets / sample.file;
    if (!std::filesystem::is_regular_file(file)) continue;
    ++found;
    SCOPED_TRACE(sample.file);
    std::vector<Animation> animations;
    EXPECT_NO_THROW(animations = gltf::readAnimations(parseFile(file)));
    EXPECT_EQ(animations.size(), sample.animations);
    for (const Animation& animation : animations) {
      EXPECT_FALSE(animation.channels.empty());
      EXPECT_GT(animation.duration, 0.0f);
    }
  }
  if (found == 0) GTEST_SKIP() << "no animated sample model under " << *assets;
}

// The glTF-Validator's own animation cases (EdgeCases/validator): each file the validator
// reports an animation error for fails here in one line saying what is wrong. valid.gltf
// and the two quaternion cases fail on their inputs instead: accessors without a buffer
// view are zeros by the specification, and times 0, 0 do not increase (the validator does
// not check data that is not in a buffer). sampler_bufferview_bytestride.gltf is left out:
// tinygltf refuses its buffer (no uri); AnimationRead.ByteStrideIsFollowed has the case.
TEST(AnimationAssets, ValidatorCasesFailInOneLine) {
  const std::optional<std::filesystem::path> assets = assetsDir();
  if (!assets) GTEST_SKIP() << "assets folder not found (set CELVK_ASSETS_DIR)";
  const std::filesystem::path folder = *assets / "EdgeCases/validator";
  if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << "no EdgeCases under " << *assets;
  // The message, or its start when `prefix`; a null message: the file reads.
  struct Case {
    const char* file;
    const char* message;
    bool prefix = false;
  };
  const char* const notIncreasing =
      "animation 0 sampler 0: input accessor 0 key 1 is 0, not after key 0 (0); ";
  const Case cases[] = {
      {"animation/channel_duplicate_targets.gltf",
       "animation 0 channel 1 targets the scale of node 0, as channel 0 does already"},
      {"animation/channel_node_matrix.gltf",
       "animation 0 channel 0 targets the scale of node 0, which has a matrix; only nodes with "
       "TRS properties may be animated"},
      {"animation/channel_node_no_morphs.gltf",
       "animation 0 channel 0 targets the weights of node 0, which has no mesh"},
      {"animation/sampler_input_format_invalid.gltf",
       "animation 0 sampler 0: accessor 0 (input) is SCALAR of UNSIGNED_INT; input must be "
       "SCALAR of FLOAT"},
      {"animation/sampler_input_no_bounds.gltf",
       "animation 0 sampler 0: input accessor 0 has no min and max, which animation inputs must "
       "declare"},
      {"animation/sampler_output_count_invalid.gltf",
       "animation 0 sampler 0: output accessor 1 has 2 elements; 1 LINEAR key of scale needs 1"},
      {"animation/sampler_output_format_invalid.gltf",
       "animation 0 sampler 0: accessor 1 (scale output) is VEC4 of FLOAT; scale output must be "
       "VEC3 of FLOAT"},
      {"animation/sampler_too_few_cubic_frames.gltf",
       "animation 0 sampler 0: CUBICSPLINE needs at least 2 keys; input accessor 0 has 1"},
      {"animation/unresolved_channel_sampler.gltf",
       "animation 0 channel 0 uses sampler 1, which does not exist (1 samplers)"},
      {"animation/unresolved_channel_target.gltf",
       "animation 0 channel 0 targets node 0, which does not exist (0 nodes)"},
      {"animation/unresolved_sampler_input.gltf",
       "animation 0 sampler 0: input uses accessor 1, which does not exist (1 accessors)"},
      {"animation/unresolved_sampler_output.gltf",
       "animation 0 sampler 0: scale output uses accessor 1, which does not exist (1 accessors)"},
      {"animation_data/invalid_input_values.gltf",
       "animation 0 sampler 0: input accessor 0 key 0 is -1, before time 0"},
      {"animation/valid.gltf", notIncreasing, true},
      {"animation_data/quaternion_non_unit_values.gltf", notIncreasing, true},
      {"animation_data/quaternion_cubic_non_unit_values.gltf", notIncreasing, true},
      {"animation/custom_property.gltf", nullptr},
  };
  for (const Case& test : cases) {
    SCOPED_TRACE(test.file);
    const std::filesystem::path file = folder / test.file;
    if (!std::filesystem::is_regular_file(file)) continue;
    const tinygltf::Model model = parseFile(file);
    if (!test.message) {
      EXPECT_NO_THROW(gltf::readAnimations(model));
      continue;
    }
    const std::string message = errorOf([&] { gltf::readAnimations(model); });
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    if (test.prefix)
      EXPECT_EQ(message.rfind(test.message, 0), 0u) << message;
    else
      EXPECT_EQ(message, test.message);
  }
}

// --- readAnimations on files written here ------------------------------------------------

using test_support::base64;

// A glTF file built in memory: each call appends data to the one buffer (a data URI) as a
// buffer view and an accessor, whose index it returns; the test adds nodes, meshes and
// animations to `json` and parses the result with tinygltf.
class TestFile {
 public:
  TestFile() { json["asset"] = {{"version", "2.0"}}; }

  // A SCALAR float accessor with min and max, as animation inputs must have.
  int times(const std::vector<float>& values) {
    nlohmann::json accessor = floatAccessor(values, 1, "SCALAR");
    float lo = 0.0f, hi = 0.0f;  // JSON has no NaN: finite bounds for the malformed cases
    for (const float v : values) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    accessor["min"] = {lo};
    accessor["max"] = {hi};
    return add(std::move(accessor));
  }

  int floats(const std::vector<float>& values, const char* type, int components) {
    return add(floatAccessor(values, components, type));
  }

  // Normalized signed shorts (SNORM16), `components` per element.
  int shorts(const std::vector<std::int16_t>& values, const char* type, int components) {
    const std::size_t offset = append(values.data(), values.size() * sizeof(std::int16_t));
    return add({{"bufferView", view(offset, values.size() * 2)},
                {"componentType", TINYGLTF_COMPONENT_TYPE_SHORT},
                {"normalized", true},
                {"count", values.size() / static_cast<std::size_t>(components)},
                {"type", type}});
  }

  tinygltf::Model parse() {
    if (!bytes_.empty())
      json["buffers"] = {{{"byteLength", bytes_.size()},
                          {"uri", "data:application/octet-stream;base64," + base64(bytes_)}}};
    const std::string text = json.dump();
    tinygltf::TinyGLTF parser;
    tinygltf::Model model;
    std::string err, warn;
    if (!parser.LoadASCIIFromString(&model, &err, &warn, text.c_str(),
                                    static_cast<unsigned int>(text.size()), ""))
      ADD_FAILURE() << "tinygltf: " << err;
    return model;
  }

  nlohmann::json json;

 private:
  std::size_t append(const void* data, std::size_t size) {
    const std::size_t offset = bytes_.size();
    bytes_.resize(offset + ((size + 3) & ~std::size_t(3)), 0);  // 4-byte aligned views
    std::memcpy(bytes_.data() + offset, data, size);
    return offset;
  }
  int view(std::size_t offset, std::size_t length) {
    json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}});
    return static_cast<int>(json["bufferViews"].size()) - 1;
  }
  nlohmann::json floatAccessor(const std::vector<float>& values, int components, const char* type) {
    const std::size_t offset = append(values.data(), values.size() * sizeof(float));
    return {{"bufferView", view(offset, values.size() * sizeof(float))},
            {"componentType", TINYGLTF_COMPONENT_TYPE_FLOAT},
            {"count", values.size() / static_cast<std::size_t>(components)},
            {"type", type}};
  }
  int add(nlohmann::json accessor) {
    json["accessors"].push_back(std::move(accessor));
    return static_cast<int>(json["accessors"].size()) - 1;
  }

  std::vector<unsigned char> bytes_;
};

nlohmann::json channel(int sampler, int node, const char* path) {
  return {{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}};
}
nlohmann::json samplerJson(int input, int output, const char* interpolation = "LINEAR") {
  return {{"input", input}, {"output", output}, {"interpolation", interpolation}};
}

// One node (node 0, no mesh) translated by one LINEAR sampler over `times` with `values`.
TestFile translationFile(const std::vector<float>& times, const std::vector<float>& values,
                         const char* interpolation = "LINEAR") {
  TestFile file;
  file.json["nodes"] = nlohmann::json::array({nlohmann::json::object()});
  const int input = file.times(times);
  const int output = file.floats(values, "VEC3", 3);
  file.json["animations"] = {{{"name", "bad"},
                              {"samplers", {samplerJson(input, output, interpolation)}},
                              {"channels", {channel(0, 0, "translation")}}}};
  return file;
}

// A mesh of one triangle (accessor `position`) with `targets` morph targets of it.
nlohmann::json triangleMesh(int position, int targets) {
  nlohmann::json primitive = {{"attributes", {{"POSITION", position}}}};
  for (int i = 0; i < targets; ++i) primitive["targets"].push_back({{"POSITION", position}});
  return {{"primitives", {primitive}}};
}

std::string readError(TestFile file) {
  const tinygltf::Model model = file.parse();
  return errorOf([&] { gltf::readAnimations(model); });
}

TEST(AnimationRead, ChannelsSamplersAndDuration) {
  TestFile file;
  file.json["nodes"] = {nlohmann::json::object(), nlohmann::json::object()};
  const int t0 = file.times({0.0f, 1.0f});
  const int t1 = file.times({0.5f, 2.5f, 3.0f});
  const int move = file.floats({0, 0, 0, 1, 2, 3}, "VEC3", 3);
  const int grow = file.floats({1, 1, 1, 2, 2, 2, 3, 3, 3}, "VEC3", 3);
  const int unused = file.floats({0, 0, 0, 1}, "VEC4", 4);
  file.json["animations"] = {
      {{"samplers",
        {samplerJson(t1, unused, "STEP"), samplerJson(t0, move), samplerJson(t1, grow, "STEP")}},
       {"channels",
        {channel(1, 0, "translation"), channel(2, 1, "scale"), channel(1, 1, "translation")}}}};
  const std::vector<Animation> animations = gltf::readAnimations(file.parse());
  ASSERT_EQ(animations.size(), 1u);
  const Animation& animation = animations[0];
  EXPECT_EQ(animation.name, "animation 0");
  // Sampler 0 is used by no channel: dropped, the others renumbered 0 and 1.
  ASSERT_EQ(animation.samplers.size(), 2u);
  ASSERT_EQ(animation.channels.size(), 3u);
  EXPECT_EQ(animation.channels[0].sampler, 0u);
  EXPECT_EQ(animation.channels[1].sampler, 1u);
  EXPECT_EQ(animation.channels[2].sampler, 0u);  // one sampler, two nodes
  EXPECT_EQ(animation.channels[1].node, 1u);
  EXPECT_EQ(animation.channels[1].property, AnimatedProperty::Scale);
  EXPECT_EQ(animation.samplers[0].times, (std::vector<float>{0.0f, 1.0f}));
  EXPECT_EQ(animation.samplers[0].values, (std::vector<float>{0, 0, 0, 1, 2, 3}));
  EXPECT_EQ(animation.samplers[1].interpolation, Interpolation::Step);
  EXPECT_EQ(animation.samplers[1].components, 3u);
  EXPECT_EQ(animation.duration, 3.0f);  // the later of the used samplers' last keys
}

TEST(AnimationRead, NormalizedRotationsBecomeUnitQuaternions) {
  TestFile file;
  file.json["nodes"] = nlohmann::json::array({nlohmann::json::object()});
  const int input = file.times({0.0f, 1.0f});
  // SNORM16: identity, then 90 degrees about z quantized as (0, 0, 23170, 23170) / 32767
  // = 0.7071139 each, 1.00001 long; normalized: 0.7071068 each. And a float quaternion
  // written twice too long, halved.
  const int output = file.shorts({0, 0, 0, 32767, 0, 0, 23170, 23170}, "VEC4", 4);
  const int twice = file.floats({0, 0, 0, 2, 0, 2, 0, 0}, "VEC4", 4);
  file.json["nodes"].push_back(nlohmann::json::object());
  file.json["animations"] = {
      {{"name", "turn"},
       {"samplers", {samplerJson(input, output), samplerJson(input, twice, "STEP")}},
       {"channels", {channel(0, 0, "rotation"), channel(1, 1, "rotation")}}}};
  const std::vector<Animation> animations = gltf::readAnimations(file.parse());
  ASSERT_EQ(animations.size(), 1u);
  EXPECT_EQ(animations[0].name, "turn");
  expectNear(animations[0].samplers[0].values, {0, 0, 0, 1, 0, 0, 0.70710678f, 0.70710678f},
             "SNORM16 keys");
  expectNear(animations[0].samplers[1].values, {0, 0, 0, 1, 0, 1, 0, 0}, "float keys");
}

TEST(AnimationRead, CubicSplineRotationNormalizesValuesNotTangents) {
  TestFile file;
  file.json["nodes"] = nlohmann::json::array({nlohmann::json::object()});
  const int input = file.times({0.0f, 1.0f});
  // Per key: in-tangent, value (twice too long), out-tangent.
  const int output = file.floats({0, 0, 3, 0, 0, 0, 0, 2, 0, 0, 0, 5,  //
                                  0, 0, 7, 0, 0, 0, 2, 0, 0, 0, 0, 0},
                                 "VEC4", 4);
  file.json["animations"] = {{{"samplers", {samplerJson(input, output, "CUBICSPLINE")}},
                              {"channels", {channel(0, 0, "rotation")}}}};
  const std::vector<Animation> animations = gltf::readAnimations(file.parse());
  ASSERT_EQ(animations.size(), 1u);
  EXPECT_EQ(animations[0].samplers[0].values,
            (std::vector<float>{0, 0, 3, 0, 0, 0, 0, 1, 0, 0, 0, 5,  //
                                0, 0, 7, 0, 0, 0, 1, 0, 0, 0, 0, 0}));
}

TEST(AnimationRead, WeightsHaveOneComponentPerMorphTarget) {
  TestFile file;
  const int position = file.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  file.json["meshes"] = nlohmann::json::array({triangleMesh(position, 2)});
  file.json["nodes"] = nlohmann::json::array({{{"mesh", 0}}});
  const int input = file.times({0.0f, 2.0f});
  // CUBICSPLINE: per key the in-tangents of both targets, their values, their out-tangents.
  const int output = file.floats({0, 0, 0, 0, 0, 0, /*key 1*/ 0, 0, 1, 0.5f, 0, 0}, "SCALAR", 1);
  file.json["animations"] = {{{"samplers", {samplerJson(input, output, "CUBICSPLINE")}},
                              {"channels", {channel(0, 0, "weights")}}}};
  const std::vector<Animation> animations = gltf::readAnimations(file.parse());
  ASSERT_EQ(animations.size(), 1u);
  const AnimationSampler& sampler = animations[0].samplers[0];
  EXPECT_EQ(sampler.components, 2u);
  EXPECT_EQ(animations[0].channels[0].property, AnimatedProperty::Weights);
  // t = 1, s = 0.5, zero tangents: half of each target's key 1 value.
  expectNear(sample(sampler, 1.0f), {0.5f, 0.25f}, "t = 1");
}

TEST(AnimationRead, ChannelsWithoutANodeAreSkipped) {
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  tinygltf::Model model = file.parse();
  // tinygltf 2.7 itself drops a channel without "node" as it parses; what another parser
  // keeps (no node, or KHR_animation_pointer's "pointer" path) is skipped here too.
  tinygltf::AnimationChannel noNode;
  noNode.sampler = 0;
  noNode.target_path = "translation";
  tinygltf::AnimationChannel pointer;
  pointer.sampler = 0;
  pointer.target_path = "pointer";
  model.animations[0].channels.insert(model.animations[0].channels.begin(), {noNode, pointer});
  const std::vector<Animation> animations = gltf::readAnimations(model);
  ASSERT_EQ(animations[0].channels.size(), 1u);
  EXPECT_EQ(animations[0].channels[0].node, 0u);
  EXPECT_EQ(animations[0].channels[0].property, AnimatedProperty::Translation);
}

// The glTF-Validator reports byteStride on animation buffer views
// (ANIMATION_SAMPLER_ACCESSOR_WITH_BYTESTRIDE), but the Khronos Fox sample has it: followed.
TEST(AnimationRead, ByteStrideIsFollowed) {
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 2, 3});
  file.json["bufferViews"][1]["byteStride"] = 12;
  const std::vector<Animation> animations = gltf::readAnimations(file.parse());
  ASSERT_EQ(animations.size(), 1u);
  EXPECT_EQ(animations[0].samplers[0].values, (std::vector<float>{0, 0, 0, 1, 2, 3}));
}

TEST(AnimationRead, NoAnimationsIsNoError) {
  TestFile file;
  file.json["nodes"] = nlohmann::json::array({nlohmann::json::object()});
  EXPECT_TRUE(gltf::readAnimations(file.parse()).empty());
}

// The malformed files the brief lists, then the other rules, each with its exact message.
TEST(AnimationErrors, DecreasingInput) {
  EXPECT_EQ(readError(translationFile({0.0f, 1.0f, 0.5f}, {0, 0, 0, 1, 1, 1, 2, 2, 2})),
            "animation 0 \"bad\" sampler 0: input accessor 0 key 2 is 0.5, not after key 1 (1); "
            "times must increase strictly");
  EXPECT_EQ(readError(translationFile({0.0f, 1.0f, 1.0f}, {0, 0, 0, 1, 1, 1, 2, 2, 2})),
            "animation 0 \"bad\" sampler 0: input accessor 0 key 2 is 1, not after key 1 (1); "
            "times must increase strictly");
}

TEST(AnimationErrors, NaNKeyframe) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(readError(translationFile({0.0f, 1.0f}, {0, 0, 0, 1, nan, 1})),
            "animation 0 \"bad\" sampler 0: output accessor 1 key 1 component 1 is nan");
  EXPECT_EQ(readError(translationFile({0.0f, nan}, {0, 0, 0, 1, 1, 1})),
            "animation 0 \"bad\" sampler 0: input accessor 0 key 1 is nan");
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(
      readError(translationFile(
          {0.0f, 1.0f}, {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, -inf}, "CUBICSPLINE")),
      "animation 0 \"bad\" sampler 0: output accessor 1 key 1 out-tangent component 2 is "
      "-inf");
}

TEST(AnimationErrors, OutputCountMismatch) {
  EXPECT_EQ(readError(translationFile({0.0f, 1.0f, 2.0f}, {0, 0, 0, 1, 1, 1})),
            "animation 0 \"bad\" sampler 0: output accessor 1 has 2 elements; 3 LINEAR keys of "
            "translation need 3");
  EXPECT_EQ(readError(translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "CUBICSPLINE")),
            "animation 0 \"bad\" sampler 0: output accessor 1 has 2 elements; 2 CUBICSPLINE keys "
            "of translation need 6");
}

TEST(AnimationErrors, SamplerOutOfRange) {
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  file.json["animations"][0]["channels"][0]["sampler"] = 1;
  EXPECT_EQ(readError(file),
            "animation 0 \"bad\" channel 0 uses sampler 1, which does not exist (1 samplers)");
}

TEST(AnimationErrors, NodeOutOfRange) {
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  file.json["animations"][0]["channels"][0]["target"]["node"] = 5;
  EXPECT_EQ(readError(file),
            "animation 0 \"bad\" channel 0 targets node 5, which does not exist (1 nodes)");
}

TEST(AnimationErrors, WeightsOnAMeshWithoutTargets) {
  TestFile file;
  const int position = file.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  file.json["meshes"] = nlohmann::json::array({triangleMesh(position, 0)});
  file.json["nodes"] = {{{"mesh", 0}}, nlohmann::json::object()};
  const int input = file.times({0.0f, 1.0f});
  const int output = file.floats({0, 1}, "SCALAR", 1);
  file.json["animations"] = {
      {{"samplers", {samplerJson(input, output)}}, {"channels", {channel(0, 0, "weights")}}}};
  EXPECT_EQ(readError(file),
            "animation 0 channel 0 targets the weights of node 0, whose mesh 0 has no morph "
            "targets");
  file.json["animations"][0]["channels"][0]["target"]["node"] = 1;
  EXPECT_EQ(readError(file),
            "animation 0 channel 0 targets the weights of node 1, which has no mesh");
}

TEST(AnimationErrors, CubicSplineWithOneKey) {
  EXPECT_EQ(readError(translationFile({0.5f}, {0, 0, 0, 1, 1, 1, 0, 0, 0}, "CUBICSPLINE")),
            "animation 0 \"bad\" sampler 0: CUBICSPLINE needs at least 2 keys; input accessor 0 "
            "has 1");
}

TEST(AnimationErrors, DuplicateChannelTarget) {
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  file.json["animations"][0]["channels"].push_back(channel(0, 0, "scale"));
  file.json["animations"][0]["channels"].push_back(channel(0, 0, "translation"));
  EXPECT_EQ(readError(file),
            "animation 0 \"bad\" channel 2 targets the translation of node 0, as channel 0 does "
            "already");
}

TEST(AnimationErrors, NegativeTime) {
  EXPECT_EQ(readError(translationFile({-0.5f, 1.0f}, {0, 0, 0, 1, 1, 1})),
            "animation 0 \"bad\" sampler 0: input accessor 0 key 0 is -0.5, before time 0");
}

TEST(AnimationErrors, UnknownInterpolationAndPath) {
  EXPECT_EQ(readError(translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "SMOOTH")),
            "animation 0 \"bad\" sampler 0 has the unknown interpolation \"SMOOTH\" (not STEP, "
            "LINEAR or CUBICSPLINE)");
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  file.json["animations"][0]["channels"][0]["target"]["path"] = "color";
  EXPECT_EQ(readError(file),
            "animation 0 \"bad\" channel 0 targets the unknown path \"color\" (not translation, "
            "rotation, scale or weights)");
}

TEST(AnimationErrors, AccessorFormats) {
  // Input not SCALAR float: a VEC2.
  TestFile vecInput;
  vecInput.json["nodes"] = nlohmann::json::array({nlohmann::json::object()});
  const int input = vecInput.floats({0, 0, 1, 1}, "VEC2", 2);
  vecInput.json["accessors"][input]["min"] = {0, 0};
  vecInput.json["accessors"][input]["max"] = {1, 1};
  const int output = vecInput.floats({0, 0, 0, 1, 1, 1}, "VEC3", 3);
  vecInput.json["animations"] = {
      {{"samplers", {samplerJson(input, output)}}, {"channels", {channel(0, 0, "translation")}}}};
  EXPECT_EQ(readError(vecInput),
            "animation 0 sampler 0: accessor 0 (input) is VEC2 of FLOAT; input must be SCALAR of "
            "FLOAT");
  // Rotation output as VEC3.
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  file.json["animations"][0]["channels"][0]["target"]["path"] = "rotation";
  EXPECT_EQ(readError(file),
            "animation 0 \"bad\" sampler 0: accessor 1 (rotation output) is VEC3 of FLOAT; "
            "rotation output must be VEC4 of FLOAT, normalized BYTE, normalized UNSIGNED_BYTE, "
            "normalized SHORT, normalized UNSIGNED_SHORT");
  // Input without min and max.
  TestFile bare = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  bare.json["accessors"][0].erase("min");
  EXPECT_EQ(readError(bare),
            "animation 0 \"bad\" sampler 0: input accessor 0 has no min and max, which animation "
            "inputs must declare");
  // Output accessor index out of range.
  TestFile missing = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  missing.json["animations"][0]["samplers"][0]["output"] = 9;
  EXPECT_EQ(readError(missing),
            "animation 0 \"bad\" sampler 0: translation output uses accessor 9, which does not "
            "exist (2 accessors)");
}

TEST(AnimationErrors, ZeroQuaternion) {
  TestFile file;
  file.json["nodes"] = nlohmann::json::array({nlohmann::json::object()});
  const int input = file.times({0.0f, 1.0f});
  const int output = file.floats({0, 0, 0, 1, 0, 0, 0, 0}, "VEC4", 4);
  file.json["animations"] = {{{"name", "spin"},
                              {"samplers", {samplerJson(input, output)}},
                              {"channels", {channel(0, 0, "rotation")}}}};
  EXPECT_EQ(readError(file),
            "animation 0 \"spin\" sampler 0: output accessor 1 key 1 is the zero quaternion, "
            "which is no rotation");
}

TEST(AnimationErrors, TrsOfANodeWithAMatrix) {
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  file.json["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  EXPECT_EQ(readError(file),
            "animation 0 \"bad\" channel 0 targets the translation of node 0, which has a matrix; "
            "only nodes with TRS properties may be animated");
}

TEST(AnimationErrors, OneSamplerForRotationAndTranslation) {
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  file.json["nodes"].push_back(nlohmann::json::object());
  file.json["animations"][0]["channels"].push_back(channel(0, 1, "rotation"));
  EXPECT_EQ(readError(file),
            "animation 0 \"bad\" channel 1 uses sampler 0 for the rotation of node 1 (4 floats a "
            "key), but channel 0 uses it for translation (3 floats a key)");
}

TEST(AnimationErrors, LaterAnimationsAreNamedByIndex) {
  TestFile file = translationFile({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
  nlohmann::json second = file.json["animations"][0];
  second.erase("name");
  second["channels"][0]["target"]["node"] = 3;
  file.json["animations"].push_back(second);
  EXPECT_EQ(readError(file),
            "animation 1 channel 0 targets node 3, which does not exist (1 nodes)");
}

}  // namespace
}  // namespace celvk

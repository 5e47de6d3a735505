// loadGltf on the small hand-written files of tests/data/gltf: containers, node transforms,
// attributes and their encodings, topology conversion, the material mapping, textures, and
// one-line errors that start with the file's path for each kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::errorOf;
using test_support::expectDrawable;
using test_support::readText;
using test_support::ScratchDir;
using test_support::testDataDir;

std::filesystem::path gltfFile(const std::string& name) {
  return testDataDir() / "gltf" / name;
}

LoadedModel load(const std::string& name) {
  return loadGltf(gltfFile(name));
}

// The error for `name`, checked to be one line that starts with the file's path.
std::string errorFor(const std::string& name) {
  const std::string path = gltfFile(name).string();
  const std::string message = errorOf([&] { loadGltf(path); });
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

std::size_t countContaining(const std::vector<std::string>& lines, const std::string& text) {
  std::size_t n = 0;
  for (const std::string& line : lines) n += line.find(text) != std::string::npos;
  return n;
}

void expectVec3(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

void appendU32(std::string& out, std::uint32_t value) {
  char bytes[4];
  std::memcpy(bytes, &value, 4);
  out.append(bytes, 4);
}

// triangle_external.gltf's JSON and .bin packed into a GLB (the buffer loses its uri);
// `edit` changes the JSON text first.
std::string triangleGlb(const std::function<void(std::string&)>& edit = {}) {
  std::string json = readText(gltfFile("triangle_external.gltf"));
  const std::string uri = R"(,"uri":"triangle_external.bin")";
  json.erase(json.find(uri), uri.size());
  if (edit) edit(json);
  while (json.size() % 4) json += ' ';
  std::string bin = readText(gltfFile("triangle_external.bin"));
  while (bin.size() % 4) bin += '\0';
  std::string glb = "glTF";
  appendU32(glb, 2);
  appendU32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  appendU32(glb, static_cast<std::uint32_t>(json.size()));
  appendU32(glb, 0x4E4F534Au);  // "JSON"
  glb += json;
  appendU32(glb, static_cast<std::uint32_t>(bin.size()));
  appendU32(glb, 0x004E4942u);  // "BIN\0"
  return glb + bin;
}

void replaceIn(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// A buffer whose byteLength is short of the BIN chunk that holds its views' bytes (avatars
// in circulation do this; three.js reads the chunk): it loads, with one warning naming the
// view and the byte counts. Past the chunk it stays an error.
TEST(GltfLoader, GlbViewsPastTheByteLengthButInsideTheChunkLoad) {
  const Mesh whole = loadGltf(gltfFile("triangle_external.gltf")).meshes.at(0);
  ScratchDir dir;
  const std::filesystem::path shortBuffer =
      dir.write("short.glb", triangleGlb([](std::string& json) {
                  replaceIn(json, R"("byteLength":80)", R"("byteLength":72)");
                }));
  const LoadedModel model = loadGltf(shortBuffer);
  ASSERT_EQ(model.meshes.size(), 1u);
  EXPECT_EQ(model.meshes[0].indices, whole.indices);
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_EQ(model.warnings[0],
            shortBuffer.string() +
                ": bufferView 2 (bytes 72..78) runs past buffer 0's byteLength of 72 but lies "
                "inside the 80-byte GLB BIN chunk: read from the chunk");

  const std::filesystem::path pastChunk = dir.write(
      "past.glb", triangleGlb([](std::string& json) {
        replaceIn(json, R"("byteLength":80)", R"("byteLength":72)");
        replaceIn(json, R"("byteOffset":72,"byteLength":6)", R"("byteOffset":76,"byteLength":6)");
      }));
  const std::string error = errorOf([&] { loadGltf(pastChunk); });
  EXPECT_EQ(error.rfind(pastChunk.string() + ": ", 0), 0u) << error;
  EXPECT_NE(error.find("buffer view 2 (6 bytes at offset 76) lies outside buffer 0"),
            std::string::npos)
      << error;
}

TEST(GltfLoader, EmbeddedTriangle) {
  const LoadedModel model = load("triangle_embedded.gltf");
  expectDrawable(model);
  EXPECT_EQ(model.name, "triangle_embedded");
  ASSERT_EQ(model.meshes.size(), 1u);
  const Mesh& mesh = model.meshes[0];
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  expectVec3(mesh.vertices[1].position, {1, 0, 0});
  expectVec3(mesh.vertices[2].position, {0, 1, 0});
  expectVec3(mesh.vertices[0].normal, {0, 0, 1});
  EXPECT_EQ(mesh.vertices[0].color, kWhite);
  ASSERT_EQ(model.objects.size(), 1u);
  EXPECT_EQ(model.objects[0].transform, glm::mat4(1.0f));
  EXPECT_TRUE(model.warnings.empty());
}

TEST(GltfLoader, ExternalBufferAndGlbGiveTheEmbeddedMesh) {
  const Mesh embedded = load("triangle_embedded.gltf").meshes.at(0);
  ScratchDir dir;
  const std::filesystem::path glb = dir.write("triangle.glb", triangleGlb());
  for (const std::filesystem::path& file : {gltfFile("triangle_external.gltf"), glb}) {
    const LoadedModel model = loadGltf(file);
    ASSERT_EQ(model.meshes.size(), 1u) << file;
    const Mesh& mesh = model.meshes[0];
    EXPECT_EQ(mesh.indices, embedded.indices) << file;
    ASSERT_EQ(mesh.vertices.size(), embedded.vertices.size()) << file;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      EXPECT_EQ(mesh.vertices[i].position, embedded.vertices[i].position) << file;
      EXPECT_EQ(mesh.vertices[i].normal, embedded.vertices[i].normal) << file;
    }
  }
}

TEST(GltfLoader, TrsAndMatrixNodesCompose) {
  // parent: T(1,2,3) * Rz(90) * S(2); child: matrix T(0,0,5).
  // (1,0,0) -> child (1,0,5) -> scale (2,0,10) -> rotate (0,2,10) -> translate (1,4,13).
  const LoadedModel model = load("nodes.gltf");
  ASSERT_EQ(model.objects.size(), 2u);
  const glm::vec4 moved = model.objects[0].transform * glm::vec4(1, 0, 0, 1);
  expectVec3(glm::vec3(moved), {1, 4, 13}, 1e-4f);
  EXPECT_NEAR(moved.w, 1.0f, 1e-6f);
}

TEST(GltfLoader, MeshSharedByTwoNodesIsOneMeshAndMirrorStaysInTheTransform) {
  const LoadedModel model = load("nodes.gltf");
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.objects.size(), 2u);
  EXPECT_EQ(model.objects[0].mesh, 0u);
  EXPECT_EQ(model.objects[1].mesh, 0u);
  EXPECT_GT(glm::determinant(model.objects[0].transform), 0.0f);
  EXPECT_LT(glm::determinant(model.objects[1].transform), 0.0f);              // scale (-1, 1, 1)
  EXPECT_EQ(model.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));  // not flipped
}

TEST(GltfLoader, MissingNormalsAreGeneratedWithOneWarning) {
  const LoadedModel model = load("no_normals_no_indices.gltf");
  expectDrawable(model);
  for (const Vertex& vertex : model.meshes.at(0).vertices) expectVec3(vertex.normal, {0, 0, 1});
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_EQ(model.warnings[0].rfind(gltfFile("no_normals_no_indices.gltf").string() + ": ", 0), 0u);
  EXPECT_NE(model.warnings[0].find("NORMAL"), std::string::npos) << model.warnings[0];
}

TEST(GltfLoader, MissingIndicesAreGenerated) {
  const LoadedModel model = load("no_normals_no_indices.gltf");
  EXPECT_EQ(model.meshes.at(0).indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(GltfLoader, NormalizedColorsAndTexcoords) {
  const LoadedModel model = load("colors_texcoords.gltf");
  const std::vector<Vertex>& vertices = model.meshes.at(0).vertices;
  ASSERT_EQ(vertices.size(), 3u);
  // RGBA8, red in the low byte: (255,0,0,255), (0,255,0,128), (0,0,255,0) in the file; the
  // default material is OPAQUE, which ignores COLOR_0's alpha.
  EXPECT_EQ(vertices[0].color, 0xFF0000FFu);
  EXPECT_EQ(vertices[1].color, 0xFF00FF00u);
  EXPECT_EQ(vertices[2].color, 0xFFFF0000u);
  EXPECT_EQ(vertices[1].texcoord, glm::vec2(1.0f, 0.0f));
  EXPECT_FLOAT_EQ(vertices[2].texcoord.y, 32768.0f / 65535.0f);
}

// colors_texcoords.gltf with a material whose base colour texture (a 1x1 PNG) carries
// `transform` as its KHR_texture_transform, and `required` listed in extensionsRequired.
// colors_texcoords.gltf drawn with `material` (JSON), whose base colour texture 0 is a 1x1
// PNG of (255, 128, 64, 64); `required` listed in extensionsRequired.
std::string withMaterial(const std::string& material, const std::string& required = "") {
  std::string json = readText(gltfFile("colors_texcoords.gltf"));
  const std::string attributes = R"("TEXCOORD_0":3}})";
  json.replace(json.find(attributes), attributes.size(), R"("TEXCOORD_0":3},"material":0})");
  const std::string extras = R"("materials": [)" + material + R"(],
  "textures": [{"source":0}],
  "images": [{"uri":"data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR4nGP43+DgAAAGQQIALLPF7QAAAABJRU5ErkJggg=="}],
  "extensionsUsed": ["KHR_texture_transform"],
  )" + (required.empty() ? std::string() : R"("extensionsRequired": [")" + required + R"("],)") +
                             "\n  ";
  json.insert(json.find(R"("accessors")"), extras);
  return json;
}

// The same with `transform` as the base colour texture's KHR_texture_transform.
std::string withTextureTransform(const std::string& transform, const std::string& required = "") {
  return withMaterial(R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"extensions":)"
                      R"({"KHR_texture_transform":)" +
                          transform + "}}}}",
                      required);
}

// OPAQUE (the default) ignores every alpha: the factor's, the texture's and COLOR_0's; BLEND
// and MASK keep them (the texture is then a copy of its own).
TEST(GltfLoader, OpaqueMaterialsIgnoreAlphaAndBlendKeepsIt) {
  ScratchDir scratch;
  for (const char* mode :
       {"", R"("alphaMode":"OPAQUE",)", R"("alphaMode":"BLEND",)", R"("alphaMode":"MASK",)"}) {
    SCOPED_TRACE(mode);
    const bool opaque = std::string(mode).find("BLEND") == std::string::npos &&
                        std::string(mode).find("MASK") == std::string::npos;
    const std::filesystem::path file = scratch.write(
        "alpha.gltf", withMaterial(std::string("{") + mode +
                                   R"("pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0.5],)"
                                   R"("baseColorTexture":{"index":0}}})"));
    const LoadedModel model = loadGltf(file);
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_FLOAT_EQ(model.materials[0].alpha, opaque ? 1.0f : 0.5f);
    ASSERT_EQ(model.textures.size(), 1u);
    EXPECT_EQ(model.textures[0].image.pixels,
              (std::vector<std::uint8_t>{255, 128, 64, std::uint8_t(opaque ? 255 : 64)}));
    EXPECT_EQ(model.meshes.at(0).vertices[1].color >> 24, opaque ? 255u : 128u);
  }
}

// The specification's T * R * S, kept with the material for the GPU to apply: scale (2, 3), a
// quarter turn (u' = v, v' = -u) and offset (0.5, 0.25); the vertices keep the file's
// coordinates, and a file that requires the extension loads.
TEST(GltfLoader, TextureTransformIsTheSpecificationsMatrix) {
  ScratchDir scratch;
  const std::filesystem::path file = scratch.write(
      "transformed.gltf",
      withTextureTransform(R"({"offset":[0.5,0.25],"rotation":1.5707963267948966,"scale":[2,3]})",
                           "KHR_texture_transform"));
  const LoadedModel model = loadGltf(file);
  EXPECT_EQ(countContaining(model.warnings, "KHR_texture_transform"), 0u);
  const std::vector<Vertex>& vertices = model.meshes.at(0).vertices;
  ASSERT_EQ(vertices.size(), 3u);
  EXPECT_EQ(vertices[1].texcoord, glm::vec2(1.0f, 0.0f));
  const TextureBinding& binding = model.materials.at(0).texture(MaterialTexture::BaseColor);
  EXPECT_EQ(binding.texcoord, 0u);
  const auto moved = [&](glm::vec2 uv) { return glm::vec2(binding.transform * glm::vec3(uv, 1)); };
  // (0, 0), (1, 0) and (0, 32768 / 65535) in the file.
  EXPECT_NEAR(moved({0, 0}).x, 0.5f, 1e-6f);
  EXPECT_NEAR(moved({0, 0}).y, 0.25f, 1e-6f);
  EXPECT_NEAR(moved({1, 0}).x, 0.5f, 1e-6f);
  EXPECT_NEAR(moved({1, 0}).y, 0.25f - 2.0f, 1e-6f);
  const float v = 32768.0f / 65535.0f;
  EXPECT_NEAR(moved({0, v}).x, 0.5f + 3.0f * v, 1e-5f);
  EXPECT_NEAR(moved({0, v}).y, 0.25f, 1e-6f);
}

TEST(GltfLoader, MalformedTextureTransformsAreOneLineNamingTheMaterial) {
  ScratchDir scratch;
  struct Case {
    const char* transform;
    const char* error;
  };
  for (const Case& c : {
           Case{R"({"offset":"x"})", "KHR_texture_transform.offset: expected an array of 2"},
           Case{R"({"scale":[1,"y"]})", "KHR_texture_transform.scale: expected an array of 2"},
           Case{R"({"rotation":[1]})", "KHR_texture_transform.rotation: expected a finite number"},
           Case{R"({"texCoord":-1})", "KHR_texture_transform.texCoord: expected a non-negative"},
       }) {
    SCOPED_TRACE(c.transform);
    const std::filesystem::path file = scratch.write("bad.gltf", withTextureTransform(c.transform));
    const std::string message = errorOf([&] { loadGltf(file); });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("material 0 baseColorTexture"), std::string::npos) << message;
    EXPECT_NE(message.find(c.error), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

// Every texture a material names goes to its slot with its own transform and coordinate
// set: emission and MToon's six (colour ones sRGB, data ones linear: two copies of the one
// image), TEXCOORD_1 read into the vertex's second set for the texture that names it, and
// the MToon texture scale and animation speeds read.
TEST(GltfLoader, EveryMaterialTextureIsReadIntoItsSlot) {
  ScratchDir scratch;
  std::string json = withMaterial(R"({"emissiveFactor":[1,1,1],
      "emissiveTexture":{"index":0,"texCoord":1},
      "pbrMetallicRoughness":{"baseColorTexture":{"index":0}},
      "extensions":{"VRMC_materials_mtoon":{"specVersion":"1.0",
        "shadeMultiplyTexture":{"index":0},
        "shadingShiftTexture":{"index":0,"scale":0.5},
        "matcapTexture":{"index":0}, "rimMultiplyTexture":{"index":0},
        "outlineWidthMultiplyTexture":{"index":0},
        "uvAnimationMaskTexture":{"index":0,
          "extensions":{"KHR_texture_transform":{"offset":[0.25,0]}}},
        "uvAnimationScrollXSpeedFactor":0.5, "uvAnimationRotationSpeedFactor":-2}}})");
  const std::string attributes = R"("TEXCOORD_0":3})";
  json.replace(json.find(attributes), attributes.size(), R"("TEXCOORD_0":3,"TEXCOORD_1":3})");
  const LoadedModel model = loadGltf(scratch.write("textures.gltf", json));
  ASSERT_EQ(model.materials.size(), 1u);
  const Material& material = model.materials[0];
  ASSERT_EQ(model.textures.size(), 2u);
  EXPECT_TRUE(model.textures[0].srgb);
  EXPECT_FALSE(model.textures[1].srgb);
  const std::pair<MaterialTexture, int> expected[] = {{MaterialTexture::BaseColor, 0},
                                                      {MaterialTexture::Emissive, 0},
                                                      {MaterialTexture::ShadeMultiply, 0},
                                                      {MaterialTexture::ShadingShift, 1},
                                                      {MaterialTexture::Matcap, 0},
                                                      {MaterialTexture::RimMultiply, 0},
                                                      {MaterialTexture::OutlineWidthMultiply, 1},
                                                      {MaterialTexture::UvAnimationMask, 1}};
  for (const auto& [slot, texture] : expected) {
    SCOPED_TRACE(int(slot));
    EXPECT_EQ(material.texture(slot).texture, texture);
    EXPECT_EQ(material.texture(slot).texcoord, slot == MaterialTexture::Emissive ? 1u : 0u);
  }
  EXPECT_EQ(material.texture(MaterialTexture::UvAnimationMask).transform[2],
            glm::vec3(0.25f, 0.0f, 1.0f));
  EXPECT_EQ(material.texture(MaterialTexture::Matcap).transform, glm::mat3(1.0f));
  ASSERT_TRUE(material.mtoon);
  EXPECT_FLOAT_EQ(material.mtoon->shadingShiftTextureScale, 0.5f);
  EXPECT_EQ(material.mtoon->uvScrollSpeed, glm::vec2(0.5f, 0.0f));
  EXPECT_FLOAT_EQ(material.mtoon->uvRotationSpeed, -2.0f);
  EXPECT_EQ(model.meshes.at(0).vertices[1].texcoord1, glm::vec2(1.0f, 0.0f));
  EXPECT_EQ(countContaining(model.warnings, "not implemented"), 0u);
}

// A third coordinate set has no place in the vertex: one warning, drawn with the first.
TEST(GltfLoader, AThirdTextureCoordinateSetIsDrawnWithTheFirst) {
  ScratchDir scratch;
  const LoadedModel model = loadGltf(scratch.write("sets.gltf", withMaterial(R"({
      "pbrMetallicRoughness":{"baseColorTexture":{"index":0}},
      "emissiveTexture":{"index":0,"texCoord":1},
      "extensions":{"VRMC_materials_mtoon":{"specVersion":"1.0",
        "rimMultiplyTexture":{"index":0,"texCoord":2}}}})")));
  EXPECT_EQ(model.materials.at(0).texture(MaterialTexture::RimMultiply).texcoord, 0u);
  EXPECT_EQ(countContaining(model.warnings,
                            "material 0 VRMC_materials_mtoon.rimMultiplyTexture reads TEXCOORD_2"),
            1u);
}

TEST(GltfLoader, MalformedMToonTexturesAreOneLineNamingTheProperty) {
  ScratchDir scratch;
  for (const char* info :
       {R"("x")", R"({"index":"0"})", R"({"index":-1})", R"({"index":0,"texCoord":1.5})"}) {
    SCOPED_TRACE(info);
    const std::filesystem::path file = scratch.write(
        "bad.gltf", withMaterial(std::string(R"({"extensions":{"VRMC_materials_mtoon":{)"
                                             R"("specVersion":"1.0","matcapTexture":)") +
                                 info + "}}}"));
    const std::string message = errorOf([&] { loadGltf(file); });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("material 0 VRMC_materials_mtoon.matcapTexture"), std::string::npos)
        << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(GltfLoader, SparseAccessorOverInterleavedView) {
  const LoadedModel model = load("sparse_interleaved.gltf");
  const std::vector<Vertex>& vertices = model.meshes.at(0).vertices;
  ASSERT_EQ(vertices.size(), 3u);
  expectVec3(vertices[0].position, {0, 0, 0});
  expectVec3(vertices[1].position, {1, 0, 0});  // from the strided base view
  expectVec3(vertices[2].position, {5, 5, 0});  // substituted by the sparse values
  for (const Vertex& vertex : vertices) expectVec3(vertex.normal, {0, 0, 1});
}

TEST(GltfLoader, StripAndFanBecomeListsFacingTheSameWay) {
  const LoadedModel model = load("strip_fan.gltf");
  ASSERT_EQ(model.meshes.size(), 2u);
  EXPECT_EQ(model.meshes[0].name, "strip");
  EXPECT_EQ(model.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  EXPECT_EQ(model.meshes[1].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  for (const Mesh& mesh : model.meshes) {
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
      const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position;
      const glm::vec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
      const glm::vec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
      EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f) << mesh.name << " triangle " << t;
    }
  }
}

TEST(GltfLoader, LinesAndPointsAreSkippedWithOneWarning) {
  const LoadedModel model = load("lines_points.gltf");
  ASSERT_EQ(model.meshes.size(), 1u);
  EXPECT_EQ(model.objects.size(), 1u);
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_EQ(countContaining(model.warnings, "skipped 2 point and line primitives"), 1u)
      << model.warnings[0];
}

TEST(GltfLoader, MaterialMappingRoughDielectric) {
  // metallic 0, roughness 1, base (0.5, 0.25, 1, 0.5): no highlight, exponent at its floor.
  const LoadedModel model = load("materials.gltf");
  ASSERT_EQ(model.materials.size(), 4u);
  const Material& rough = model.materials[0];
  EXPECT_EQ(rough.name, "rough");
  expectVec3(rough.diffuse, {0.5f, 0.25f, 1.0f});
  EXPECT_FLOAT_EQ(rough.alpha, 1.0f) << "OPAQUE (the default alphaMode) ignores the factor's 0.5";
  expectVec3(rough.ambient, {0.1f, 0.05f, 0.2f});  // 0.2 * diffuse
  expectVec3(rough.specular, {0, 0, 0});           // * (1 - roughness)
  EXPECT_FLOAT_EQ(rough.shininess, 1.0f);          // 2 / 1 - 2 = 0, clamped to 1
  EXPECT_TRUE(rough.doubleSided);
}

TEST(GltfLoader, MaterialMappingSmoothMetal) {
  // metallic 1, roughness 0, base (0.8, 0.6, 0.4): specular = base, exponent at its cap.
  const LoadedModel model = load("materials.gltf");
  const Material& mirror = model.materials.at(1);
  expectVec3(mirror.diffuse, {0.8f, 0.6f, 0.4f});
  expectVec3(mirror.specular, {0.8f, 0.6f, 0.4f});
  EXPECT_FLOAT_EQ(mirror.shininess, 256.0f);  // 2 / 0.05^4 - 2, clamped to 256
  EXPECT_FALSE(mirror.doubleSided);
}

TEST(GltfLoader, MaterialMappingSpecularExtension) {
  // metallic 0, roughness 0.5, specularFactor 0.5, specularColorFactor (1, 0.5, 0.25):
  // specular = 0.5 * 0.04 * (1, 0.5, 0.25) * (1 - 0.5); shininess = 2 / 0.5^4 - 2 = 30.
  const LoadedModel model = load("materials.gltf");
  const Material& specular = model.materials.at(2);
  expectVec3(specular.specular, {0.01f, 0.005f, 0.0025f}, 1e-6f);
  EXPECT_FLOAT_EQ(specular.shininess, 30.0f);
}

TEST(GltfLoader, PrimitiveWithoutMaterialGetsTheDefaultOnce) {
  const LoadedModel model = load("materials.gltf");
  ASSERT_EQ(model.meshes.size(), 4u);
  ASSERT_EQ(model.materials.size(), 4u);
  EXPECT_EQ(model.materials[3].name, defaultMaterial().name);
  expectVec3(model.materials[3].diffuse, defaultMaterial().diffuse);
  for (std::uint32_t i = 0; i < 4; ++i)
    for (const Vertex& vertex : model.meshes[i].vertices) EXPECT_EQ(vertex.material, i);

  const LoadedModel plain = load("triangle_embedded.gltf");
  ASSERT_EQ(plain.materials.size(), 1u);
  EXPECT_EQ(plain.materials[0].name, defaultMaterial().name);
}

TEST(GltfLoader, TextureIsDecodedOnceWithItsSampler) {
  const LoadedModel model = load("materials.gltf");
  // Three materials, two glTF textures with the same image and sampler: one Texture.
  ASSERT_EQ(model.textures.size(), 1u);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(model.materials[i].texture(MaterialTexture::BaseColor).texture, 0) << i;
  EXPECT_EQ(model.materials[3].texture(MaterialTexture::BaseColor).texture, -1);
  const Texture& texture = model.textures[0];
  EXPECT_EQ(texture.magFilter, TextureFilter::Nearest);
  EXPECT_EQ(texture.minFilter, TextureFilter::Linear);
  EXPECT_EQ(texture.wrapU, TextureWrap::ClampToEdge);
  EXPECT_EQ(texture.wrapV, TextureWrap::MirroredRepeat);
  ASSERT_EQ(texture.image.width, 2u);
  ASSERT_EQ(texture.image.height, 1u);
  EXPECT_EQ(std::vector<std::uint8_t>(texture.image.pixels.begin(), texture.image.pixels.end()),
            (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
}

TEST(GltfLoader, SixteenBitGreyAlphaTextureBecomesRgba8) {
  const LoadedModel model = load("texture_16bit.gltf");
  ASSERT_EQ(model.textures.size(), 1u);
  EXPECT_EQ(model.textures[0].image.pixels, (std::vector<std::uint8_t>{128, 128, 128, 255}));
}

TEST(GltfLoader, TextureWiderThan16384IsRefused) {
  const std::string message = errorFor("texture_too_large.gltf");
  EXPECT_NE(message.find("16385x1"), std::string::npos) << message;
}

TEST(GltfLoader, RequiredUnsupportedExtensionIsNamed) {
  EXPECT_EQ(errorFor("draco_required.gltf"),
            gltfFile("draco_required.gltf").string() +
                ": requires unsupported extension KHR_draco_mesh_compression");
}

TEST(GltfLoader, IndexOutOfRangeIsAnError) {
  const std::string message = errorFor("index_out_of_range.gltf");
  EXPECT_NE(message.find("index 7 is out of range"), std::string::npos) << message;
}

TEST(GltfLoader, NanPositionIsAnError) {
  const std::string message = errorFor("nan_position.gltf");
  EXPECT_NE(message.find("vertex 1 has a NaN or infinite position"), std::string::npos) << message;
}

TEST(GltfLoader, AccessorBeyondItsBufferViewIsAnError) {
  const std::string message = errorFor("accessor_beyond_buffer.gltf");
  EXPECT_NE(message.find("run past the end of buffer view 0"), std::string::npos) << message;
}

TEST(GltfLoader, BufferViewBeyondItsBufferIsAnError) {
  const std::string message = errorFor("view_beyond_buffer.gltf");
  EXPECT_NE(message.find("lies outside buffer 0"), std::string::npos) << message;
}

TEST(GltfLoader, NodeCycleIsAnError) {
  const std::string message = errorFor("node_cycle.gltf");
  EXPECT_NE(message.find("node 0 is its own ancestor"), std::string::npos) << message;
}

// materials.gltf with one reference broken at a time.
TEST(GltfLoader, IndicesOutOfRangeAreErrors) {
  const std::string text = readText(gltfFile("materials.gltf"));
  struct Case {
    const char* from;
    const char* to;
    const char* expected;
  };
  for (const Case& c : {Case{R"("nodes": [{"mesh":0}])", R"("nodes": [{"mesh":4}])",
                             "node 0 uses mesh 4, which does not exist"},
                        Case{R"("scenes": [{"nodes":[0]}])", R"("scenes": [{"nodes":[3]}])",
                             "scene 0 lists node 3, which does not exist"},
                        Case{R"("material":2)", R"("material":7)", "material 7 does not exist"},
                        Case{R"("baseColorTexture":{"index":1})",
                             R"("baseColorTexture":{"index":6})", "texture 6 does not exist"},
                        Case{R"({"source":0,"sampler":0}])", R"({"source":2,"sampler":0}])",
                             "texture 1 uses image 2, which does not exist"},
                        Case{R"([{"source":0,"sampler":0},)", R"([{"source":0,"sampler":3},)",
                             "texture 0 uses sampler 3, which does not exist"}}) {
    std::string broken = text;
    const std::size_t at = broken.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    broken.replace(at, std::strlen(c.from), c.to);
    ScratchDir dir;
    const std::filesystem::path file = dir.write("broken.gltf", broken);
    const std::string message = errorOf([&] { loadGltf(file); });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

TEST(GltfLoader, MoreThanMaxMaterialsIsAnError) {
  // triangle_embedded.gltf with MAX_MATERIALS + 1 primitives, each with its own material.
  std::string text = readText(gltfFile("triangle_embedded.gltf"));
  const std::string primitive = R"({"attributes":{"POSITION":0,"NORMAL":1},"indices":2})";
  std::string primitives, materials;
  for (int i = 0; i <= MAX_MATERIALS; ++i) {
    std::string withMaterial = primitive;
    withMaterial.insert(withMaterial.size() - 1, ",\"material\":" + std::to_string(i));
    primitives += (i ? "," : "") + withMaterial;
    materials += std::string(i ? "," : "") + "{}";
  }
  text.replace(text.find(primitive), primitive.size(), primitives);
  text.insert(text.find("\"meshes\""), "\"materials\": [" + materials + "],\n  ");
  ScratchDir dir;
  const std::filesystem::path file = dir.write("many.gltf", text);
  const std::string message = errorOf([&] { loadGltf(file); });
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("more than the 256 materials"), std::string::npos) << message;
}

TEST(GltfLoader, NotGltfAndMissingFilesAreOneLineErrors) {
  ScratchDir dir;
  for (const std::string& text : {std::string("not json\n{"), std::string("glTF\x02"),
                                  std::string("{\"asset\":{\"version\":\"2.0\"}}")}) {
    const std::filesystem::path file = dir.write("bad.gltf", text);
    const std::string message = errorOf([&] { loadGltf(file); });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  const std::filesystem::path absent = dir.path() / "absent.glb";
  EXPECT_EQ(errorOf([&] { loadGltf(absent); }), absent.string() + ": no such file");
}

}  // namespace
}  // namespace celvk

// loadGltf on the shared third-party assets: every malformed or borderline file of
// EdgeCases (glTF-Validator's cases, tinygltf's regressions, required extensions) either
// loads into something drawable or throws one line naming the file, quickly; and the real
// sample models load with the geometry their SOURCE.md notes describe. Skipped, saying so,
// when the assets folder is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::assetsDir;
using test_support::errorOf;
using test_support::expectDrawable;

#define REQUIRE_ASSETS(dir)                                                     \
  const std::optional<std::filesystem::path> dir = assetsDir();                 \
  if (!dir)                                                                     \
  GTEST_SKIP() << "assets folder not found (set CELVK_ASSETS_DIR or the CMake " \
                  "cache variable CELVK_ASSETS_DIR)"

std::vector<std::filesystem::path> gltfFilesUnder(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code ignored;
  if (!std::filesystem::is_directory(folder, ignored)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    const std::string extension = entry.path().extension().string();
    if (entry.is_regular_file() && (extension == ".gltf" || extension == ".glb"))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(GltfEdgeCases, EveryFileLoadsOrFailsWithOneLineNamingIt) {
  REQUIRE_ASSETS(assets);
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"validator", "tinygltf", "required-extensions"}) {
    const std::vector<std::filesystem::path> found = gltfFilesUnder(*assets / "EdgeCases" / folder);
    files.insert(files.end(), found.begin(), found.end());
  }
  if (files.empty()) GTEST_SKIP() << "no EdgeCases glTF files under " << *assets;

  std::size_t loaded = 0, refused = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const std::filesystem::path& file : files) {
    const auto fileStart = std::chrono::steady_clock::now();
    try {
      const LoadedModel model = loadGltf(file);
      ASSERT_FALSE(model.meshes.empty()) << file;
      ASSERT_FALSE(model.objects.empty()) << file;
      for (const Mesh& mesh : model.meshes) {
        for (const std::uint32_t index : mesh.indices)
          ASSERT_LT(index, mesh.vertices.size()) << file;
        for (const Vertex& vertex : mesh.vertices)
          ASSERT_TRUE(std::isfinite(vertex.position.x) && std::isfinite(vertex.position.y) &&
                      std::isfinite(vertex.position.z))
              << file;
      }
      for (const std::string& warning : model.warnings) {
        EXPECT_EQ(warning.rfind(file.string() + ": ", 0), 0u) << warning;
        EXPECT_EQ(warning.find('\n'), std::string::npos) << warning;
      }
      ++loaded;
    } catch (const Error& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_GT(message.size(), file.string().size() + 2) << message;
      ++refused;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - fileStart).count();
    EXPECT_LT(seconds, 2.0) << file;
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(total, 10.0);
  std::cout << files.size() << " EdgeCases files: " << loaded << " loaded, " << refused
            << " refused, " << total << " s\n";
}

// Draco is refused by name; KHR_materials_unlit, which UnlitTest requires, is drawn.
TEST(GltfEdgeCases, RequiredExtensionsAreNamed) {
  REQUIRE_ASSETS(assets);
  const std::filesystem::path draco = *assets / "EdgeCases/required-extensions/Box_Draco.glb";
  const std::filesystem::path unlit =
      *assets / "EdgeCases/required-extensions/UnlitTest/UnlitTest.gltf";
  EXPECT_EQ(errorOf([&] { loadGltf(draco); }),
            draco.string() + ": requires unsupported extension KHR_draco_mesh_compression");
  const LoadedModel model = loadGltf(unlit);
  ASSERT_FALSE(model.materials.empty());
  for (const Material& material : model.materials) EXPECT_TRUE(material.unlit) << material.name;
}

TEST(GltfAssets, SampleModelsLoadDrawable) {
  REQUIRE_ASSETS(assets);
  for (const char* name :
       {"Box/glTF/Box.gltf", "BoxVertexColors/glTF-Embedded/BoxVertexColors.gltf",
        "Duck/glTF-Binary/Duck.glb", "Fox/glTF/Fox.gltf", "CesiumMan/glTF-Embedded/CesiumMan.gltf",
        "RetroUFO/glb/retroufo.glb", "TextureSettingsTest/glTF/TextureSettingsTest.gltf",
        "MultipleMaterials/three_meshes_two_materials_one_no_material/"
        "three_meshes_two_materials_one_no_material.gltf",
        "Venus/venus.gltf", "Suzanne/gltf/suzanne.gltf", "Teapot/gltf/teapot.gltf"}) {
    const LoadedModel model = loadGltf(*assets / name);
    SCOPED_TRACE(name);
    expectDrawable(model);
  }
}

TEST(GltfAssets, BoxContainersGiveIdenticalMeshes) {
  REQUIRE_ASSETS(assets);
  const LoadedModel reference = loadGltf(*assets / "Box/glTF/Box.gltf");
  for (const char* name : {"Box/glTF-Binary/Box.glb", "Box/glTF-Embedded/Box.gltf"}) {
    const LoadedModel model = loadGltf(*assets / name);
    ASSERT_EQ(model.meshes.size(), reference.meshes.size()) << name;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
      EXPECT_EQ(model.meshes[m].indices, reference.meshes[m].indices) << name;
      ASSERT_EQ(model.meshes[m].vertices.size(), reference.meshes[m].vertices.size()) << name;
      for (std::size_t v = 0; v < model.meshes[m].vertices.size(); ++v) {
        EXPECT_EQ(model.meshes[m].vertices[v].position, reference.meshes[m].vertices[v].position);
        EXPECT_EQ(model.meshes[m].vertices[v].normal, reference.meshes[m].vertices[v].normal);
      }
    }
    // The draco copy of Box.gltf moves the box by a translation matrix; the other two
    // carry the sample's -90 degree rotation about X, which takes +Y to -Z.
    ASSERT_EQ(model.objects.size(), 1u) << name;
    const glm::vec4 up = model.objects[0].transform * glm::vec4(0, 1, 0, 0);
    EXPECT_EQ(up, glm::vec4(0, 0, -1, 0)) << name;
  }
  EXPECT_EQ(reference.meshes.at(0).triangleCount(), 12u);
}

TEST(GltfAssets, NodeTransformsMirrorAndSharedInstances) {
  REQUIRE_ASSETS(assets);
  const std::filesystem::path folder = *assets / "NodeTransforms";
  const LoadedModel plain = loadGltf(folder / "one_face_123/one_face_123.gltf");
  const LoadedModel mirror = loadGltf(folder / "one_face_123/one_face_123_mirror.gltf");
  ASSERT_EQ(mirror.objects.size(), 1u);
  EXPECT_LT(glm::determinant(mirror.objects[0].transform), 0.0f);
  EXPECT_EQ(mirror.meshes.at(0).indices, plain.meshes.at(0).indices);  // winding left alone

  // One cube mesh under four transforms, reached through one node with four parents.
  const LoadedModel cubes = loadGltf(folder / "CubeScaledInstances/cube_att.gltf");
  EXPECT_EQ(cubes.objects.size(), 4u);
  for (const SceneObject& object : cubes.objects) EXPECT_EQ(object.mesh, cubes.objects[0].mesh);

  const LoadedModel spheres =
      loadGltf(folder / "SpheresScaledInstances/spheres_scaled_instances.gltf");
  EXPECT_EQ(spheres.meshes.size(), 1u);
  EXPECT_EQ(spheres.objects.size(), 3u);
}

TEST(GltfAssets, SimpleSparseAccessorRaisesTheSubstitutedVertices) {
  REQUIRE_ASSETS(assets);
  const LoadedModel model =
      loadGltf(*assets / "SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf");
  ASSERT_EQ(model.meshes.size(), 1u);
  const Mesh& mesh = model.meshes[0];
  ASSERT_EQ(mesh.vertices.size(), 14u);
  // A 7 x 2 grid at y = 0 and y = 1; the sparse values move vertices 8, 10 and 12 up.
  EXPECT_EQ(mesh.vertices[7].position, glm::vec3(0, 1, 0));
  EXPECT_EQ(mesh.vertices[8].position, glm::vec3(1, 2, 0));
  EXPECT_EQ(mesh.vertices[9].position, glm::vec3(2, 1, 0));
  EXPECT_EQ(mesh.vertices[10].position, glm::vec3(3, 3, 0));
  EXPECT_EQ(mesh.vertices[12].position, glm::vec3(5, 4, 0));
  EXPECT_EQ(mesh.triangleCount(), 12u);
}

}  // namespace
}  // namespace celvk

// loadObj: triangulation, .mtl materials, the default material, generated normals, texture
// coordinates and vertex colours, and every malformed input refused with one line naming
// the file. ObjEdgeCases runs the shared third-party OBJ edge cases (skipped without them).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "engine/io/model_file.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::errorOf;
using test_support::expectDrawable;
using test_support::ScratchDir;
using test_support::testDataDir;

std::filesystem::path objFile(const std::string& name) {
  return testDataDir() / "obj" / name;
}

float triangleArea(const Mesh& mesh, std::size_t t, glm::vec3* normal = nullptr) {
  const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position;
  const glm::vec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
  const glm::vec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
  const glm::vec3 cross = glm::cross(b - a, c - a);
  if (normal) *normal = cross;
  return 0.5f * glm::length(cross);
}

// The message is one line and starts with the file's path.
void expectOneLineNamingFile(const std::string& message, const std::filesystem::path& file) {
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(ObjLoader, QuadIsTriangulatedIntoTwoTrianglesSharingFourVertices) {
  const LoadedModel model = loadObj(objFile("quad.obj"));
  expectDrawable(model);
  EXPECT_EQ(model.name, "quad");
  ASSERT_EQ(model.meshes.size(), 1u);
  const Mesh& mesh = model.meshes[0];
  EXPECT_EQ(mesh.triangleCount(), 2u);
  EXPECT_EQ(mesh.vertices.size(), 4u);  // corners de-duplicated
  EXPECT_NEAR(triangleArea(mesh, 0) + triangleArea(mesh, 1), 1.0f, 1e-6f);
  for (const Vertex& vertex : mesh.vertices) {
    EXPECT_EQ(vertex.normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(vertex.color, kWhite);  // no vertex colours in the file
  }
  EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
  ASSERT_EQ(model.objects.size(), 1u);
  EXPECT_EQ(model.objects[0].transform, glm::mat4(1.0f));
}

TEST(ObjLoader, NgonIsTriangulatedWithTheWindingOfItsNormal) {
  const LoadedModel model = loadObj(objFile("hexagon.obj"));
  expectDrawable(model);
  const Mesh& mesh = model.meshes[0];
  ASSERT_EQ(mesh.triangleCount(), 4u);
  float area = 0.0f;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    glm::vec3 normal;
    area += triangleArea(mesh, t, &normal);
    EXPECT_GT(normal.z, 0.0f) << "triangle " << t << " is wound against its +Z normal";
  }
  EXPECT_NEAR(area, 3.0f * std::sqrt(3.0f) / 2.0f, 1e-5f);
}

TEST(ObjLoader, MtlMaterialsMapOneToOneAndFacesWithoutOneGetTheDefault) {
  const LoadedModel model = loadObj(objFile("materials.obj"));
  expectDrawable(model);
  EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
  ASSERT_EQ(model.materials.size(), 3u);  // red, glass, then the default for the first face
  const Material& red = model.materials[0];
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.ambient, glm::vec3(0.1f, 0.02f, 0.03f));
  EXPECT_EQ(red.diffuse, glm::vec3(0.8f, 0.1f, 0.15f));
  EXPECT_EQ(red.specular, glm::vec3(0.9f, 0.8f, 0.7f));
  EXPECT_EQ(red.shininess, 64.0f);
  EXPECT_EQ(red.alpha, 1.0f);
  const Material& glass = model.materials[1];
  EXPECT_EQ(glass.name, "glass");
  EXPECT_EQ(glass.diffuse, glm::vec3(0.2f, 0.3f, 0.4f));
  EXPECT_EQ(glass.shininess, 1.0f);  // Ns 0 clamped to 1
  EXPECT_EQ(glass.alpha, 0.25f);     // d
  EXPECT_EQ(model.materials[2].diffuse, defaultMaterial().diffuse);

  // Triangle t of the file uses: default, red, glass.
  const Mesh& mesh = model.meshes[0];
  ASSERT_EQ(mesh.triangleCount(), 3u);
  const std::uint32_t expected[3] = {2, 0, 1};
  for (std::size_t t = 0; t < 3; ++t)
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_EQ(mesh.vertices[mesh.indices[3 * t + k]].material, expected[t]) << "triangle " << t;
  // A corner is shared only with the same material: no triangle shares one here.
  EXPECT_EQ(mesh.vertices.size(), 9u);
}

TEST(ObjLoader, MissingMtlGivesTheDefaultMaterialAndOneWarning) {
  const std::filesystem::path file = objFile("missing_mtl.obj");
  const LoadedModel model = loadObj(file);
  expectDrawable(model);
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_EQ(model.materials[0].diffuse, defaultMaterial().diffuse);
  ASSERT_EQ(model.warnings.size(), 1u);
  expectOneLineNamingFile(model.warnings[0], file);
  EXPECT_NE(model.warnings[0].find("nowhere.mtl"), std::string::npos) << model.warnings[0];
}

TEST(ObjLoader, MissingNormalsAreGeneratedPointingOutwardsWithOneWarning) {
  const std::filesystem::path file = objFile("no_normals.obj");
  const LoadedModel model = loadObj(file);
  expectDrawable(model);
  ASSERT_EQ(model.warnings.size(), 1u);
  expectOneLineNamingFile(model.warnings[0], file);
  EXPECT_NE(model.warnings[0].find("normals"), std::string::npos);
  const glm::vec3 centroid(0.25f);
  for (const Vertex& vertex : model.meshes[0].vertices)
    EXPECT_GT(glm::dot(vertex.normal, vertex.position - centroid), 0.0f);
}

TEST(ObjLoader, NormalsAreGeneratedOnlyWhereTheFileHasNone) {
  ScratchDir dir;
  const std::filesystem::path file = dir.write("partial.obj",
                                               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                               "vn 0.6 0 0.8\n"
                                               "f 1//1 2//1 3//1\nf 1 2 4\n");
  const LoadedModel model = loadObj(file);
  expectDrawable(model);
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_NE(model.warnings[0].find("3 of 6 vertices"), std::string::npos) << model.warnings[0];
  const Mesh& mesh = model.meshes[0];
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(mesh.vertices[mesh.indices[k]].normal, glm::vec3(0.6f, 0, 0.8f));
  // The second triangle (in the XZ plane, wound towards -Y) gets generated normals.
  EXPECT_NEAR(mesh.vertices[mesh.indices[5]].normal.y, -1.0f, 1e-5f);
}

TEST(ObjLoader, TexcoordVIsFlippedForVulkanImageRows) {
  ScratchDir dir;
  const LoadedModel model = loadObj(dir.write(
      "uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.75\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n"));
  const Mesh& mesh = model.meshes[0];
  EXPECT_EQ(mesh.vertices[mesh.indices[0]].texcoord, glm::vec2(0.25f, 0.25f));
  EXPECT_EQ(mesh.vertices[mesh.indices[1]].texcoord, glm::vec2(1.0f, 1.0f));
  EXPECT_EQ(mesh.vertices[mesh.indices[2]].texcoord, glm::vec2(0.0f, 0.0f));
}

TEST(ObjLoader, VertexColoursArePackedRedInTheLowByte) {
  ScratchDir dir;
  const LoadedModel model =
      loadObj(dir.write("colors.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 0.5\nf 1 2 3\n"));
  const Mesh& mesh = model.meshes[0];
  EXPECT_EQ(mesh.vertices[mesh.indices[0]].color, 0xFF0000FFu);
  EXPECT_EQ(mesh.vertices[mesh.indices[1]].color, 0xFF00FF00u);
  EXPECT_EQ(mesh.vertices[mesh.indices[2]].color, 0xFF800000u);
}

TEST(ObjLoader, DegenerateFacesAreRemovedWithACount) {
  ScratchDir dir;
  const std::filesystem::path file = dir.write(
      "degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 1 3\nf 1 2 4\n");
  const LoadedModel model = loadObj(file);
  expectDrawable(model);
  EXPECT_EQ(model.meshes[0].triangleCount(), 1u);
  EXPECT_EQ(model.meshes[0].vertices.size(), 3u);  // vertex 4 of the removed face is gone too
  bool counted = false;
  for (const std::string& warning : model.warnings)
    counted = counted || warning.find("removed 2 degenerate") != std::string::npos;
  EXPECT_TRUE(counted);
}

TEST(ObjLoader, LinesAndPointsAreSkippedWithAWarning) {
  ScratchDir dir;
  const LoadedModel model =
      loadObj(dir.write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\np 3\nf 1 2 3\n"));
  expectDrawable(model);
  bool warned = false;
  for (const std::string& warning : model.warnings)
    warned = warned || warning.find("1 line(s) (l) and 1 point(s) (p)") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(ObjLoader, RelativeIndicesCountBackFromTheLastVertex) {
  ScratchDir dir;
  const LoadedModel model =
      loadObj(dir.write("relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"));
  expectDrawable(model);
  EXPECT_EQ(model.meshes[0].vertices[model.meshes[0].indices[1]].position, glm::vec3(1, 0, 0));
}

TEST(ObjLoader, EveryMalformedFileIsOneLineNamingTheFile) {
  ScratchDir dir;
  struct Case {
    std::string name, text, problem;
  };
  const Case cases[] = {
      {"empty.obj", "", "no triangles to draw"},
      {"only_lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n", "no triangles to draw"},
      {"all_degenerate.obj", "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n", "no triangles to draw"},
      {"before_first.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -5 1 2\n", "before the first"},
      {"huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2147483647\n", "refers to vertex (v)"},
      {"normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", "normal (vn) 1"},
      {"texcoord.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/2 2/1 3/1\n", "coordinate (vt) 2"},
      {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4"},
      {"quad_bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 9\n", "does not define"},
      {"inf.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: '1e39'"},
      {"garbage.obj", "v 0 zero 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1: 'zero'"},
  };
  for (const Case& c : cases) {
    const std::filesystem::path file = dir.write(c.name, c.text);
    const std::string message = errorOf([&] { loadObj(file); });
    expectOneLineNamingFile(message, file);
    EXPECT_NE(message.find(c.problem), std::string::npos) << c.name << ": " << message;
  }
}

TEST(ObjLoader, BadIndexFileIsRefused) {
  const std::filesystem::path file = objFile("bad_index.obj");
  const std::string message = errorOf([&] { loadObj(file); });
  expectOneLineNamingFile(message, file);
  EXPECT_NE(message.find("vertex (v) 7, but the file defines 3"), std::string::npos) << message;
}

TEST(ObjLoader, NanCoordinateIsRefusedWithItsLine) {
  const std::filesystem::path file = objFile("nan.obj");
  EXPECT_EQ(errorOf([&] { loadObj(file); }),
            file.string() + ": line 2: 'nan' in a 'v' line is not a finite number");
}

TEST(ObjLoader, MissingFileIsNamed) {
  const std::filesystem::path file = objFile("not_there.obj");
  EXPECT_EQ(errorOf([&] { loadObj(file); }), file.string() + ": no such file");
}

// Every shared OBJ edge case loads into something drawable or is refused with one line
// naming the file; the real models must load.
TEST(ObjEdgeCases, EveryFileLoadsOrIsRefusedWithOneLine) {
  const std::optional<std::filesystem::path> assets = test_support::assetsDir();
  if (!assets) GTEST_SKIP() << "no third-party assets (set CELVK_ASSETS_DIR)";
  const std::filesystem::path folder = *assets / "EdgeCases" / "obj";
  if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << folder << " is absent";
  int loaded = 0;
  int refused = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".obj") continue;
    try {
      const LoadedModel model = loadObj(entry.path());
      expectDrawable(model);
      ++loaded;
      std::cout << "[loaded ] " << entry.path().filename().string() << ": "
                << model.meshes[0].triangleCount() << " triangles, " << model.warnings.size()
                << " warning(s)\n";
      for (const std::string& warning : model.warnings) {
        EXPECT_EQ(warning.rfind(entry.path().string() + ": ", 0), 0u) << warning;
        EXPECT_EQ(warning.find('\n'), std::string::npos) << warning;
        std::cout << "           " << warning << "\n";
      }
    } catch (const Error& error) {
      ++refused;
      std::cout << "[refused] " << error.what() << "\n";
      expectOneLineNamingFile(error.what(), entry.path());
    }
  }
  std::cout << loaded << " loaded, " << refused << " refused\n";
  EXPECT_GT(loaded, 0);

  const std::filesystem::path models[] = {
      *assets / "Suzanne" / "obj" / "suzanne.obj", *assets / "Teapot" / "obj" / "teapot.obj",
      *assets / "Spot" / "spot_quadrangulated.obj", *assets / "Spot" / "spot_triangulated.obj",
      *assets / "Spot" / "spot_control_mesh.obj"};
  for (const std::filesystem::path& file : models) {
    if (!std::filesystem::exists(file)) {
      ADD_FAILURE() << file << " is missing from the assets";
      continue;
    }
    SCOPED_TRACE(file.string());
    try {
      const LoadedModel model = loadObj(file);
      expectDrawable(model);
      std::cout << "[model  ] " << file.filename().string() << ": "
                << model.meshes[0].triangleCount() << " triangles\n";
    } catch (const Error& error) {
      ADD_FAILURE() << error.what();
    }
  }
}

}  // namespace
}  // namespace celvk

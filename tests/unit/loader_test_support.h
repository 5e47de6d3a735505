// Helpers shared by the model and scene file tests: where the test data and the third-party
// assets are, a scratch folder that cleans up after itself, catching a celvk::Error's
// message, and the checks every loaded mesh must pass before it may reach the GPU.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/check.h"
#include "engine/io/model_file.h"

namespace celvk::test_support {

inline std::filesystem::path testDataDir() {
  return CELVK_TEST_DATA_DIR;
}
inline std::filesystem::path scenesDir() {
  return CELVK_SCENES_DIR;
}

// A file's bytes as a string (empty when it cannot be read).
inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `bytes` as base64, for the data URIs of glTF files the tests write.
inline std::string base64(const std::vector<unsigned char>& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = 0;
    for (std::size_t j = 0; j < 3; ++j) group = (group << 8) | (j < n ? bytes[i + j] : 0u);
    for (std::size_t j = 0; j < 4; ++j) out += j <= n ? kDigits[(group >> (18 - 6 * j)) & 63] : '=';
  }
  return out;
}

// CELVK_ASSETS_DIR from the environment, else from the build; nullopt when absent.
inline std::optional<std::filesystem::path> assetsDir() {
  const char* fromEnvironment = std::getenv("CELVK_ASSETS_DIR");
  const std::filesystem::path dir = fromEnvironment && *fromEnvironment
                                        ? std::filesystem::path(fromEnvironment)
                                        : std::filesystem::path(CELVK_ASSETS_DIR);
  std::error_code ignored;
  if (!std::filesystem::is_directory(dir, ignored)) return std::nullopt;
  return dir;
}

// A fresh folder under the test temp dir, removed with everything in it on destruction.
class ScratchDir {
 public:
  ScratchDir() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(::testing::TempDir()) /
            (std::string("celvk-") + test->test_suite_name() + "-" + test->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

// The message of the celvk::Error `action` throws; a failure (and "") when it throws none.
inline std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected a celvk::Error";
  return "";
}

// What every loaded model must satisfy: something to draw, indices and materials in range,
// finite positions, unit normals.
inline void expectDrawable(const LoadedModel& model) {
  ASSERT_FALSE(model.meshes.empty());
  ASSERT_FALSE(model.materials.empty());
  ASSERT_FALSE(model.objects.empty());
  for (const SceneObject& object : model.objects) EXPECT_LT(object.mesh, model.meshes.size());
  for (const Mesh& mesh : model.meshes) {
    EXPECT_GT(mesh.triangleCount(), 0u) << mesh.name;
    EXPECT_EQ(mesh.indices.size() % 3, 0u) << mesh.name;
    for (const std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertices.size());
    for (const Vertex& vertex : mesh.vertices) {
      ASSERT_TRUE(std::isfinite(vertex.position.x) && std::isfinite(vertex.position.y) &&
                  std::isfinite(vertex.position.z));
      ASSERT_NEAR(glm::length(vertex.normal), 1.0f, 1e-4f);
      ASSERT_LT(vertex.material, model.materials.size());
    }
  }
}

}  // namespace celvk::test_support

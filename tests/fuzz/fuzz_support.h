// What every fuzz target shares: a private scratch folder for the inputs (the loaders read
// files, as celvk-render does), and the oracle. A loader may refuse an input only with a
// celvk::Error of one line starting with the file's path; anything it accepts must pass
// the project's own mesh checks again and keep every index in range. Any other exception,
// a broken invariant or a sanitizer report is a finding: the target aborts.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "engine/core/check.h"
#include "engine/io/model_file.h"
#include "engine/scene/mesh_processing.h"

namespace celvk::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "celvk fuzz finding: %s\n", what.c_str());
  std::abort();
}

// One folder per fuzzing process, removed at exit.
inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("celvk-fuzz-" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::create_directories(path);
    std::atexit([] { std::filesystem::remove_all(scratchFolder()); });
    return path;
  }();
  return folder;
}

inline std::filesystem::path writeInput(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = scratchFolder() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// The clean-error contract of celvk-render: one line, starting with `prefix`.
inline void checkRefusal(const Error& error, const std::string& prefix) {
  const std::string message = error.what();
  if (message.find('\n') != std::string::npos) finding("error of several lines: " + message);
  if (message.rfind(prefix, 0) != 0) finding("error not starting with " + prefix + ": " + message);
}

inline bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// What the GPU upload relies on, checked on an accepted model.
inline void checkModel(const LoadedModel& model) {
  if (model.materials.empty()) finding("a model without materials");
  if (model.materials.size() > MAX_MATERIALS) finding("more materials than MAX_MATERIALS");
  for (const Material& material : model.materials)
    for (const TextureBinding& binding : material.textures)
      if (binding.texture >= 0 &&
          static_cast<std::size_t>(binding.texture) >= model.textures.size())
        finding("a material's texture index is out of range");
  for (const Texture& texture : model.textures) {
    const RgbaImage& image = texture.image;
    if (image.width == 0 || image.height == 0 ||
        image.pixels.size() != std::size_t(image.width) * image.height * 4)
      finding("texture '" + texture.name + "' has pixels that do not match its size");
  }
  for (const SceneObject& object : model.objects)
    if (object.mesh >= model.meshes.size()) finding("an object's mesh index is out of range");
  for (const Mesh& original : model.meshes) {
    Mesh mesh = original;
    try {
      validateMesh(mesh, static_cast<std::uint32_t>(model.materials.size()));
    } catch (const Error& error) {
      finding(std::string("an accepted mesh fails validateMesh: ") + error.what());
    }
    for (const Vertex& vertex : mesh.vertices)
      if (!finite(vertex.position) || !finite(vertex.normal))
        finding("a vertex position or normal is not finite");
  }
  Scene scene;
  try {
    addModel(scene, model, glm::mat4(1.0f));
  } catch (const Error& error) {
    finding(std::string("an accepted model cannot be added to an empty scene: ") + error.what());
  }
}

// Runs `load` on `path`; refusals must be clean, acceptances must pass checkModel.
template <typename Load>
void loadAndCheck(const std::filesystem::path& path, Load load) {
  try {
    checkModel(load(path));
  } catch (const Error& error) {
    checkRefusal(error, path.string() + ": ");
  } catch (const std::exception& error) {
    finding(std::string("an exception other than celvk::Error: ") + error.what());
  }
}

}  // namespace celvk::fuzz

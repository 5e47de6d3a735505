// libFuzzer target: JSON scene files through parseSceneJson, with model sources relative
// to the repository's scenes/ folder (so seeds can name tests/data files). A scene asking
// for built-ins of detail above kMaxFuzzDetail is skipped before parsing: it is valid
// (detail goes to 1024, the knot then has 16 M triangles) and would only be slow.
#include <nlohmann/json.hpp>

#include "engine/io/scene_file.h"
#include "tests/fuzz/fuzz_support.h"

#ifndef CELVK_FUZZ_SCENES_DIR
#error "CELVK_FUZZ_SCENES_DIR must be defined by the build"
#endif

namespace {

constexpr double kMaxFuzzDetail = 64;

bool asksForLargeDetail(const std::string& text) {
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (!json.is_object() || !json.contains("models") || !json["models"].is_array()) return false;
  for (const nlohmann::json& model : json["models"])
    if (model.is_object() && model.contains("detail") && model["detail"].is_number() &&
        model["detail"].get<double>() > kMaxFuzzDetail)
      return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celvk;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (asksForLargeDetail(text)) return 0;
  const std::string name = "fuzz.json";
  try {
    SceneDescription description = parseSceneJson(text, CELVK_FUZZ_SCENES_DIR, name);
    const Scene& scene = description.scene;
    if (scene.lights.empty() || scene.lights.size() > MAX_LIGHTS)
      fuzz::finding("an accepted scene has " + std::to_string(scene.lights.size()) + " lights");
    if (description.levels && (*description.levels < 1 || *description.levels > 255))
      fuzz::finding("an accepted scene has levels out of 1..255");
    if (scene.materials.empty() || scene.materials.size() > MAX_MATERIALS)
      fuzz::finding("an accepted scene has a bad material count");
    for (const SceneObject& object : scene.objects)
      if (object.mesh >= scene.meshes.size()) fuzz::finding("an object's mesh is out of range");
    for (const Mesh& original : scene.meshes) {
      Mesh mesh = original;
      try {
        validateMesh(mesh, static_cast<std::uint32_t>(scene.materials.size()));
      } catch (const Error& error) {
        fuzz::finding(std::string("an accepted scene mesh fails validateMesh: ") + error.what());
      }
    }
    reframe(description, 16.0f / 9.0f);
  } catch (const Error& error) {
    fuzz::checkRefusal(error, name + ": ");
  } catch (const std::exception& error) {
    fuzz::finding(std::string("an exception other than celvk::Error: ") + error.what());
  }
  return 0;
}

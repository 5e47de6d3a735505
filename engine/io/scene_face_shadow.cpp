#include "engine/io/scene_face_shadow.h"

#include <algorithm>

#include "engine/core/check.h"
#include "engine/io/image_file.h"

namespace celvk {
namespace {

// "a, b, c" of the first few names, for a message that stays one short line.
std::string someNames(const std::vector<std::string>& names) {
  std::string list;
  const std::size_t shown = std::min<std::size_t>(names.size(), 12);
  for (std::size_t i = 0; i < shown; ++i)
    list += (i ? ", " : "") + (names[i].empty() ? "#" + std::to_string(i) : "\"" + names[i] + "\"");
  if (names.size() > shown) list += ", ... (" + std::to_string(names.size()) + " in all)";
  return list;
}

// The one index `name` names in `names`, or `name` as a whole number below names.size();
// else the problem.
std::optional<std::uint32_t> findByNameOrIndex(const Json& value,
                                               const std::vector<std::string>& names,
                                               std::string& problem, const char* what) {
  if (value.is_number_unsigned()) {
    const auto index = value.get<std::uint64_t>();
    if (index < names.size()) return std::uint32_t(index);
    problem = std::string("the model has ") + std::to_string(names.size()) + " " + what +
              "s, so no " + what + " " + std::to_string(index);
    return std::nullopt;
  }
  if (!value.is_string()) {
    problem = std::string("expected a ") + what + " name or index";
    return std::nullopt;
  }
  const std::string name = value.get<std::string>();
  const auto count = std::count(names.begin(), names.end(), name);
  if (count == 1) return std::uint32_t(std::find(names.begin(), names.end(), name) - names.begin());
  problem =
      count > 1
          ? std::string("several ") + what + "s are named \"" + name + "\"; give its index instead"
          : std::string("no ") + what + " \"" + escapeControlCharacters(name) +
                "\" in the model (" + (names.empty() ? "it has none" : someNames(names)) + ")";
  return std::nullopt;
}

std::vector<std::string> materialNames(const Scene& scene, const Model& model) {
  std::vector<std::string> names;
  for (std::uint32_t i = 0; i < model.materialCount; ++i)
    names.push_back(scene.materials[model.firstMaterial + i].name);
  return names;
}

std::vector<std::string> nodeNames(const Model& model) {
  std::vector<std::string> names;
  for (const ModelNode& node : model.nodes) names.push_back(node.name);
  return names;
}

// A name when it tells the entry apart, else its index.
SavedNameOrIndex nameOrIndex(const std::vector<std::string>& names, std::uint32_t index) {
  const std::string& name = names.at(index);
  if (!name.empty() && std::count(names.begin(), names.end(), name) == 1) return name;
  return index;
}

}  // namespace

void addFaceShadowMap(Scene& scene, FaceShadow shadow, const std::filesystem::path& file) {
  RgbaImage image = readImage(file);
  shadow.source = savedFilePath(file);
  scene.textures.push_back(faceShadowTexture(file.filename().string(), std::move(image)));
  shadow.texture = std::int32_t(scene.textures.size() - 1);
  try {
    setFaceShadow(scene, std::move(shadow));
  } catch (...) {
    scene.textures.pop_back();
    throw;
  }
}

void addFaceShadowMaps(Scene& scene, const std::filesystem::path& file) {
  if (scene.models.size() > MAX_FACE_SHADOWS)
    throw Error("the scene has " + std::to_string(scene.models.size()) + " models, and a scene " +
                "has at most " + std::to_string(MAX_FACE_SHADOWS) +
                " face shadows; give them per model in a scene file (\"face_shadow\")");
  for (std::uint32_t model = 0; model < scene.models.size(); ++model) {
    FaceShadow shadow = defaultFaceShadow(scene, model);
    if (model == 0) {
      addFaceShadowMap(scene, std::move(shadow), file);
      continue;
    }
    const FaceShadow& first = *faceShadowOf(scene, 0);
    shadow.texture = first.texture;
    shadow.source = first.source;
    setFaceShadow(scene, std::move(shadow));
  }
}

SavedFaceShadow readFaceShadow(const JsonReader& reader, const Json& value, const std::string& path,
                               const std::filesystem::path& baseFolder, Scene& scene,
                               std::uint32_t model) {
  reader.checkKeys(value, path, {"texture", "materials", "node", "forward", "right", "softness"});
  const Model& entry = scene.models.at(model);
  FaceShadow shadow = defaultFaceShadow(scene, model);
  std::string problem;
  if (value.contains("node") && value["node"].is_null()) {
    useFaceShadowNode(scene, shadow, std::nullopt);  // the root, though the model has a head
  } else if (value.contains("node")) {
    const std::string key = child(path, "node");
    if (entry.nodes.empty())
      reader.fail(key,
                  "the model has no nodes (only glTF files name them); leave it out for "
                  "the model's root");
    const std::optional<std::uint32_t> node =
        findByNameOrIndex(value["node"], nodeNames(entry), problem, "node");
    if (!node) reader.fail(key, problem);
    useFaceShadowNode(scene, shadow, *node);
  }
  if (value.contains("forward"))
    shadow.forward = reader.readVec3(value["forward"], child(path, "forward"));
  if (value.contains("right")) shadow.right = reader.readVec3(value["right"], child(path, "right"));
  if (const FaceShadowAxesProblem axes = faceShadowAxesProblem(shadow.forward, shadow.right);
      !axes.problem.empty())
    reader.fail(child(path, axes.axis), axes.problem);
  if (value.contains("softness"))
    shadow.softness = reader.readNumber(value["softness"], child(path, "softness"), 0.0f, 1.0f);
  const bool allMaterials = !value.contains("materials");
  if (!allMaterials) {
    const std::string key = child(path, "materials");
    const Json& list = value["materials"];
    if (!list.is_array() || list.empty())
      reader.fail(key, "expected a non-empty array of material names or indices");
    const std::vector<std::string> names = materialNames(scene, entry);
    shadow.materials.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::optional<std::uint32_t> found =
          findByNameOrIndex(list[i], names, problem, "material");
      if (!found) reader.fail(element(key, i), problem);
      shadow.materials.push_back(entry.firstMaterial + *found);
    }
  }
  if (!value.contains("texture")) reader.fail(child(path, "texture"), "missing (the map's file)");
  const Json& texture = value["texture"];
  if (!texture.is_string() || texture.get<std::string>().empty())
    reader.fail(child(path, "texture"), "expected the map's file path");
  std::filesystem::path file(texture.get<std::string>());
  if (file.is_relative()) file = baseFolder / file;
  try {
    addFaceShadowMap(scene, shadow, file);
  } catch (const Error& error) {
    reader.fail(child(path, "texture"), error.what());
  }
  SavedFaceShadow written = savedFaceShadow(scene, *faceShadowOf(scene, model));
  written.allMaterials = allMaterials;
  return written;
}

SavedFaceShadow savedFaceShadow(const Scene& scene, const FaceShadow& shadow) {
  const Model& model = scene.models.at(shadow.model);
  SavedFaceShadow saved{.texture = shadow.source,
                        .forward = shadow.forward,
                        .right = shadow.right,
                        .softness = shadow.softness};
  const std::vector<std::string> names = materialNames(scene, model);
  for (const std::uint32_t material : shadow.materials)
    if (material >= model.firstMaterial && material - model.firstMaterial < names.size())
      saved.materials.push_back(nameOrIndex(names, material - model.firstMaterial));
  saved.allMaterials = shadow.materials.size() == model.materialCount;
  if (shadow.node && *shadow.node < model.nodes.size() && shadow.node != model.headNode)
    saved.node = nameOrIndex(nodeNames(model), *shadow.node);
  else if (!shadow.node && model.headNode)
    saved.nodeIsRoot = true;  // the root, not the head that is the default
  return saved;
}

}  // namespace celvk

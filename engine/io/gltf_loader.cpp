// loadGltf: .gltf (external or data-URI buffers) and .glb through tinygltf, which parses
// the JSON and fetches buffers and images; everything it does not check (byte ranges,
// indices, hierarchy, encodings) is checked here and in gltf_*.cpp before a Mesh exists.
// Each glTF primitive becomes one Mesh, shared by every node that uses its mesh; node
// transforms go into LoadedModel::objects unchanged (mirroring included: the renderer flips
// the winding from the determinant). All errors gain the path here, and only here.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/check.h"
#include "io/gltf_images.h"
#include "io/gltf_materials.h"
#include "io/gltf_primitives.h"
#include "io/model_file.h"

namespace celvk {
namespace {

// tinygltf takes lengths as unsigned int; 2 GiB is far beyond any model celvk can draw.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(1) << 31;
constexpr std::size_t kMaxObjects = std::size_t(1) << 18;     // each is a draw call
constexpr std::size_t kMaxNodeVisits = std::size_t(1) << 20;  // DAGs multiply paths
constexpr std::size_t kMaxMessageFragment = 300;              // tinygltf quotes whole data URIs

// Extensions a file may require: the renderer uses or can safely ignore what they change.
// (emissive_strength scales an emission the paper's material does not have; MToon's
// shading is read into the toon options, io/gltf_mtoon.h, and what is not drawn is listed.)
const std::set<std::string> kSupportedExtensions = {
    "KHR_materials_specular", "KHR_materials_ior", "KHR_materials_emissive_strength",
    "KHR_mesh_quantization", "KHR_texture_transform", "VRMC_materials_mtoon"};

// Lines joined with "; ", runs of spaces squeezed, cut at kMaxMessageFragment characters.
std::string oneLine(const std::string& text) {
  std::string out;
  bool pendingSeparator = false, pendingSpace = false;
  for (const char c : text) {
    if (c == '\n' || c == '\r') {
      pendingSeparator = !out.empty();
      pendingSpace = false;
    } else if (c == ' ' || c == '\t') {
      pendingSpace = !out.empty();
    } else {
      if (pendingSeparator)
        out += "; ";
      else if (pendingSpace)
        out += ' ';
      pendingSeparator = pendingSpace = false;
      const auto byte = static_cast<unsigned char>(c);
      out += byte < 0x20 || byte == 0x7F ? '?' : c;  // no control bytes (NUL ends what())
    }
  }
  if (out.size() > kMaxMessageFragment) out = out.substr(0, kMaxMessageFragment) + "...";
  return out;
}

std::uint32_t littleEndian32(const unsigned char* bytes) {
  std::uint32_t value;
  std::memcpy(&value, bytes, 4);
  return value;
}

// A regular file's bytes, refusing anything that would block (FIFOs) or exhaust memory.
std::vector<unsigned char> readBytes(const std::string& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) throw Error(path + ": no such file");
  if (!std::filesystem::is_regular_file(status)) throw Error(path + ": not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw Error(path + ": " + error.message());
  if (size >= kMaxFileBytes)
    throw Error(path + ": " + std::to_string(size) + " bytes, more than the " +
                std::to_string(kMaxFileBytes - 1) + " allowed");
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    throw Error(path + ": cannot be read");
  return bytes;
}

// tinygltf's file access, replaced so that buffers and images obey readBytes' rules.
bool fileExists(const std::string& path, void*) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}
std::string expandPath(const std::string& path, void*) {
  return path;
}
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void*) {
  try {
    *out = readBytes(path);
    return true;
  } catch (const std::exception& error) {
    if (err) *err += std::string(error.what()) + "\n";
    return false;
  }
}
bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not supported\n";
  return false;
}

// tinygltf 2.7 checks the BIN chunk length without counting its 8-byte header, so a chunk
// claiming a few bytes too many would be read past the file. The chunk layout is checked
// here first; tinygltf checks the rest.
void checkGlbLayout(const std::vector<unsigned char>& bytes) {
  if (bytes.size() < 20)
    throw Error("GLB header truncated (" + std::to_string(bytes.size()) + " bytes)");
  const std::uint32_t version = littleEndian32(&bytes[4]);
  if (version != 2)
    throw Error("GLB version " + std::to_string(version) + " is not supported (2 only)");
  const std::uint64_t length = littleEndian32(&bytes[8]);
  if (length > bytes.size())
    throw Error("GLB header says " + std::to_string(length) + " bytes, the file has " +
                std::to_string(bytes.size()));
  const std::uint64_t jsonEnd = 20 + std::uint64_t(littleEndian32(&bytes[12]));
  if (littleEndian32(&bytes[16]) != 0x4E4F534Au || jsonEnd > length)
    throw Error("GLB JSON chunk is missing or runs past the end of the file");
  if (jsonEnd + 8 <= length) {
    const std::uint64_t binEnd = jsonEnd + 8 + littleEndian32(&bytes[jsonEnd]);
    if (binEnd > length) throw Error("GLB BIN chunk runs past the end of the file");
  }
}

void checkVersion(const tinygltf::Asset& asset) {
  auto majorIs2 = [](const std::string& version) {
    return version.size() >= 3 && version[0] == '2' && version[1] == '.';
  };
  if (!majorIs2(asset.version))
    throw Error("glTF version '" + asset.version + "' is not supported (2.x only)");
  if (!asset.minVersion.empty() && asset.minVersion != "2.0")
    throw Error("needs glTF " + asset.minVersion + " (2.0 supported)");
}

bool finite(const glm::mat4& m) {
  const float* values = glm::value_ptr(m);
  return std::all_of(values, values + 16, [](float v) { return std::isfinite(v); });
}

// The node's matrix, or its translation * rotation * scale.
glm::mat4 localTransform(const tinygltf::Node& node, int index) {
  const std::string name = "node " + std::to_string(index);
  glm::mat4 transform(1.0f);
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16)
      throw Error(name + " has a matrix of " + std::to_string(node.matrix.size()) +
                  " numbers, not 16");
    for (int k = 0; k < 16; ++k)  // column-major, as glm
      transform[k / 4][k % 4] = static_cast<float>(node.matrix[static_cast<std::size_t>(k)]);
  } else {
    auto sized = [&](const std::vector<double>& values, std::size_t n, const char* what) {
      if (!values.empty() && values.size() != n)
        throw Error(name + " has a " + what + " of " + std::to_string(values.size()) +
                    " numbers, not " + std::to_string(n));
      return !values.empty();
    };
    auto f = [](double v) { return static_cast<float>(v); };
    glm::vec3 translation(0.0f), scale(1.0f);
    glm::quat rotation(1.0f, 0.0f, 0.0f, 0.0f);
    if (sized(node.translation, 3, "translation"))
      translation = {f(node.translation[0]), f(node.translation[1]), f(node.translation[2])};
    if (sized(node.rotation, 4, "rotation")) {  // glTF order x, y, z, w
      rotation = glm::quat(f(node.rotation[3]), f(node.rotation[0]), f(node.rotation[1]),
                           f(node.rotation[2]));
      const float length = glm::length(rotation);
      if (!(length > 0.0f) || !std::isfinite(length))
        throw Error(name + " has a rotation that is not a unit quaternion");
      rotation /= length;  // exporters round; glTF requires unit length
    }
    if (sized(node.scale, 3, "scale"))
      scale = {f(node.scale[0]), f(node.scale[1]), f(node.scale[2])};
    transform = glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
                glm::scale(glm::mat4(1.0f), scale);
  }
  if (!finite(transform)) throw Error(name + " has a NaN or infinite transform");
  return transform;
}

// Refuses children that do not exist; returns whether each node is some node's child.
// A node may have several parents: the spec forbids it, but exporters write it (one mesh
// node under several transforms) and it is drawn once per path, as a DAG.
std::vector<char> childFlags(const std::vector<tinygltf::Node>& nodes) {
  std::vector<char> isChild(nodes.size(), 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (const int child : nodes[i].children) {
      if (child < 0 || static_cast<std::size_t>(child) >= nodes.size())
        throw Error("node " + std::to_string(i) + " has child " + std::to_string(child) +
                    ", which does not exist (" + std::to_string(nodes.size()) + " nodes)");
      isChild[static_cast<std::size_t>(child)] = 1;
    }
  }
  return isChild;
}

// Refuses a node that is its own ancestor anywhere in the file: an iterative depth-first
// walk colouring nodes (0 unseen, 1 on the current path, 2 done), linear in nodes + edges
// even for DAGs. Children must already be in range.
void checkAcyclic(const std::vector<tinygltf::Node>& nodes) {
  std::vector<char> state(nodes.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> stack;  // node, its next child
  for (std::size_t start = 0; start < nodes.size(); ++start) {
    if (state[start]) continue;
    state[start] = 1;
    stack.push_back({start, 0});
    while (!stack.empty()) {
      const std::size_t node = stack.back().first;
      const std::vector<int>& children = nodes[node].children;
      if (stack.back().second == children.size()) {
        state[node] = 2;
        stack.pop_back();
        continue;
      }
      const auto child = static_cast<std::size_t>(children[stack.back().second++]);
      if (state[child] == 1)
        throw Error("node " + std::to_string(child) +
                    " is its own ancestor (the node hierarchy has a cycle)");
      if (state[child] == 0) {
        state[child] = 1;
        stack.push_back({child, 0});
      }
    }
  }
}

// The nodes the drawn scene starts from: the default scene's, else scene 0's, else every root.
std::vector<int> sceneRoots(const tinygltf::Model& model, const std::vector<char>& isChild) {
  std::vector<int> roots;
  if (model.scenes.empty()) {
    for (std::size_t i = 0; i < isChild.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
    return roots;
  }
  const int scene = model.defaultScene == -1 ? 0 : model.defaultScene;
  if (scene < 0 || static_cast<std::size_t>(scene) >= model.scenes.size())
    throw Error("the default scene " + std::to_string(scene) + " does not exist (" +
                std::to_string(model.scenes.size()) + " scenes)");
  for (const int node : model.scenes[static_cast<std::size_t>(scene)].nodes) {
    if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size())
      throw Error("scene " + std::to_string(scene) + " lists node " + std::to_string(node) +
                  ", which does not exist (" + std::to_string(model.nodes.size()) + " nodes)");
    roots.push_back(node);
  }
  return roots;
}

class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& model, const gltf::ImageDecoder& images, LoadedModel& out)
      : model_(model), out_(out), materials_(model, images, out) {
    for (const std::string& used : model.extensionsUsed)
      if (used == "KHR_mesh_quantization") options_.quantized = true;
  }

  // Depth first from the scene's roots with an explicit stack (no recursion to overflow),
  // once the hierarchy is known to be acyclic. Visits are bounded because a DAG can
  // multiply paths exponentially.
  void build() {
    const std::vector<char> isChild = childFlags(model_.nodes);
    checkAcyclic(model_.nodes);
    std::vector<glm::mat4> local;
    local.reserve(model_.nodes.size());
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
      const tinygltf::Node& node = model_.nodes[i];
      if (node.mesh < -1 || node.mesh >= static_cast<int>(model_.meshes.size()))
        throw Error("node " + std::to_string(i) + " uses mesh " + std::to_string(node.mesh) +
                    ", which does not exist (" + std::to_string(model_.meshes.size()) + " meshes)");
      local.push_back(localTransform(node, static_cast<int>(i)));
    }
    if (model_.nodes.empty() && model_.scenes.empty()) {
      // Geometry without placement: draw each mesh once where it stands.
      for (std::size_t mesh = 0; mesh < model_.meshes.size(); ++mesh)
        place(static_cast<int>(mesh), glm::mat4(1.0f));
      return;
    }
    struct Step {
      int node;
      glm::mat4 parentTransform;
    };
    std::vector<Step> stack;
    const std::vector<int> roots = sceneRoots(model_, isChild);
    for (auto root = roots.rbegin(); root != roots.rend(); ++root)
      stack.push_back({*root, glm::mat4(1.0f)});
    std::size_t visits = 0;
    while (!stack.empty()) {
      const Step step = stack.back();
      stack.pop_back();
      if (++visits > kMaxNodeVisits)
        throw Error("the scene visits more than " + std::to_string(kMaxNodeVisits) + " nodes");
      const auto index = static_cast<std::size_t>(step.node);
      const tinygltf::Node& node = model_.nodes[index];
      const glm::mat4 transform = step.parentTransform * local[index];
      if (!finite(transform))
        throw Error("node " + std::to_string(step.node) + " has a NaN or infinite world transform");
      if (node.skin >= 0) skinned_ = true;
      if (node.mesh >= 0) place(node.mesh, transform);
      for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
        stack.push_back({*child, transform});
    }
  }

  const gltf::PrimitiveStats& stats() const { return stats_; }
  bool skinned() const { return skinned_; }
  bool placedAnyMesh() const { return !parts_.empty(); }

 private:
  // One object per drawn primitive of `mesh`, converting the mesh on its first use.
  void place(int mesh, const glm::mat4& transform) {
    auto found = parts_.find(mesh);
    if (found == parts_.end()) {
      std::vector<std::uint32_t> parts;
      const std::size_t primitives =
          model_.meshes[static_cast<std::size_t>(mesh)].primitives.size();
      for (std::size_t p = 0; p < primitives; ++p) {
        std::optional<Mesh> built =
            gltf::buildPrimitive(model_, mesh, static_cast<int>(p), materials_, options_, stats_);
        if (!built) continue;
        out_.meshes.push_back(std::move(*built));
        parts.push_back(static_cast<std::uint32_t>(out_.meshes.size() - 1));
      }
      found = parts_.emplace(mesh, std::move(parts)).first;
    }
    for (const std::uint32_t part : found->second) {
      if (out_.objects.size() >= kMaxObjects)
        throw Error("places more than " + std::to_string(kMaxObjects) + " objects");
      out_.objects.push_back(SceneObject{part, transform});
    }
  }

  const tinygltf::Model& model_;
  LoadedModel& out_;
  gltf::MaterialConverter materials_;
  gltf::PrimitiveOptions options_;
  gltf::PrimitiveStats stats_;
  std::map<int, std::vector<std::uint32_t>> parts_;  // glTF mesh -> out.meshes indices
  bool skinned_ = false;
};

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void checkRequiredExtensions(const tinygltf::Model& model) {
  std::string unsupported;
  std::set<std::string> named;
  for (const std::string& required : model.extensionsRequired)
    if (!kSupportedExtensions.count(required) && named.insert(required).second)
      unsupported += (unsupported.empty() ? "" : ", ") + required;
  if (!unsupported.empty()) throw Error("requires unsupported extension " + unsupported);
}

// The most likely reason a file drew nothing, for the error message ("" when unclear).
std::string whyNothingIsDrawn(const tinygltf::Model& model, const SceneBuilder& builder) {
  const gltf::PrimitiveStats& stats = builder.stats();
  if (model.meshes.empty()) return " (the file has no meshes)";
  if (!builder.placedAnyMesh()) return " (no node of the scene has a mesh)";
  if (stats.degenerateTriangles)
    return " (" + plural(stats.degenerateTriangles, "zero-area triangle", "zero-area triangles") +
           " removed)";
  if (stats.notTriangles) return " (only points and lines)";
  return "";
}

// What happened to the primitives, one line per kind for the whole file.
void addSummaryWarnings(const SceneBuilder& builder, std::vector<std::string>& warnings) {
  const gltf::PrimitiveStats& stats = builder.stats();
  if (stats.withoutNormals)
    warnings.push_back(plural(stats.withoutNormals, "primitive has", "primitives have") +
                       " no NORMAL; smooth normals were generated");
  if (stats.notTriangles)
    warnings.push_back(
        "skipped " +
        plural(stats.notTriangles, "point or line primitive", "point and line primitives") +
        " (only triangles are drawn)");
  if (stats.withoutPositions)
    warnings.push_back("skipped " + plural(stats.withoutPositions, "primitive", "primitives") +
                       " without POSITION");
  if (stats.degenerateTriangles)
    warnings.push_back("removed " + plural(stats.degenerateTriangles, "zero-area triangle",
                                           "zero-area triangles"));
  if (stats.leftoverIndices)
    warnings.push_back("ignored " + plural(stats.leftoverIndices, "index", "indices") +
                       " left over after the last whole triangle");
  if (builder.skinned() || stats.withMorphTargets)
    warnings.push_back("skins and morph targets are ignored; the bind pose is drawn");
}

LoadedModel load(const std::filesystem::path& path) {
  const std::vector<unsigned char> bytes = readBytes(path.string());
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (binary) checkGlbLayout(bytes);

  tinygltf::TinyGLTF parser;
  parser.SetFsCallbacks({&fileExists, &expandPath, &readWholeFile, &refuseWrite, nullptr});
  tinygltf::Model model;
  gltf::ImageDecoder images;
  images.install(parser, model);
  std::string err, warn;
  const std::string baseDir = path.parent_path().string();
  const auto size = static_cast<unsigned int>(bytes.size());
  bool parsed = false;
  try {
    parsed = binary ? parser.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, baseDir)
                    : parser.LoadASCIIFromString(&model, &err, &warn,
                                                 reinterpret_cast<const char*>(bytes.data()), size,
                                                 baseDir);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& error) {  // e.g. std::out_of_range on an empty data URI
    throw Error("tinygltf failed: " + oneLine(error.what()));
  }
  // tinygltf fills the asset and the extension lists before anything can fail, so a file
  // it cannot read because of an extension (Draco's empty accessors) names the extension.
  checkRequiredExtensions(model);
  if (parsed || !model.asset.version.empty()) checkVersion(model.asset);
  if (!parsed) throw Error(err.empty() ? "not a valid glTF file" : oneLine(err));

  LoadedModel out;
  out.name = path.stem().string();
  if (!warn.empty()) out.warnings.push_back(oneLine(warn));
  if (!err.empty()) out.warnings.push_back(oneLine(err));  // complaints tinygltf read past
  std::string ignored;
  for (const std::string& used : model.extensionsUsed)
    if (!kSupportedExtensions.count(used)) ignored += (ignored.empty() ? "" : ", ") + used;
  if (!ignored.empty()) out.warnings.push_back("ignores the optional extension(s) " + ignored);

  SceneBuilder builder(model, images, out);
  builder.build();
  if (out.objects.empty()) throw Error("no triangles to draw" + whyNothingIsDrawn(model, builder));
  if (out.materials.empty()) out.materials.push_back(defaultMaterial());  // LoadedModel's promise
  addSummaryWarnings(builder, out.warnings);
  for (std::string& warning : out.warnings) warning = path.string() + ": " + oneLine(warning);
  return out;
}

}  // namespace

LoadedModel loadGltf(const std::filesystem::path& path) {
  const std::string file = path.string();
  try {
    return load(path);
  } catch (const std::bad_alloc&) {
    throw modelFileOutOfMemory(path);
  } catch (const std::exception& error) {
    // readBytes names the file itself; nothing else does.
    const std::string what = error.what();
    if (what.rfind(file + ": ", 0) == 0)
      throw Error(file + ": " + oneLine(what.substr(file.size() + 2)));
    throw Error(file + ": " + oneLine(what));
  }
}

}  // namespace celvk

// Wavefront OBJ (+ .mtl) through tinyobjloader into one LoadedModel: one Mesh for the whole
// file (materials per vertex, as in the paper), one SceneObject at the identity. tinyobj
// parses and triangulates; this file decides what is drawable, checks every index before
// use and turns tinyobj's multi-line messages into one line per problem naming the file.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <tiny_obj_loader.h>

#include "engine/core/check.h"
#include "engine/io/image_file.h"
#include "engine/io/model_file.h"
#include "engine/scene/mesh_processing.h"

namespace celvk {
namespace {

// tinyobj's messages are lines ending in '\n' (one of them puts its '.' after the '\n').
std::vector<std::string> messageLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    const std::size_t first = line.find_first_not_of(" \t\r.");
    const std::size_t last = line.find_last_not_of(" \t\r");
    if (first == std::string::npos) continue;
    lines.push_back(line.substr(first, last - first + 1));
  }
  return lines;
}

std::string oneLine(const std::string& text) {
  std::string joined;
  for (const std::string& line : messageLines(text)) joined += (joined.empty() ? "" : "; ") + line;
  return joined;
}

bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

// tinyobj reads "nan", "inf" and any unparsable number as 0 without a word, so a broken
// coordinate would silently become the origin. This pre-pass rejects them with a line number.
// It only looks at v / vn / vt lines, whose every field must be a finite number.
void checkNumbers(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::string line;
  std::size_t lineNumber = 0;
  while (std::getline(file, line)) {
    ++lineNumber;
    const std::size_t keyStart = line.find_first_not_of(" \t");
    if (keyStart == std::string::npos || line[keyStart] != 'v') continue;
    const std::size_t keyEnd = line.find_first_of(" \t", keyStart);
    if (keyEnd == std::string::npos) continue;
    const std::string_view key(line.data() + keyStart, keyEnd - keyStart);
    if (key != "v" && key != "vn" && key != "vt") continue;
    std::size_t position = keyEnd;
    while (true) {
      position = line.find_first_not_of(" \t\r", position);
      if (position == std::string::npos || line[position] == '#') break;
      const std::size_t end = std::min(line.find_first_of(" \t\r", position), line.size());
      const std::string field = line.substr(position, end - position);
      char* parsedEnd = nullptr;
      const double value = std::strtod(field.c_str(), &parsedEnd);
      if (parsedEnd != field.c_str() + field.size() || !std::isfinite(value) ||
          !std::isfinite(static_cast<float>(value)))
        throw Error(path.string() + ": line " + std::to_string(lineNumber) + ": '" +
                    (field.size() > 40 ? field.substr(0, 40) + "..." : field) + "' in a '" +
                    std::string(key) + "' line is not a finite number");
      position = end;
    }
  }
}

Material convertMaterial(const tinyobj::material_t& source) {
  Material material;
  material.name = source.name;
  material.ambient = {source.ambient[0], source.ambient[1], source.ambient[2]};
  material.diffuse = {source.diffuse[0], source.diffuse[1], source.diffuse[2]};
  material.specular = {source.specular[0], source.specular[1], source.specular[2]};
  // Ns 0 (common in exporters) would make pow(x, 0) = 1 everywhere: a flat white highlight.
  material.shininess = std::isfinite(source.shininess) ? std::max(source.shininess, 1.0f) : 1.0f;
  // tinyobj folds "Tr" into dissolve as 1 - Tr.
  material.alpha = std::isfinite(source.dissolve) ? std::clamp(source.dissolve, 0.0f, 1.0f) : 1.0f;
  return material;
}

std::uint32_t packColor(float r, float g, float b) {
  const auto channel = [](float value) {
    const float clamped = std::isfinite(value) ? std::clamp(value, 0.0f, 1.0f) : 1.0f;
    return static_cast<std::uint32_t>(std::lround(clamped * 255.0f));
  };
  return channel(r) | (channel(g) << 8) | (channel(b) << 16) | (0xFFu << 24);
}

struct CornerKey {
  int position;
  int normal;
  int texcoord;
  std::uint32_t material;
  bool operator==(const CornerKey&) const = default;
};

struct CornerHash {
  std::size_t operator()(const CornerKey& key) const {
    std::size_t hash = std::hash<int>()(key.position);
    hash = hash * 1000003u ^ std::hash<int>()(key.normal);
    hash = hash * 1000003u ^ std::hash<int>()(key.texcoord);
    return hash * 1000003u ^ key.material;
  }
};

// Drops the vertices no triangle uses (left behind by removed degenerate triangles), so the
// bounds and the camera framing only see what is drawn.
void removeUnusedVertices(Mesh& mesh, std::vector<bool>& hasNormal) {
  constexpr std::uint32_t kUnused = ~0u;
  std::vector<std::uint32_t> remap(mesh.vertices.size(), kUnused);
  std::vector<Vertex> vertices;
  std::vector<bool> normals;
  for (std::uint32_t& index : mesh.indices) {
    if (remap[index] == kUnused) {
      remap[index] = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(mesh.vertices[index]);
      normals.push_back(hasNormal[index]);
    }
    index = remap[index];
  }
  mesh.vertices = std::move(vertices);
  hasNormal = std::move(normals);
}

class ObjBuilder {
 public:
  ObjBuilder(const std::filesystem::path& path, const tinyobj::ObjReader& reader)
      : path_(path), attrib_(reader.GetAttrib()) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(path_.string() + ": " + problem);
  }

  // `raw` is tinyobj's zero-based index (-1: absent); relative OBJ indices that point before
  // the first element come out negative too, and ones past the end are not checked by tinyobj.
  void checkIndex(int raw, std::size_t count, const char* what, bool optional) const {
    if (raw == -1 && optional) return;
    if (raw < 0)
      fail(std::string("a face uses a relative ") + what +
           " index that points before the first one");
    if (static_cast<std::size_t>(raw) >= count)
      fail(std::string("a face refers to ") + what + " " + std::to_string(raw + 1) +
           ", but the file defines " + std::to_string(count));
  }

  void addCorner(const tinyobj::index_t& corner, std::uint32_t material) {
    checkIndex(corner.vertex_index, attrib_.vertices.size() / 3, "vertex (v)", false);
    checkIndex(corner.normal_index, attrib_.normals.size() / 3, "normal (vn)", true);
    checkIndex(corner.texcoord_index, attrib_.texcoords.size() / 2, "texture coordinate (vt)",
               true);
    const CornerKey key{corner.vertex_index, corner.normal_index, corner.texcoord_index, material};
    const auto [found, inserted] =
        vertexOf_.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
    mesh.indices.push_back(found->second);
    if (!inserted) return;
    if (mesh.vertices.size() >= kMaxMeshVertices)
      fail("more than " + std::to_string(kMaxMeshVertices) + " distinct vertices");

    const std::size_t p = static_cast<std::size_t>(corner.vertex_index);
    Vertex vertex = makeVertex(
        {attrib_.vertices[3 * p], attrib_.vertices[3 * p + 1], attrib_.vertices[3 * p + 2]},
        glm::vec3(0.0f));
    if (corner.normal_index >= 0) {
      const std::size_t n = static_cast<std::size_t>(corner.normal_index);
      vertex.normal = {attrib_.normals[3 * n], attrib_.normals[3 * n + 1],
                       attrib_.normals[3 * n + 2]};
    }
    if (corner.texcoord_index >= 0) {
      // OBJ's v grows upwards from the bottom of the image; Vulkan samples row 0 at the top.
      const std::size_t t = static_cast<std::size_t>(corner.texcoord_index);
      vertex.texcoord = {attrib_.texcoords[2 * t], 1.0f - attrib_.texcoords[2 * t + 1]};
    }
    if (useColors_)
      vertex.color =
          packColor(attrib_.colors[3 * p], attrib_.colors[3 * p + 1], attrib_.colors[3 * p + 2]);
    vertex.material = material;
    mesh.vertices.push_back(vertex);
    hasNormal.push_back(corner.normal_index >= 0);
  }

  // tinyobj's "colors" are filled with 1 for files without vertex colours.
  void decideColors() {
    useColors_ = attrib_.colors.size() == attrib_.vertices.size();
    if (!useColors_) return;
    useColors_ = false;
    for (const float channel : attrib_.colors)
      if (channel != 1.0f) useColors_ = true;
  }

  Mesh mesh;
  std::vector<bool> hasNormal;

 private:
  const std::filesystem::path& path_;
  const tinyobj::attrib_t& attrib_;
  std::unordered_map<CornerKey, std::uint32_t, CornerHash> vertexOf_;
  bool useColors_ = false;
};

// Keeps the materials some triangle uses (a library may define hundreds; the scene holds at
// most MAX_MATERIALS), in .mtl order, the default material last. Vertex indices follow.
// `sources` is the .mtl's materials; index sources.size() stands for the default material.
void keepUsedMaterials(const std::vector<tinyobj::material_t>& sources, Mesh& mesh,
                       LoadedModel& model, std::vector<const tinyobj::material_t*>& keptSources) {
  constexpr std::uint32_t kUnused = ~0u;
  std::vector<std::uint32_t> remap(sources.size() + 1, kUnused);
  for (const Vertex& vertex : mesh.vertices) remap[vertex.material] = 0;
  for (std::size_t i = 0; i < remap.size(); ++i) {
    if (remap[i] == kUnused) continue;
    remap[i] = static_cast<std::uint32_t>(model.materials.size());
    const bool isDefault = i == sources.size();
    model.materials.push_back(isDefault ? defaultMaterial() : convertMaterial(sources[i]));
    keptSources.push_back(isDefault ? nullptr : &sources[i]);
  }
  for (Vertex& vertex : mesh.vertices) vertex.material = remap[vertex.material];
}

// Loads the kept materials' map_Kd images, one Texture per distinct file; an unreadable image
// is a warning and the material is drawn untextured.
void loadTextures(const std::filesystem::path& path,
                  const std::vector<const tinyobj::material_t*>& sources, LoadedModel& model) {
  std::map<std::string, std::int32_t> textureOf;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (sources[i] == nullptr || sources[i]->diffuse_texname.empty()) continue;
    const std::string& name = sources[i]->diffuse_texname;
    auto found = textureOf.find(name);
    if (found == textureOf.end()) {
      std::int32_t index = -1;
      try {
        Texture texture;
        texture.name = name;
        texture.image = readImage(path.parent_path() / name);
        if (sources[i]->diffuse_texopt.clamp)
          texture.wrapU = texture.wrapV = TextureWrap::ClampToEdge;
        index = static_cast<std::int32_t>(model.textures.size());
        model.textures.push_back(std::move(texture));
      } catch (const Error& error) {
        model.warnings.push_back(path.string() + ": material '" + sources[i]->name + "': map_Kd '" +
                                 name + "' is drawn without its texture (" + error.what() + ")");
      }
      found = textureOf.emplace(name, index).first;
    }
    model.materials[i].texture(MaterialTexture::BaseColor).texture = found->second;
  }
}

// Turns tinyobj's warnings into at most one line per kind; index problems become errors.
void translateWarnings(const std::filesystem::path& path, const std::string& text,
                       LoadedModel& model) {
  const std::string where = path.string() + ": ";
  std::vector<std::string> missingLibraries;
  bool libraryFailed = false;
  std::size_t shortFaces = 0;
  std::set<std::string> seen;
  std::vector<std::string> others;
  for (const std::string& line : messageLines(text)) {
    // Out-of-range indices of kept faces are refused with their number by addCorner; a quad
    // with one is dropped by tinyobj, which only says so here.
    if (contains(line, "out of bounds")) continue;
    if (contains(line, "invalid vertex index"))
      throw Error(where + "a face refers to a vertex the file does not define");
    if (contains(line, "Material file [")) {
      const std::size_t open = line.find('[') + 1;
      const std::size_t close = line.find(']', open);
      std::string name = line.substr(open, close == std::string::npos ? close : close - open);
      name.erase(0, name.find_first_not_of(' '));
      name.erase(name.find_last_not_of(' ') + 1);
      missingLibraries.push_back(name);
    } else if (contains(line, "Failed to load material file")) {
      libraryFailed = true;
    } else if (contains(line, "Degenerated face")) {
      ++shortFaces;
    } else if (seen.insert(line).second) {
      others.push_back(line);
    }
  }
  if (!missingLibraries.empty()) {
    std::string names;
    for (const std::string& name : missingLibraries)
      names += (names.empty() ? "'" : ", '") + name + "'";
    model.warnings.push_back(where + "material library " + names + " not found beside the file" +
                             (libraryFailed ? "; using the default material" : ""));
  }
  if (shortFaces > 0)
    model.warnings.push_back(where + "skipped " + std::to_string(shortFaces) +
                             " face(s) with fewer than 3 vertices");
  for (const std::string& line : others) {
    // Every usemtl names an unknown material when the library itself is missing.
    if (libraryFailed && contains(line, "not found in .mtl")) continue;
    model.warnings.push_back(
        where + line +
        (contains(line, "not found in .mtl") ? "; its faces use the default material" : ""));
  }
}

LoadedModel readObj(const std::filesystem::path& path) {
  const std::string where = path.string() + ": ";
  std::error_code ignored;
  if (!std::filesystem::exists(path, ignored)) throw Error(where + "no such file");
  if (std::filesystem::is_directory(path, ignored)) throw Error(where + "is a folder, not a file");
  if (!std::ifstream(path)) throw Error(where + "cannot be opened for reading");
  checkNumbers(path);

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = true;
  // tinyobj splits the search path at ':' (a folder whose name has one is not searched).
  const std::filesystem::path folder = path.parent_path();
  config.mtl_search_path = folder.empty() ? std::string(".") : folder.string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path.string(), config)) {
    const std::string message = oneLine(reader.Error());
    throw Error(where + (message.empty() ? "cannot be parsed as OBJ" : message));
  }

  LoadedModel model;
  model.name = path.stem().string();

  // Faces index the .mtl's materials; sourceCount stands for the default material.
  const std::vector<tinyobj::material_t>& sourceMaterials = reader.GetMaterials();
  const auto sourceCount = static_cast<std::uint32_t>(sourceMaterials.size());

  ObjBuilder builder(path, reader);
  builder.mesh.name = model.name;
  builder.decideColors();
  std::size_t lines = 0;
  std::size_t points = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    lines += shape.lines.num_line_vertices.size();
    points += shape.points.indices.size();
    const tinyobj::mesh_t& faces = shape.mesh;
    std::size_t offset = 0;
    for (std::size_t face = 0; face < faces.num_face_vertices.size(); ++face) {
      const std::size_t count = faces.num_face_vertices[face];
      if (offset + count > faces.indices.size()) builder.fail("tinyobj returned a truncated face");
      const int id = face < faces.material_ids.size() ? faces.material_ids[face] : -1;
      const bool known = id >= 0 && static_cast<std::uint32_t>(id) < sourceCount;
      const std::uint32_t material = known ? static_cast<std::uint32_t>(id) : sourceCount;
      // triangulate = true gives triangles; fan anything else rather than trust it.
      for (std::size_t k = 1; k + 1 < count; ++k) {
        builder.addCorner(faces.indices[offset], material);
        builder.addCorner(faces.indices[offset + k], material);
        builder.addCorner(faces.indices[offset + k + 1], material);
      }
      offset += count;
    }
  }
  translateWarnings(path, reader.Warning() + reader.Error(), model);
  if (lines > 0 || points > 0)
    model.warnings.push_back(where + "skipped " + std::to_string(lines) + " line(s) (l) and " +
                             std::to_string(points) + " point(s) (p): only faces are drawn");

  Mesh& mesh = builder.mesh;
  MeshRepairs repairs;
  try {
    repairs = validateMesh(mesh, sourceCount + 1);
  } catch (const Error& error) {
    throw Error(where + error.what());
  }
  if (repairs.degenerateTrianglesRemoved > 0)
    model.warnings.push_back(where + "removed " +
                             std::to_string(repairs.degenerateTrianglesRemoved) +
                             " degenerate (zero-area) triangle(s)");
  if (mesh.indices.empty()) throw Error(where + "no triangles to draw");
  removeUnusedVertices(mesh, builder.hasNormal);
  std::vector<const tinyobj::material_t*> keptSources;
  keepUsedMaterials(sourceMaterials, mesh, model, keptSources);
  loadTextures(path, keptSources, model);

  // Normals: keep the file's, generate smooth ones only where a corner has none.
  std::size_t missing = 0;
  for (const bool has : builder.hasNormal) missing += has ? 0 : 1;
  if (missing > 0) {
    Mesh smooth = mesh;
    generateSmoothNormals(smooth);
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      if (!builder.hasNormal[i]) mesh.vertices[i].normal = smooth.vertices[i].normal;
    model.warnings.push_back(
        where + (missing == mesh.vertices.size()
                     ? std::string("no normals (vn); generated smooth normals")
                     : std::to_string(missing) + " of " + std::to_string(mesh.vertices.size()) +
                           " vertices have no normal (vn); generated smooth normals for them"));
  }
  std::size_t zeroNormals = 0;
  for (const Vertex& vertex : mesh.vertices)
    zeroNormals += glm::dot(vertex.normal, vertex.normal) > 1e-24f ? 0 : 1;
  if (zeroNormals > 0)
    model.warnings.push_back(where + std::to_string(zeroNormals) +
                             " normal(s) of zero length replaced by face normals");
  normalizeNormals(mesh);

  model.meshes.push_back(std::move(mesh));
  model.objects.push_back(SceneObject{.mesh = 0, .transform = glm::mat4(1.0f)});
  return model;
}

}  // namespace

LoadedModel loadObj(const std::filesystem::path& path) {
  try {
    return readObj(path);
  } catch (const std::bad_alloc&) {
    throw modelFileOutOfMemory(path);
  }
}

}  // namespace celvk

// glTF materials, textures and samplers turned into the paper's materials and celvk
// Textures, converted on first use by a drawn primitive so that unused ones cost nothing
// and cannot fail the file. The metallic-roughness mapping is documented in the .cpp.
// Private to the glTF loader; errors are celvk::Error without the file name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <tiny_gltf.h>

#include "io/gltf_images.h"
#include "io/model_file.h"

namespace celvk::gltf {

// The paper's material for a glTF material, without its texture (pure: no indices checked).
Material mapMaterial(const tinygltf::Material& material);

class MaterialConverter {
 public:
  // Appends to `out.materials`, `out.textures` and `out.warnings` (warnings without the path).
  MaterialConverter(const tinygltf::Model& model, const ImageDecoder& images, LoadedModel& out)
      : model_(model), images_(images), out_(out) {}

  // The index into out.materials of glTF material `index`; -1 gives defaultMaterial(),
  // added once. Throws when the index does not exist or MAX_MATERIALS would be exceeded.
  std::uint32_t material(int index);

  // The TEXCOORD_n set the base colour texture of glTF material `index` reads (0 by default;
  // KHR_texture_transform's texCoord overrides the textureInfo's).
  int texcoordSet(int index) const;

  // The base colour texture's KHR_texture_transform of glTF material `index`: the matrix
  // the specification composes, translation * rotation * scale, for (u, v, 1); identity
  // without one. The texture coordinates are transformed with it as they are read: the base
  // colour texture is the one texture a material samples, so the vertex's coordinates serve
  // it alone. Throws celvk::Error naming the material for a malformed value.
  glm::mat3 texcoordTransform(int index) const;

  // Whether glTF material `index` (-1: the default material) is alphaMode OPAQUE (the
  // default): then every alpha is ignored and the output opaque (glTF 2.0, 3.9.4), so its
  // material alpha is 1, its base colour texture a copy with alpha 255, and the primitives
  // using it read COLOR_0's alpha as 1. MASK and BLEND keep their alpha.
  bool opaque(int index) const;

  std::size_t count() const { return out_.materials.size(); }

 private:
  // Index into out.textures, -1 when it has no pixels; `opaque`: the copy with alpha 255.
  std::int32_t texture(int index, bool opaque);
  std::uint32_t append(Material material);
  // VRMC_materials_mtoon into `converted`, and the model's one line on what is ignored.
  void readMToonOf(int index, const tinygltf::Material& source, Material& converted);

  const tinygltf::Model& model_;
  const ImageDecoder& images_;
  LoadedModel& out_;
  std::map<int, std::uint32_t> materials_;  // glTF material -> out index
  // (image, sampler, opaque) -> out index
  std::map<std::tuple<int, int, bool>, std::int32_t> textures_;
  std::set<std::string> mtoonUnsupported_;  // MToon properties the model uses, not drawn
  int mtoonWarning_ = -1;                   // its line in out_.warnings, -1 before one
};

}  // namespace celvk::gltf

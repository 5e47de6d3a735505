// glTF metallic-roughness materials mapped onto the paper's Phong material, and their
// textures (base colour, emissive, MToon's) with their samplers and transforms. Textures are
// shared: one Texture per (image, sampler) pair however many glTF textures and materials name it.
#include "engine/io/gltf_materials.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "engine/core/check.h"
#include "engine/io/gltf_mtoon.h"

namespace celvk::gltf {
namespace {

// The mapping from glTF metallic-roughness to the paper's material.
//
// With b = baseColorFactor, m = metallicFactor, r = roughnessFactor (all clamped to 0..1):
//   diffuse   = b.rgb
//   alpha     = b.a
//   ambient   = kAmbientFraction * b.rgb                              (0.2)
//   f0        = ((ior - 1) / (ior + 1))^2                             (0.04 at ior 1.5)
//   dielectric = specularFactor * min(f0 * specularColorFactor, 1)    (KHR_materials_specular)
//   specular  = mix(dielectric, b.rgb, m) * (1 - r)
//   shininess = clamp(2 / a^4 - 2, 1, 256) with a = max(r, 0.05)
//
// Why: diffuse is not darkened for metals as a PBR renderer would, because the cel shader
// draws only diffuse: a metal would turn black and lose its bands. The specular colour is
// glTF's F0 (the reflectance at normal incidence: dielectrics 4 % grey, metals their base
// colour) dimmed by roughness, since a rough surface spreads its highlight until none is
// left. The exponent is the usual Blinn-Phong equivalent of a microfacet distribution of
// width alpha = r^2 (n = 2 / alpha^2 - 2); 256 caps mirror-like surfaces, whose exponent
// would otherwise alias to single pixels. ior (KHR_materials_ior) and
// specularFactor / specularColorFactor (KHR_materials_specular, both 1 without it) act on the
// dielectric part only, as in those extensions; metals keep their base colour.
constexpr float kAmbientFraction = 0.2f;
constexpr float kMinRoughness = 0.05f;
constexpr float kMaxShininess = 256.0f;

float unit(double value) {
  return std::isfinite(value) ? static_cast<float>(std::clamp(value, 0.0, 1.0)) : 0.0f;
}

// A number member of a JSON object value, or `fallback`.
double number(const tinygltf::Value& object, const char* key, double fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const tinygltf::Value& value = object.Get(key);
  return value.IsNumber() && std::isfinite(value.GetNumberAsDouble()) ? value.GetNumberAsDouble()
                                                                      : fallback;
}

glm::vec3 colourOr(const tinygltf::Value& object, const char* key, glm::vec3 fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const tinygltf::Value& value = object.Get(key);
  if (!value.IsArray() || value.ArrayLen() != 3) return fallback;
  glm::vec3 result(0.0f);
  for (int i = 0; i < 3; ++i) {
    const tinygltf::Value& channel = value.Get(i);
    if (!channel.IsNumber()) return fallback;
    result[i] = static_cast<float>(std::max(channel.GetNumberAsDouble(), 0.0));
    if (!std::isfinite(result[i])) return fallback;
  }
  return result;
}

const tinygltf::Value& extension(const tinygltf::Material& material, const char* name) {
  static const tinygltf::Value kNone;
  const auto found = material.extensions.find(name);
  return found == material.extensions.end() ? kNone : found->second;
}

TextureFilter filter(int glFilter, const char* which, int sampler) {
  switch (glFilter) {
    case -1:                              // undefined: the renderer's choice
    case TINYGLTF_TEXTURE_FILTER_LINEAR:  // 9729
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
      return TextureFilter::Linear;
    case TINYGLTF_TEXTURE_FILTER_NEAREST:  // 9728
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
      return TextureFilter::Nearest;
    default:
      throw Error("sampler " + std::to_string(sampler) + " has an invalid " + which + " " +
                  std::to_string(glFilter));
  }
}

// The mip levels a minification filter reads (its validity is filter()'s to check).
TextureMipmap mipmap(int glMinFilter) {
  switch (glMinFilter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
      return TextureMipmap::None;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
      return TextureMipmap::Nearest;
    default:  // *_MIPMAP_LINEAR, and undefined: the renderer's choice, trilinear
      return TextureMipmap::Linear;
  }
}

TextureWrap wrap(int glWrap, const char* which, int sampler) {
  switch (glWrap) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT:  // 10497
      return TextureWrap::Repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:  // 33071
      return TextureWrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:  // 33648
      return TextureWrap::MirroredRepeat;
    default:
      throw Error("sampler " + std::to_string(sampler) + " has an invalid " + which + " " +
                  std::to_string(glWrap));
  }
}

}  // namespace

namespace {

constexpr const char* kTextureTransform = "KHR_texture_transform";

// `key` of a transform as `size` finite numbers, or `fallback` when absent.
glm::vec2 transformNumbers(const tinygltf::Value& transform, const char* key, int size,
                           glm::vec2 fallback, const std::string& where) {
  if (!transform.Has(key)) return fallback;
  const tinygltf::Value& value = transform.Get(key);
  auto finite = [](const tinygltf::Value& v) {
    return v.IsNumber() && std::isfinite(v.GetNumberAsDouble());
  };
  if (size == 1) {
    if (!finite(value)) throw Error(where + "." + key + ": expected a finite number");
    return glm::vec2(static_cast<float>(value.GetNumberAsDouble()), 0.0f);
  }
  if (!value.IsArray() || value.ArrayLen() != std::size_t(size))
    throw Error(where + "." + key + ": expected an array of " + std::to_string(size) + " numbers");
  glm::vec2 result(0.0f);
  for (int i = 0; i < size; ++i) {
    if (!finite(value.Get(i)))
      throw Error(where + "." + key + ": expected an array of " + std::to_string(size) +
                  " finite numbers");
    result[i] = static_cast<float>(value.Get(i).GetNumberAsDouble());
  }
  return result;
}

// A KHR_texture_transform object: the matrix the specification composes, translation *
// rotation * scale of (u, v, 1), and its texCoord (-1 when it has none). `where` names the
// extension in errors.
std::pair<glm::mat3, int> textureTransform(const tinygltf::Value& transform,
                                           const std::string& where) {
  if (!transform.IsObject()) throw Error(where + ": expected an object");
  const glm::vec2 offset = transformNumbers(transform, "offset", 2, glm::vec2(0.0f), where);
  const float rotation = transformNumbers(transform, "rotation", 1, glm::vec2(0.0f), where).x;
  const glm::vec2 scale = transformNumbers(transform, "scale", 2, glm::vec2(1.0f), where);
  int texCoord = -1;
  if (transform.Has("texCoord")) {
    const tinygltf::Value& set = transform.Get("texCoord");
    if (!set.IsInt() || set.GetNumberAsInt() < 0)
      throw Error(where + ".texCoord: expected a non-negative integer");
    texCoord = set.GetNumberAsInt();
  }
  // The rotation is u' = cos u + sin v, v' = -sin u + cos v: what the extension's example
  // ("offset [0, 1], rotation pi/2, scale 0.5: the lower left quadrant") and
  // TextureTransformTest's markers need. Its GLSL snippet, read column-major as GLSL does,
  // would turn the other way.
  const float c = std::cos(rotation), s = std::sin(rotation);
  const glm::mat3 translation(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, offset.x, offset.y, 1.0f);
  const glm::mat3 turn(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
  const glm::mat3 scaling(scale.x, 0.0f, 0.0f, 0.0f, scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
  return {translation * turn * scaling, texCoord};
}

const tinygltf::Value* transformOf(const tinygltf::ExtensionMap& extensions) {
  const auto found = extensions.find(kTextureTransform);
  return found == extensions.end() ? nullptr : &found->second;
}

// An MToon textureInfo (a JSON object: index, texCoord, extensions), checked as tinygltf
// checks the core ones.
TextureReference mtoonReference(const tinygltf::Value& mtoon, const char* key,
                                const std::string& material) {
  TextureReference reference;
  reference.where = material + " " + kMToonExtension + "." + key;
  if (!mtoon.IsObject() || !mtoon.Has(key)) return reference;
  const tinygltf::Value& info = mtoon.Get(key);
  if (!info.IsObject()) throw Error(reference.where + ": expected an object");
  const tinygltf::Value& index = info.Get("index");
  if (!index.IsInt() || index.GetNumberAsInt() < 0)
    throw Error(reference.where + ".index: expected a non-negative integer");
  reference.index = index.GetNumberAsInt();
  if (info.Has("texCoord")) {
    const tinygltf::Value& set = info.Get("texCoord");
    if (!set.IsInt() || set.GetNumberAsInt() < 0)
      throw Error(reference.where + ".texCoord: expected a non-negative integer");
    reference.texCoord = set.GetNumberAsInt();
  }
  const tinygltf::Value& extensions = info.Get("extensions");
  if (extensions.IsObject() && extensions.Has(kTextureTransform))
    reference.transform = &extensions.Get(kTextureTransform);
  return reference;
}

}  // namespace

Material mapMaterial(const tinygltf::Material& source) {
  const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
  glm::vec4 base(1.0f);
  if (pbr.baseColorFactor.size() == 4)
    for (int i = 0; i < 4; ++i) base[i] = unit(pbr.baseColorFactor[static_cast<std::size_t>(i)]);
  const float metallic = unit(pbr.metallicFactor);
  const float roughness = unit(pbr.roughnessFactor);

  const double ior =
      std::clamp(number(extension(source, "KHR_materials_ior"), "ior", 1.5), 1.0, 10.0);
  const float f0 = static_cast<float>(std::pow((ior - 1.0) / (ior + 1.0), 2.0));
  const tinygltf::Value& specularExtension = extension(source, "KHR_materials_specular");
  const float specularFactor = unit(number(specularExtension, "specularFactor", 1.0));
  const glm::vec3 specularColour = colourOr(specularExtension, "specularColorFactor", glm::vec3(1));
  const glm::vec3 dielectric = specularFactor * glm::min(f0 * specularColour, glm::vec3(1.0f));

  Material material;
  material.name = source.name;
  material.diffuse = glm::vec3(base);
  material.alpha = base.a;
  material.ambient = kAmbientFraction * material.diffuse;
  material.specular = glm::mix(dielectric, glm::vec3(base), metallic) * (1.0f - roughness);
  const float a = std::max(roughness, kMinRoughness);
  material.shininess = std::clamp(2.0f / (a * a * a * a) - 2.0f, 1.0f, kMaxShininess);
  material.doubleSided = source.doubleSided;
  material.unlit = source.extensions.contains("KHR_materials_unlit");
  if (source.emissiveFactor.size() == 3) {
    const double strength = std::max(
        number(extension(source, "KHR_materials_emissive_strength"), "emissiveStrength", 1.0), 0.0);
    for (int i = 0; i < 3; ++i) {
      const double value = source.emissiveFactor[static_cast<std::size_t>(i)] * strength;
      material.emissive[i] = std::isfinite(value) ? static_cast<float>(std::max(value, 0.0)) : 0.0f;
    }
  }
  return material;
}

std::uint32_t MaterialConverter::append(Material material) {
  if (out_.materials.size() >= MAX_MATERIALS)
    throw Error("needs more than the " + std::to_string(MAX_MATERIALS) +
                " materials a scene may have");
  out_.materials.push_back(std::move(material));
  return static_cast<std::uint32_t>(out_.materials.size() - 1);
}

std::uint32_t MaterialConverter::material(int index) {
  if (const auto found = materials_.find(index); found != materials_.end()) return found->second;
  if (index != -1 && (index < 0 || static_cast<std::size_t>(index) >= model_.materials.size()))
    throw Error("material " + std::to_string(index) + " does not exist (" +
                std::to_string(model_.materials.size()) + " materials)");
  Material converted = defaultMaterial();
  if (index >= 0) {
    const tinygltf::Material& source = model_.materials[static_cast<std::size_t>(index)];
    converted = mapMaterial(source);
    if (converted.name.empty()) converted.name = "material " + std::to_string(index);
    const bool opaqueMaterial = opaque(index);
    if (opaqueMaterial) converted.alpha = 1.0f;
    converted.blend = source.alphaMode == "BLEND";
    if (source.alphaMode == "MASK") {
      if (!std::isfinite(source.alphaCutoff) || source.alphaCutoff < 0.0)
        throw Error("material " + std::to_string(index) + " has the alphaCutoff " +
                    std::to_string(source.alphaCutoff) + " (must be a number >= 0)");
      converted.alphaCutoff = static_cast<float>(source.alphaCutoff);
    }
    const std::string name = "material " + std::to_string(index);
    std::array<int, 2> sets{-1, -1};
    const auto core = [&](const tinygltf::TextureInfo& info, const char* key) {
      return TextureReference{.index = info.index,
                              .texCoord = std::max(info.texCoord, 0),
                              .transform = transformOf(info.extensions),
                              .where = name + " " + key};
    };
    bindTexture(core(source.pbrMetallicRoughness.baseColorTexture, "baseColorTexture"),
                MaterialTexture::BaseColor, opaqueMaterial, true, converted, sets);
    bindTexture(core(source.emissiveTexture, "emissiveTexture"), MaterialTexture::Emissive,
                opaqueMaterial, true, converted, sets);
    if (source.extensions.contains(kMToonExtension)) {
      readMToonOf(index, source, converted);
      const tinygltf::Value& mtoon = source.extensions.at(kMToonExtension);
      for (const MToonTexture& texture : kMToonTextures)
        bindTexture(mtoonReference(mtoon, texture.key, name), texture.slot,
                    texture.srgb && opaqueMaterial, texture.srgb, converted, sets);
    }
    // Without a texture on it, TEXCOORD_0 is still read: a scene file may texture it later.
    if (sets[0] < 0) sets[0] = 0;
    texcoordSets_[index] = sets;
  }
  const std::uint32_t slot = append(std::move(converted));
  materials_[index] = slot;
  return slot;
}

void MaterialConverter::readMToonOf(int index, const tinygltf::Material& source,
                                    Material& converted) {
  const std::size_t before = mtoonUnsupported_.size();
  try {
    readMToon(source.extensions.at(kMToonExtension), converted, mtoonUnsupported_);
  } catch (const Error& error) {
    throw Error("material " + std::to_string(index) + ": " + error.what());
  }
  if (mtoonUnsupported_.size() == before) return;
  // One line for the whole model, rewritten as more materials add to it.
  std::string line = std::string(kMToonExtension) + ": not implemented, ignored:";
  for (const std::string& name : mtoonUnsupported_) line += " " + name;
  line += " (docs/rendering.md \"MToon\")";
  if (mtoonWarning_ < 0) {
    mtoonWarning_ = static_cast<int>(out_.warnings.size());
    out_.warnings.push_back(line);
  } else {
    out_.warnings[static_cast<std::size_t>(mtoonWarning_)] = line;
  }
}

std::array<int, 2> MaterialConverter::texcoordSets(int index) const {
  const auto found = texcoordSets_.find(index);
  return found == texcoordSets_.end() ? std::array<int, 2>{0, -1} : found->second;
}

void MaterialConverter::bindTexture(const TextureReference& reference, MaterialTexture slot,
                                    bool opaque, bool srgb, Material& converted,
                                    std::array<int, 2>& sets) {
  if (reference.index < 0) return;
  TextureBinding binding;
  int set = reference.texCoord;
  if (reference.transform) {
    const auto [transform, texCoord] =
        textureTransform(*reference.transform, reference.where + " " + kTextureTransform);
    binding.transform = transform;
    if (texCoord >= 0) set = texCoord;
  }
  binding.texture = texture(reference.index, opaque, srgb);
  if (binding.texture < 0) return;
  if (sets[0] < 0 || sets[0] == set) {
    sets[0] = set;
    binding.texcoord = 0;
  } else if (sets[1] < 0 || sets[1] == set) {
    sets[1] = set;
    binding.texcoord = 1;
  } else {
    out_.warnings.push_back(reference.where + " reads TEXCOORD_" + std::to_string(set) +
                            ", a third set (a vertex holds two); drawn with TEXCOORD_" +
                            std::to_string(sets[0]));
    binding.texcoord = 0;
  }
  converted.texture(slot) = binding;
}

bool MaterialConverter::opaque(int index) const {
  if (index < 0 || static_cast<std::size_t>(index) >= model_.materials.size()) return true;
  const std::string& mode = model_.materials[static_cast<std::size_t>(index)].alphaMode;
  return mode.empty() || mode == "OPAQUE";
}

std::int32_t MaterialConverter::texture(int index, bool opaque, bool srgb) {
  if (static_cast<std::size_t>(index) >= model_.textures.size())
    throw Error("texture " + std::to_string(index) + " does not exist (" +
                std::to_string(model_.textures.size()) + " textures)");
  const tinygltf::Texture& source = model_.textures[static_cast<std::size_t>(index)];
  const std::string name = "texture " + std::to_string(index);
  if (source.source < 0) {
    out_.warnings.push_back(name + " has no PNG or JPEG image; drawn without it");
    return -1;
  }
  if (static_cast<std::size_t>(source.source) >= model_.images.size())
    throw Error(name + " uses image " + std::to_string(source.source) + ", which does not exist (" +
                std::to_string(model_.images.size()) + " images)");
  if (source.sampler < -1 || source.sampler >= static_cast<int>(model_.samplers.size()))
    throw Error(name + " uses sampler " + std::to_string(source.sampler) +
                ", which does not exist (" + std::to_string(model_.samplers.size()) + " samplers)");
  const auto key = std::make_tuple(source.source, source.sampler, opaque, srgb);
  if (const auto found = textures_.find(key); found != textures_.end()) return found->second;

  const tinygltf::Image& image = model_.images[static_cast<std::size_t>(source.source)];
  std::int32_t slot = -1;
  if (const auto failed = images_.failures.find(source.source); failed != images_.failures.end()) {
    if (failed->second.fatal) throw Error(failed->second.why);
    out_.warnings.push_back(failed->second.why + "; " + name + " is drawn without it");
  } else if (image.image.empty()) {
    out_.warnings.push_back("image " + std::to_string(source.source) +
                            (image.uri.empty() ? "" : " (" + image.uri + ")") +
                            " could not be read; " + name + " is drawn without it");
  } else {
    Texture texture;
    texture.name = !source.name.empty()  ? source.name
                   : !image.name.empty() ? image.name
                   : !image.uri.empty()  ? image.uri
                                         : name;
    texture.image = toRgba8(image, source.source);
    texture.srgb = srgb;
    if (opaque)
      for (std::size_t i = 3; i < texture.image.pixels.size(); i += 4)
        texture.image.pixels[i] = 255;
    if (source.sampler >= 0) {
      const tinygltf::Sampler& sampler = model_.samplers[static_cast<std::size_t>(source.sampler)];
      texture.magFilter = filter(sampler.magFilter, "magFilter", source.sampler);
      texture.minFilter = filter(sampler.minFilter, "minFilter", source.sampler);
      texture.mipmap = mipmap(sampler.minFilter);
      texture.wrapU = wrap(sampler.wrapS, "wrapS", source.sampler);
      texture.wrapV = wrap(sampler.wrapT, "wrapT", source.sampler);
    }
    out_.textures.push_back(std::move(texture));
    slot = static_cast<std::int32_t>(out_.textures.size() - 1);
  }
  textures_[key] = slot;
  return slot;
}

}  // namespace celvk::gltf

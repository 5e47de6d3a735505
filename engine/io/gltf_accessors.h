// glTF accessors read into plain arrays, with every bound checked here instead of trusted
// from tinygltf (which checks almost none): buffer views inside their buffer, elements
// inside their view (byteStride included), sparse substitution, normalized integers.
// Private to the glTF loader; errors are celvk::Error without the file name (loadGltf adds it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <tiny_gltf.h>

namespace celvk::gltf {

// The component types the attribute rules name, shorter.
inline constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
inline constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
inline constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
inline constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
inline constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// One accepted storage of an attribute: a component type and whether it is normalized.
struct Encoding {
  int componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  bool normalized = false;
};

// What an attribute may be stored as, from the glTF spec's attribute table.
struct AttributeRule {
  const char* name = "";   // for messages: "POSITION", "COLOR_0"
  std::vector<int> types;  // TINYGLTF_TYPE_VEC2 ...
  std::vector<Encoding> encodings;
};

// `count` elements of `components` floats each, row by row.
struct FloatArray {
  std::size_t count = 0;
  int components = 0;
  std::vector<float> values;

  float at(std::size_t element, int component) const {
    return values[element * static_cast<std::size_t>(components) + component];
  }
};

// The accessor at `index`, or an error naming `user` when the index is out of range.
const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index, const char* user);

// Reads accessor `index` as floats (normalized integers mapped to 0..1 or -1..1, others
// converted as they are) after checking its type and encoding against `rule`.
FloatArray readFloats(const tinygltf::Model& model, int index, const AttributeRule& rule);

// Reads a primitive's indices: SCALAR, unsigned byte, short or int, not normalized.
std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int index);

}  // namespace celvk::gltf

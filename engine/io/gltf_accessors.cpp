// Accessor reading for the glTF loader. Every read is preceded by a check that the bytes
// lie inside the buffer view and the view inside its buffer; sizes are bounded before any
// multiplication, so a hostile count or offset can neither overflow nor read out of bounds.
#include "engine/io/gltf_accessors.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "engine/core/check.h"
#include "engine/scene/mesh_processing.h"

namespace celvk::gltf {
namespace {

// No accessor of a drawable mesh can be longer than the longest index list we accept.
constexpr std::size_t kMaxAccessorCount = kMaxMeshIndices;
constexpr std::size_t kMaxByteStride = 252;  // the glTF spec's limit

// Bytes per component of the types glTF allows; 0 for INT and DOUBLE, which it does not.
std::size_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:  // float only: no column padding (byte and short matrices have)
      return 4;
    case TINYGLTF_TYPE_MAT4:  // inverse bind matrices, float only
      return 16;
    default:
      return 0;  // MAT3: no attribute we read is one
  }
}

std::string typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "type " + std::to_string(type);
  }
}

std::string componentTypeName(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    default:
      return "component type " + std::to_string(componentType);
  }
}

std::string encodingName(int componentType, bool normalized) {
  return (normalized ? "normalized " : "") + componentTypeName(componentType);
}

// [offset, offset + length) lies inside [0, size), without overflowing.
bool inside(std::size_t offset, std::size_t length, std::size_t size) {
  return offset <= size && length <= size - offset;
}

struct Span {
  const std::uint8_t* data = nullptr;  // null when count is 0
  std::size_t stride = 0;
};

// `count` elements of `elementSize` bytes starting `byteOffset` into buffer view
// `viewIndex`, `stride` apart: the view's byteStride when `useViewStride` and it has one,
// tightly packed otherwise. `count` must already be bounded by kMaxAccessorCount.
Span locate(const tinygltf::Model& model, int viewIndex, std::size_t byteOffset, std::size_t count,
            std::size_t elementSize, bool useViewStride, const std::string& what) {
  if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size())
    throw Error(what + " uses buffer view " + std::to_string(viewIndex) +
                ", which does not exist (" + std::to_string(model.bufferViews.size()) +
                " buffer views)");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(viewIndex)];
  const std::string viewName = "buffer view " + std::to_string(viewIndex);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    throw Error(viewName + " uses buffer " + std::to_string(view.buffer) +
                ", which does not exist (" + std::to_string(model.buffers.size()) + " buffers)");
  const std::size_t bufferSize = model.buffers[static_cast<std::size_t>(view.buffer)].data.size();
  if (!inside(view.byteOffset, view.byteLength, bufferSize))
    throw Error(viewName + " (" + std::to_string(view.byteLength) + " bytes at offset " +
                std::to_string(view.byteOffset) + ") lies outside buffer " +
                std::to_string(view.buffer) + " (" + std::to_string(bufferSize) + " bytes)");
  std::size_t stride = elementSize;
  if (useViewStride && view.byteStride != 0) {
    if (view.byteStride > kMaxByteStride)
      throw Error(viewName + " has byteStride " + std::to_string(view.byteStride) +
                  ", more than the " + std::to_string(kMaxByteStride) + " glTF allows");
    if (view.byteStride < elementSize)
      throw Error(viewName + " has byteStride " + std::to_string(view.byteStride) +
                  ", less than the " + std::to_string(elementSize) + "-byte elements of " + what);
    stride = view.byteStride;
  }
  if (count == 0) return {};
  // count <= 2^28 and stride <= 2^8: no overflow.
  const std::size_t extent = (count - 1) * stride + elementSize;
  if (!inside(byteOffset, extent, view.byteLength))
    throw Error(what + ": " + std::to_string(count) + " elements " + std::to_string(stride) +
                " bytes apart from offset " + std::to_string(byteOffset) + " run past the end of " +
                viewName + " (" + std::to_string(view.byteLength) + " bytes)");
  const std::uint8_t* base = model.buffers[static_cast<std::size_t>(view.buffer)].data.data();
  return {base + view.byteOffset + byteOffset, stride};
}

template <typename T>
T load(const std::uint8_t* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));  // glTF is little-endian, as every target of celvk
  return value;
}

// An unsigned integer component (indices, sparse indices).
std::uint32_t unsignedComponent(const std::uint8_t* bytes, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return load<std::uint8_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return load<std::uint16_t>(bytes);
    default:
      return load<std::uint32_t>(bytes);
  }
}

// A component as a float, normalized integers by the glTF spec's formulas.
float floatComponent(const std::uint8_t* bytes, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float v = load<std::int8_t>(bytes);
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const float v = load<std::uint8_t>(bytes);
      return normalized ? v / 255.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const float v = load<std::int16_t>(bytes);
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const float v = load<std::uint16_t>(bytes);
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      const double v = load<std::uint32_t>(bytes);
      return static_cast<float>(normalized ? v / 4294967295.0 : v);
    }
    default:
      return load<float>(bytes);
  }
}

// The accessor's elements, `components` each, decoded by `decode` from the bytes of one
// component: the buffer view's data (zeros without one), then the sparse substitutions.
template <typename T, typename Decode>
std::vector<T> gather(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                      const std::string& what, int components, Decode decode) {
  if (accessor.count > kMaxAccessorCount)
    throw Error(what + " has " + std::to_string(accessor.count) + " elements, more than the " +
                std::to_string(kMaxAccessorCount) + " allowed");
  const std::size_t size = componentSize(accessor.componentType);
  const std::size_t elementSize = size * static_cast<std::size_t>(components);
  const std::size_t perElement = static_cast<std::size_t>(components);
  // Bounds first, so that a hostile count costs no allocation.
  const Span span = accessor.bufferView >= 0
                        ? locate(model, accessor.bufferView, accessor.byteOffset, accessor.count,
                                 elementSize, true, what)
                        : Span{};
  std::vector<T> out(accessor.count * perElement, T{});
  if (span.data) {
    for (std::size_t i = 0; i < accessor.count; ++i)
      for (std::size_t c = 0; c < perElement; ++c)
        out[i * perElement + c] = decode(span.data + i * span.stride + c * size);
  }
  if (!accessor.sparse.isSparse) return out;

  const auto& sparse = accessor.sparse;
  if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > accessor.count)
    throw Error(what + ": sparse count " + std::to_string(sparse.count) + " is not in 1.." +
                std::to_string(accessor.count));
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    throw Error(what + ": negative sparse byteOffset");
  const int indexType = sparse.indices.componentType;
  if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    throw Error(what + ": sparse indices are " + componentTypeName(indexType) +
                ", not an unsigned integer type");
  const std::size_t n = static_cast<std::size_t>(sparse.count);
  const std::size_t indexSize = componentSize(indexType);
  // Sparse data is tightly packed: the spec forbids byteStride on these views.
  const Span indices =
      locate(model, sparse.indices.bufferView, static_cast<std::size_t>(sparse.indices.byteOffset),
             n, indexSize, false, what + " (sparse indices)");
  const Span values =
      locate(model, sparse.values.bufferView, static_cast<std::size_t>(sparse.values.byteOffset), n,
             elementSize, false, what + " (sparse values)");
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t target = unsignedComponent(indices.data + k * indexSize, indexType);
    if (target >= accessor.count)
      throw Error(what + ": sparse index " + std::to_string(target) + " is out of range (" +
                  std::to_string(accessor.count) + " elements)");
    for (std::size_t c = 0; c < perElement; ++c)
      out[target * perElement + c] = decode(values.data + k * elementSize + c * size);
  }
  return out;
}

std::string describe(const AttributeRule& rule) {
  std::string text;
  for (std::size_t i = 0; i < rule.types.size(); ++i)
    text += (i ? "/" : "") + typeName(rule.types[i]);
  text += " of ";
  for (std::size_t i = 0; i < rule.encodings.size(); ++i)
    text += (i ? ", " : "") +
            encodingName(rule.encodings[i].componentType, rule.encodings[i].normalized);
  return text;
}

}  // namespace

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index, const char* user) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    throw Error(std::string(user) + " uses accessor " + std::to_string(index) +
                ", which does not exist (" + std::to_string(model.accessors.size()) +
                " accessors)");
  return model.accessors[static_cast<std::size_t>(index)];
}

FloatArray readFloats(const tinygltf::Model& model, int index, const AttributeRule& rule) {
  const tinygltf::Accessor& accessor = accessorAt(model, index, rule.name);
  const std::string what = "accessor " + std::to_string(index) + " (" + rule.name + ")";
  const bool typeOk =
      std::find(rule.types.begin(), rule.types.end(), accessor.type) != rule.types.end();
  const bool encodingOk =
      std::any_of(rule.encodings.begin(), rule.encodings.end(), [&](const Encoding& e) {
        return e.componentType == accessor.componentType && e.normalized == accessor.normalized;
      });
  if (!typeOk || !encodingOk)
    throw Error(what + " is " + typeName(accessor.type) + " of " +
                encodingName(accessor.componentType, accessor.normalized) + "; " + rule.name +
                " must be " + describe(rule));
  FloatArray array;
  array.count = accessor.count;
  array.components = componentCount(accessor.type);
  const int componentType = accessor.componentType;
  const bool normalized = accessor.normalized;
  array.values = gather<float>(
      model, accessor, what, array.components,
      [&](const std::uint8_t* bytes) { return floatComponent(bytes, componentType, normalized); });
  return array;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = accessorAt(model, index, "indices");
  const std::string what = "accessor " + std::to_string(index) + " (indices)";
  const int componentType = accessor.componentType;
  if (accessor.type != TINYGLTF_TYPE_SCALAR || accessor.normalized ||
      (componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
       componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    throw Error(what + " is " + typeName(accessor.type) + " of " +
                encodingName(componentType, accessor.normalized) +
                "; indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  return gather<std::uint32_t>(model, accessor, what, 1, [&](const std::uint8_t* bytes) {
    return unsignedComponent(bytes, componentType);
  });
}

}  // namespace celvk::gltf

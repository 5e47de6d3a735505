// Images of a glTF file: the decoding callback tinygltf calls for each image, and the
// conversion of what it decoded to RGBA8. tinygltf decodes with its built-in stb_image
// (Debian's libtinygltf links libstb), returning RGBA at 8 or 16 bits per channel.
// Private to the glTF loader; errors are celvk::Error without the file name.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <tiny_gltf.h>

#include "engine/io/image_file.h"

namespace celvk::gltf {

// The largest texture side accepted (what every desktop Vulkan device supports).
inline constexpr std::uint32_t kMaxTextureSide = 16384;

struct ImageSize {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

// Width and height from a PNG's IHDR or a JPEG's SOF segment without decoding, so that a
// header claiming a huge image is refused before stb_image allocates its pixels; nothing for
// other formats or truncated headers (the size is then checked after decoding).
std::optional<ImageSize> peekImageSize(const std::uint8_t* bytes, std::size_t size);

// Why an image has no pixels after loading, by image index.
struct ImageFailure {
  bool fatal = false;  // too large: refuse the file when a material uses it
  std::string why;     // one line
};

// Passed to tinygltf as the image loader's user data. Unused images may fail without
// failing the file: a failure is recorded here and judged when a material uses the image.
struct ImageDecoder {
  const tinygltf::Model* model = nullptr;  // the model being loaded (buffers come first)
  std::map<int, ImageFailure> failures;

  void install(tinygltf::TinyGLTF& loader, const tinygltf::Model& target);
};

// The decoded image as RGBA8 (grey and grey-alpha expanded, 16 bits rounded to 8).
// Throws celvk::Error when its size or layout is inconsistent or too large.
RgbaImage toRgba8(const tinygltf::Image& image, int index);

}  // namespace celvk::gltf

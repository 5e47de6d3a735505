// The image callback for tinygltf and RGBA8 conversion. The callback checks what tinygltf
// does not: that an image's buffer view lies inside its buffer (tinygltf hands us a pointer
// into the buffer without checking), and that a PNG or JPEG is not too large before its
// pixels are allocated (stb_image would allocate up to 4 bytes x 2^24 x 2^24).
#include "engine/io/gltf_images.h"

#include <climits>
#include <cstring>
#include <optional>
#include <utility>

#include "engine/core/check.h"

namespace celvk::gltf {
namespace {

std::uint32_t bigEndian16(const std::uint8_t* b) {
  return static_cast<std::uint32_t>(b[0]) << 8 | b[1];
}

std::uint32_t bigEndian32(const std::uint8_t* b) {
  return bigEndian16(b) << 16 | bigEndian16(b + 2);
}

}  // namespace

std::optional<ImageSize> peekImageSize(const std::uint8_t* bytes, std::size_t size) {
  using Size = ImageSize;
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size >= 24 && std::memcmp(bytes, kPng, 8) == 0 && std::memcmp(bytes + 12, "IHDR", 4) == 0)
    return Size{bigEndian32(bytes + 16), bigEndian32(bytes + 20)};
  if (size < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) return std::nullopt;
  std::size_t at = 2;
  while (at + 4 <= size) {
    if (bytes[at] != 0xFF) return std::nullopt;
    const std::uint8_t marker = bytes[at + 1];
    if (marker == 0xFF) {  // fill byte
      at += 1;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // no length field
      at += 2;
      continue;
    }
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end, or scan before a frame
    const std::size_t length = bigEndian16(bytes + at + 2);
    if (length < 2) return std::nullopt;
    const bool startOfFrame =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (startOfFrame) {
      if (at + 9 > size) return std::nullopt;
      return Size{bigEndian16(bytes + at + 7), bigEndian16(bytes + at + 5)};
    }
    at += 2 + length;
  }
  return std::nullopt;
}

namespace {

std::string tooLarge(int index, std::uint32_t width, std::uint32_t height) {
  return "image " + std::to_string(index) + " is " + std::to_string(width) + "x" +
         std::to_string(height) + ", larger than the " + std::to_string(kMaxTextureSide) + "x" +
         std::to_string(kMaxTextureSide) + " allowed";
}

std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

bool decode(tinygltf::Image* image, const int index, std::string* err, std::string* warn,
            int requiredWidth, int requiredHeight, const unsigned char* bytes, int size,
            void* user) {
  ImageDecoder& decoder = *static_cast<ImageDecoder*>(user);
  if (image->bufferView >= 0) {
    // tinygltf has checked that the view and its buffer exist, not that the bytes fit.
    const tinygltf::BufferView& view =
        decoder.model->bufferViews[static_cast<std::size_t>(image->bufferView)];
    const std::size_t bufferSize =
        decoder.model->buffers[static_cast<std::size_t>(view.buffer)].data.size();
    if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset ||
        view.byteLength > static_cast<std::size_t>(INT_MAX)) {
      *err += "image " + std::to_string(index) + ": buffer view " +
              std::to_string(image->bufferView) + " lies outside buffer " +
              std::to_string(view.buffer);
      return false;
    }
  }
  if (bytes == nullptr || size <= 0) {
    decoder.failures[index] = {false, "image " + std::to_string(index) + " has no data"};
    return true;
  }
  if (const std::optional<ImageSize> peeked =
          peekImageSize(bytes, static_cast<std::size_t>(size))) {
    if (peeked->width > kMaxTextureSide || peeked->height > kMaxTextureSide) {
      decoder.failures[index] = {true, tooLarge(index, peeked->width, peeked->height)};
      return true;
    }
  }
  std::string decodeError;
  if (!tinygltf::LoadImageData(image, index, &decodeError, warn, requiredWidth, requiredHeight,
                               bytes, size, nullptr)) {
    decoder.failures[index] = {
        false, "image " + std::to_string(index) + " cannot be decoded: " + oneLine(decodeError)};
    image->image.clear();
    return true;
  }
  if (image->width > static_cast<int>(kMaxTextureSide) ||
      image->height > static_cast<int>(kMaxTextureSide)) {
    decoder.failures[index] = {true, tooLarge(index, static_cast<std::uint32_t>(image->width),
                                              static_cast<std::uint32_t>(image->height))};
    image->image.clear();
    image->image.shrink_to_fit();
  }
  return true;
}

}  // namespace

void ImageDecoder::install(tinygltf::TinyGLTF& loader, const tinygltf::Model& target) {
  model = &target;
  loader.SetImageLoader(&decode, this);
}

RgbaImage toRgba8(const tinygltf::Image& image, int index) {
  const std::string name = "image " + std::to_string(index);
  if (image.width <= 0 || image.height <= 0)
    throw Error(name + " has size " + std::to_string(image.width) + "x" +
                std::to_string(image.height));
  const auto width = static_cast<std::uint32_t>(image.width);
  const auto height = static_cast<std::uint32_t>(image.height);
  if (width > kMaxTextureSide || height > kMaxTextureSide)
    throw Error(tooLarge(index, width, height));
  const int channels = image.component;
  const int bytesPerChannel = image.bits == 16 ? 2 : 1;
  const bool typeOk =
      (image.bits == 8 && image.pixel_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) ||
      (image.bits == 16 && image.pixel_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (channels < 1 || channels > 4 || !typeOk)
    throw Error(name + " has " + std::to_string(channels) + " channels of " +
                std::to_string(image.bits) + " bits, not 1 to 4 channels of 8 or 16 bits");
  const std::size_t pixels = std::size_t(width) * height;  // at most 2^28
  const std::size_t stride = static_cast<std::size_t>(channels * bytesPerChannel);
  if (image.image.size() != pixels * stride)
    throw Error(name + " has " + std::to_string(image.image.size()) + " bytes of pixels, not " +
                std::to_string(pixels * stride));

  RgbaImage out;
  out.width = width;
  out.height = height;
  out.pixels.resize(pixels * 4);
  const std::uint8_t* in = image.image.data();
  // 16 bits to 8 with rounding: v / 257 maps 0..65535 exactly onto 0..255.
  auto channel = [&](std::size_t pixel, int c) -> std::uint8_t {
    const std::uint8_t* at = in + pixel * stride + static_cast<std::size_t>(c * bytesPerChannel);
    if (bytesPerChannel == 1) return *at;
    std::uint16_t value;
    std::memcpy(&value, at, 2);
    return static_cast<std::uint8_t>((value + 128u) / 257u);
  };
  for (std::size_t i = 0; i < pixels; ++i) {
    std::uint8_t* o = &out.pixels[i * 4];
    if (channels >= 3) {
      o[0] = channel(i, 0), o[1] = channel(i, 1), o[2] = channel(i, 2);
      o[3] = channels == 4 ? channel(i, 3) : 255;
    } else {  // grey, or grey and alpha
      o[0] = o[1] = o[2] = channel(i, 0);
      o[3] = channels == 2 ? channel(i, 1) : 255;
    }
  }
  return out;
}

}  // namespace celvk::gltf

// PNG output through libpng, encoded in memory and written by temporary file and rename.
// Input through stb_image (the decoder Debian's tinygltf links, already loaded for glTF
// textures): PNG, JPEG, BMP, TGA, GIF, PSD, HDR and PNM. Any other format goes to
// OpenImageIO, which is a module loaded the first time one is read (io/oiio_module.cpp):
// linked into the process, its 260 libraries cost every run 0.6 s and 130 MiB before main.
#include "engine/io/image_file.h"

#include <png.h>

#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "engine/core/atomic_file.h"
#include "engine/core/check.h"
#include "engine/core/file_bytes.h"
#include "engine/io/gltf_images.h"
#include "engine/io/oiio_library.h"

namespace celvk {
namespace {

struct PngWriteState {
  std::vector<unsigned char>* bytes;
  char error[256];
};

extern "C" void onPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngWriteState*>(png_get_error_ptr(png));
  std::snprintf(state->error, sizeof(state->error), "%s", message);
  png_longjmp(png, 1);
}

extern "C" void onPngWarning(png_structp, png_const_charp) {}

extern "C" void onPngWrite(png_structp png, png_bytep data, png_size_t length) {
  auto* state = static_cast<PngWriteState*>(png_get_io_ptr(png));
  bool grown = true;
  try {
    state->bytes->insert(state->bytes->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    grown = false;
  }
  if (!grown) png_error(png, "out of memory for the encoded image");
}

extern "C" void onPngFlush(png_structp) {}

// libpng reports errors by longjmp: this frame holds nothing with a destructor, so the
// jump skips none (the vectors live in the caller).
bool encodePng(png_structp png, png_infop info, const RgbaImage& image, png_bytep* rows,
               PngWriteState* state) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, state, onPngWrite, onPngFlush);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Renders are flat bands and lines: level 6 with adaptive filters keeps them small at a
  // fraction of level 9's time.
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

// The format `bytes` start like, among those stb_image reads by signature; null for others
// (TGA has none).
const char* stbFormat(std::string_view bytes) {
  const auto startsWith = [&](std::string_view magic) {
    return bytes.substr(0, magic.size()) == magic;
  };
  if (startsWith("\x89PNG\r\n\x1a\n")) return "PNG";
  if (startsWith("\xff\xd8\xff")) return "JPEG";
  if (startsWith("BM")) return "BMP";
  if (startsWith("GIF87a") || startsWith("GIF89a")) return "GIF";
  if (startsWith("8BPS")) return "PSD";
  if (startsWith("#?RADIANCE") || startsWith("#?RGBE")) return "HDR";
  return nullptr;
}

RgbaImage readWithOpenImageIO(const std::filesystem::path& path) {
  const OiioLibrary& module = oiioLibrary();
  if (!module.loaded()) throw Error("cannot read image " + path.string() + ": " + module.why);
  Rgba8Result result{};
  module.readRgba8(path.c_str(), &result);
  if (result.error[0] != '\0') {
    module.freeRgba8(&result);
    throw Error("cannot read image " + path.string() + ": " + result.error);
  }
  RgbaImage image;
  image.width = result.width;
  image.height = result.height;
  try {
    image.pixels.assign(result.pixels,
                        result.pixels + std::size_t(result.width) * result.height * 4);
  } catch (...) {
    module.freeRgba8(&result);
    throw;
  }
  module.freeRgba8(&result);
  return image;
}

}  // namespace

void writePng(const std::filesystem::path& path, const RgbaImage& image) {
  auto fail = [&](const std::string& why) {
    throw Error("cannot write " + path.string() + ": " + why);
  };
  if (image.width == 0 || image.height == 0 ||
      image.pixels.size() != std::size_t(image.width) * image.height * 4)
    fail("the image is empty or its pixels do not match its size");
  std::vector<unsigned char> bytes;
  std::vector<png_bytep> rows(image.height);
  for (std::uint32_t y = 0; y < image.height; ++y)
    rows[y] = const_cast<png_bytep>(&image.pixels[std::size_t(y) * image.width * 4]);
  PngWriteState state{.bytes = &bytes, .error = {}};
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) fail("libpng cannot start a PNG");
  png_infop info = png_create_info_struct(png);
  const bool encoded = info && encodePng(png, info, image, rows.data(), &state);
  png_destroy_write_struct(&png, info ? &info : nullptr);
  if (!encoded) fail(state.error[0] ? state.error : "libpng cannot encode it");
  // writeFileAtomically checks every write: a full disk leaves no truncated file.
  writeFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

RgbaImage readImage(const std::filesystem::path& path) {
  const std::string bytes = readFileBytes(path, "image ");
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  if (bytes.empty()) throw Error("cannot read image " + path.string() + ": the file is empty");
  if (const std::optional<gltf::ImageSize> size = gltf::peekImageSize(data, bytes.size());
      size && (size->width > gltf::kMaxTextureSide || size->height > gltf::kMaxTextureSide))
    throw Error("cannot read image " + path.string() + ": it is " + std::to_string(size->width) +
                "x" + std::to_string(size->height) + ", larger than the " +
                std::to_string(gltf::kMaxTextureSide) + " pixels per side allowed");
  if (bytes.size() <= std::size_t(INT32_MAX)) {
    tinygltf::Image decoded;
    std::string error, warning;
    if (tinygltf::LoadImageData(&decoded, 0, &error, &warning, 0, 0, data,
                                static_cast<int>(bytes.size()), nullptr)) {
      try {
        return gltf::toRgba8(decoded, 0);
      } catch (const Error& bad) {
        throw Error("cannot read image " + path.string() + ": " + bad.what());
      }
    }
  }
  // A file that says it is one of stb_image's formats but did not decode is corrupt: said
  // as such, without loading OpenImageIO for a second opinion.
  if (const char* format = stbFormat(bytes))
    throw Error("cannot read image " + path.string() + ": not a valid " + format + " file");
  return readWithOpenImageIO(path);  // a format stb_image does not know
}

}  // namespace celvk

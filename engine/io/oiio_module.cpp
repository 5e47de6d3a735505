// OpenImageIO behind io/oiio_module.h's C interface: built as a module of its own
// (engine/CMakeLists.txt), loaded by io/image_file.cpp the first time it needs it.
#include "engine/io/oiio_module.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

void fail(Rgba8Result* result, const std::string& why) {
  std::string line = why;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  std::snprintf(result->error, sizeof(result->error), "%s", line.c_str());
}

// The largest side accepted, as for glTF textures (io/gltf_images.h).
constexpr int kMaxSide = 16384;

void read(const char* path, Rgba8Result* result) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  if (!input) {
    const std::string why = OIIO::geterror();
    return fail(result, why.empty() ? "not an image OpenImageIO can read" : why);
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    return fail(result, "empty image");
  if (spec.width > kMaxSide || spec.height > kMaxSide)
    return fail(result, "it is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                            ", larger than the " + std::to_string(kMaxSide) +
                            " pixels per side allowed");
  const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
  const int channels = spec.nchannels;
  std::vector<std::uint8_t> source(pixels * std::size_t(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, source.data())) {
    const std::string why = input->geterror();
    return fail(result, why.empty() ? "OpenImageIO cannot decode its pixels" : why);
  }
  auto* out = static_cast<std::uint8_t*>(std::malloc(pixels * 4));
  if (!out) return fail(result, "out of memory for its pixels");
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* in = &source[i * std::size_t(channels)];
    std::uint8_t* o = &out[i * 4];
    if (channels >= 3) {
      o[0] = in[0], o[1] = in[1], o[2] = in[2];
      o[3] = channels >= 4 ? in[3] : 255;
    } else {  // grey, or grey and alpha
      o[0] = o[1] = o[2] = in[0];
      o[3] = channels == 2 ? in[1] : 255;
    }
  }
  result->width = std::uint32_t(spec.width);
  result->height = std::uint32_t(spec.height);
  result->pixels = out;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void celvk_oiio_read_rgba8(const char* path,
                                                                             Rgba8Result* result) {
  *result = {};
  try {
    read(path, result);
  } catch (const std::exception& error) {
    fail(result, error.what());
  }
}

extern "C" __attribute__((visibility("default"))) void celvk_oiio_free_rgba8(Rgba8Result* result) {
  std::free(result->pixels);
  result->pixels = nullptr;
}

// OpenImageIO behind io/oiio_module.h's C interface: built as a module of its own
// (engine/CMakeLists.txt), loaded by io/image_file.cpp the first time it needs it.
#include "engine/io/oiio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

// `why` as one line into a caller's error buffer.
void writeLine(char* error, std::size_t size, const std::string& why) {
  std::string line = why;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  std::snprintf(error, size, "%s", line.c_str());
}

// For a result with an error field (Rgba8Result, AnimationResult).
template <typename Result>
void fail(Result* result, const std::string& why) {
  writeLine(result->error, sizeof(result->error), why);
}

// The largest side accepted, as for glTF textures (io/gltf_images.h).
constexpr int kMaxSide = 16384;

// At most this many bytes of frames are read back from one animation (an hour at 30 fps of
// 256x256 frames, or ten seconds of 4K).
constexpr std::size_t kMaxAnimationBytes = std::size_t(8) << 30;

// `pixels` pixels of `channels` 8-bit values as RGBA: grey expanded, alpha 255 when absent.
void expandToRgba8(const std::uint8_t* source, int channels, std::size_t pixels,
                   std::uint8_t* out) {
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
}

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
  expandToRgba8(source.data(), channels, pixels, out);
  result->width = std::uint32_t(spec.width);
  result->height = std::uint32_t(spec.height);
  result->pixels = out;
}

void readAnimation(const char* path, AnimationResult* result) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  if (!input) {
    const std::string why = OIIO::geterror();
    return fail(result, why.empty() ? "not an image OpenImageIO can read" : why);
  }
  const OIIO::ImageSpec first = input->spec();
  if (first.width <= 0 || first.height <= 0 || first.nchannels <= 0)
    return fail(result, "empty image");
  if (first.width > kMaxSide || first.height > kMaxSide)
    return fail(result, "it is " + std::to_string(first.width) + "x" +
                            std::to_string(first.height) + ", larger than the " +
                            std::to_string(kMaxSide) + " pixels per side allowed");
  const std::size_t framePixels = std::size_t(first.width) * std::size_t(first.height);
  std::vector<std::uint8_t> frames;
  std::vector<std::uint8_t> source;
  std::uint32_t count = 0;
  for (int subimage = 0; input->seek_subimage(subimage, 0); ++subimage) {
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width != first.width || spec.height != first.height)
      return fail(result, "frame " + std::to_string(subimage) + " is " +
                              std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                              ", not " + std::to_string(first.width) + "x" +
                              std::to_string(first.height) + " as the first");
    if ((frames.size() + framePixels * 4) > kMaxAnimationBytes)
      return fail(result, "its frames hold more than " + std::to_string(kMaxAnimationBytes >> 30) +
                              " GiB of pixels");
    const int channels = spec.nchannels;
    source.resize(framePixels * std::size_t(channels));
    if (!input->read_image(subimage, 0, 0, channels, OIIO::TypeDesc::UINT8, source.data())) {
      const std::string why = input->geterror();
      return fail(result, "frame " + std::to_string(subimage) + ": " +
                              (why.empty() ? "OpenImageIO cannot decode its pixels" : why));
    }
    frames.resize(frames.size() + framePixels * 4);
    expandToRgba8(source.data(), channels, framePixels, &frames[frames.size() - framePixels * 4]);
    ++count;
  }
  result->loopCount = first.get_int_attribute("oiio:LoopCount", -1);
  if (const OIIO::ParamValue* fps = first.find_attribute("FramesPerSecond");
      fps && fps->type() == OIIO::TypeRational) {
    const int* rational = static_cast<const int*>(fps->data());
    if (rational[0] > 0 && rational[1] > 0) {
      result->fpsNumerator = std::uint32_t(rational[0]);
      result->fpsDenominator = std::uint32_t(rational[1]);
    }
  }
  auto* out = static_cast<std::uint8_t*>(std::malloc(frames.size()));
  if (!out) return fail(result, "out of memory for its frames");
  std::memcpy(out, frames.data(), frames.size());
  result->width = std::uint32_t(first.width);
  result->height = std::uint32_t(first.height);
  result->frameCount = count;
  result->pixels = out;
}

// The GIF functions' error buffers are 512 bytes (io/oiio_module.h).
void failGif(char* error, const std::string& why) {
  writeLine(error, 512, why.empty() ? std::string("OpenImageIO's GIF writer failed") : why);
}

}  // namespace

// The GIF writer writes into `bytes` through an in-memory proxy: the engine writes the file
// whole (core/atomic_file.h), since OpenImageIO's writer does not check its writes.
struct GifEncoding {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy{bytes};
  std::unique_ptr<OIIO::ImageOutput> output;
  OIIO::ImageSpec spec;
  std::uint32_t frames = 0;
};

extern "C" __attribute__((visibility("default"))) GifEncoding* celvk_oiio_begin_gif(
    std::uint32_t width, std::uint32_t height, std::uint32_t delayCentiseconds, char* error) {
  try {
    auto gif = std::make_unique<GifEncoding>();
    gif->output = OIIO::ImageOutput::create("gif");
    if (!gif->output) {
      failGif(error, "OpenImageIO has no GIF writer: " + OIIO::geterror());
      return nullptr;
    }
    if (!gif->output->set_ioproxy(&gif->proxy)) {
      failGif(error, "OpenImageIO's GIF writer cannot write to memory");
      return nullptr;
    }
    gif->spec = OIIO::ImageSpec(int(width), int(height), 4, OIIO::TypeDesc::UINT8);
    // The writer keeps int(100 / fps) centiseconds a frame: a rate a little below 100 / delay
    // gives exactly `delay`.
    gif->spec.attribute("FramesPerSecond", 100.0f / (float(delayCentiseconds) + 0.01f));
    gif->spec.attribute("oiio:LoopCount", 0);
    return gif.release();
  } catch (const std::exception& failure) {
    failGif(error, failure.what());
    return nullptr;
  }
}

extern "C" __attribute__((visibility("default"))) int celvk_oiio_add_gif_frame(
    GifEncoding* gif, const std::uint8_t* rgba, char* error) {
  try {
    const auto mode =
        gif->frames == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage;
    if (!gif->output->open("celvk.gif", gif->spec, mode) ||
        !gif->output->write_image(OIIO::TypeDesc::UINT8, rgba)) {
      failGif(error, gif->output->geterror());
      return 0;
    }
    ++gif->frames;
    return 1;
  } catch (const std::exception& failure) {
    failGif(error, failure.what());
    return 0;
  }
}

extern "C" __attribute__((visibility("default"))) int celvk_oiio_finish_gif(
    GifEncoding* gif, const std::uint8_t** bytes, std::size_t* size, char* error) {
  try {
    if (gif->frames == 0) {
      failGif(error, "no frames to write");
      return 0;
    }
    if (!gif->output->close()) {
      failGif(error, gif->output->geterror());
      return 0;
    }
    *bytes = gif->bytes.data();
    *size = gif->bytes.size();
    return 1;
  } catch (const std::exception& failure) {
    failGif(error, failure.what());
    return 0;
  }
}

extern "C" __attribute__((visibility("default"))) void celvk_oiio_end_gif(GifEncoding* gif) {
  delete gif;
}

extern "C" __attribute__((visibility("default"))) void celvk_oiio_read_animation(
    const char* path, AnimationResult* result) {
  *result = {};
  try {
    readAnimation(path, result);
  } catch (const std::exception& error) {
    fail(result, error.what());
  }
}

extern "C" __attribute__((visibility("default"))) void celvk_oiio_free_animation(
    AnimationResult* result) {
  std::free(result->pixels);
  result->pixels = nullptr;
}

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

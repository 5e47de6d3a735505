// The C interface between the engine and its OpenImageIO module (oiio_module.cpp, a shared
// object of its own that io/image_file.cpp loads with dlopen only for an image format that
// stb_image cannot read, an animated GIF to write or an animation to read back), so that no
// other run pays for OpenImageIO's libraries.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" {

struct Rgba8Result {
  std::uint32_t width;
  std::uint32_t height;
  std::uint8_t* pixels;  // width x height x 4, from malloc; freed by the free function
  char error[512];       // empty on success: one line
};

// Reads any image OpenImageIO understands as 8-bit RGBA (grey expanded, alpha 255 when absent).
using ReadRgba8Function = void (*)(const char* path, Rgba8Result* result);
using FreeRgba8Function = void (*)(Rgba8Result* result);

// Every frame of an animated image (GIF, WebP, ...; a still image is one frame), each as
// the whole picture at that frame, 8-bit RGBA.
struct AnimationResult {
  std::uint32_t width;
  std::uint32_t height;
  std::uint32_t frameCount;
  std::uint32_t fpsNumerator;  // the file's FramesPerSecond; 0/0 when it has none
  std::uint32_t fpsDenominator;
  std::int32_t loopCount;  // 0: forever; -1 when the file does not say
  std::uint8_t* pixels;    // frameCount x width x height x 4, from malloc
  char error[512];
};
using ReadAnimationFunction = void (*)(const char* path, AnimationResult* result);
using FreeAnimationFunction = void (*)(AnimationResult* result);

// An animated GIF encoded in memory through OpenImageIO's GIF writer: its palette is chosen
// per frame, Floyd-Steinberg dithered, and it loops forever. Begin returns null with
// `error` set; each call that fails sets `error` (512 bytes) and returns 0.
struct GifEncoding;
using BeginGifFunction = GifEncoding* (*)(std::uint32_t width, std::uint32_t height,
                                          std::uint32_t delayCentiseconds, char* error);
using AddGifFrameFunction = int (*)(GifEncoding* gif, const std::uint8_t* rgba, char* error);
// The file's bytes, valid until the encoding is ended.
using FinishGifFunction = int (*)(GifEncoding* gif, const std::uint8_t** bytes, std::size_t* size,
                                  char* error);
using EndGifFunction = void (*)(GifEncoding* gif);
}

inline constexpr const char* kReadRgba8Symbol = "celvk_oiio_read_rgba8";
inline constexpr const char* kFreeRgba8Symbol = "celvk_oiio_free_rgba8";
inline constexpr const char* kReadAnimationSymbol = "celvk_oiio_read_animation";
inline constexpr const char* kFreeAnimationSymbol = "celvk_oiio_free_animation";
inline constexpr const char* kBeginGifSymbol = "celvk_oiio_begin_gif";
inline constexpr const char* kAddGifFrameSymbol = "celvk_oiio_add_gif_frame";
inline constexpr const char* kFinishGifSymbol = "celvk_oiio_finish_gif";
inline constexpr const char* kEndGifSymbol = "celvk_oiio_end_gif";

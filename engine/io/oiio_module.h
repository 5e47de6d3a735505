// The C interface between the engine and its OpenImageIO module (oiio_module.cpp, a shared
// object of its own that io/image_file.cpp loads with dlopen only for an image format that
// stb_image cannot read), so that no other run pays for OpenImageIO's libraries.
#pragma once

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
}

inline constexpr const char* kReadRgba8Symbol = "celvk_oiio_read_rgba8";
inline constexpr const char* kFreeRgba8Symbol = "celvk_oiio_free_rgba8";

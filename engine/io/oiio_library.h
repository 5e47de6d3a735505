// OpenImageIO's module (io/oiio_module.h), loaded with dlopen the first time a caller asks
// for it: the image reader, the animation reader and the GIF encoder.
#pragma once

#include <string>

#include "engine/io/oiio_module.h"

namespace celvk {

struct OiioLibrary {
  ReadRgba8Function readRgba8 = nullptr;
  FreeRgba8Function freeRgba8 = nullptr;
  ReadAnimationFunction readAnimation = nullptr;
  FreeAnimationFunction freeAnimation = nullptr;
  BeginGifFunction beginGif = nullptr;
  AddGifFrameFunction addGifFrame = nullptr;
  FinishGifFunction finishGif = nullptr;
  EndGifFunction endGif = nullptr;
  std::string why;  // why the module could not be loaded; then every function is null

  bool loaded() const { return why.empty(); }
};

// Loaded once per process, on the first call; thread-safe.
const OiioLibrary& oiioLibrary();

}  // namespace celvk

// dlopen of the module the build put at CELVK_OIIO_MODULE (engine/CMakeLists.txt).
#include "engine/io/oiio_library.h"

#include <dlfcn.h>

#include <mutex>

namespace celvk {
namespace {

template <typename Function>
bool find(void* handle, const char* symbol, Function& function) {
  function = reinterpret_cast<Function>(dlsym(handle, symbol));
  return function != nullptr;
}

OiioLibrary load() {
  OiioLibrary library;
  void* handle = dlopen(CELVK_OIIO_MODULE, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    library.why = std::string("cannot load OpenImageIO's module: ") + dlerror();
    return library;
  }
  const bool complete = find(handle, kReadRgba8Symbol, library.readRgba8) &&
                        find(handle, kFreeRgba8Symbol, library.freeRgba8) &&
                        find(handle, kReadAnimationSymbol, library.readAnimation) &&
                        find(handle, kFreeAnimationSymbol, library.freeAnimation) &&
                        find(handle, kBeginGifSymbol, library.beginGif) &&
                        find(handle, kAddGifFrameSymbol, library.addGifFrame) &&
                        find(handle, kFinishGifSymbol, library.finishGif) &&
                        find(handle, kEndGifSymbol, library.endGif);
  if (!complete) {
    library = {};
    library.why = std::string(CELVK_OIIO_MODULE) + " lacks its entry points";
  }
  return library;
}

}  // namespace

const OiioLibrary& oiioLibrary() {
  static OiioLibrary library;
  static std::once_flag once;
  std::call_once(once, [] { library = load(); });
  return library;
}

}  // namespace celvk

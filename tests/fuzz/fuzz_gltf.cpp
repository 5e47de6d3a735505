// libFuzzer target: glTF 2.0 through loadGltf, as text (.gltf) or binary (.glb): the
// CMake file builds this source twice, with CELVK_FUZZ_EXTENSION ".gltf" and ".glb".
// External buffer and image URIs resolve next to the input, inside the scratch folder.
#include "fuzz_support.h"

#ifndef CELVK_FUZZ_EXTENSION
#error "CELVK_FUZZ_EXTENSION must be defined by the build"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celvk;
  const std::filesystem::path path =
      fuzz::writeInput(std::string("input") + CELVK_FUZZ_EXTENSION,
                       std::string_view(reinterpret_cast<const char*>(data), size));
  fuzz::loadAndCheck(path, [](const std::filesystem::path& file) { return loadGltf(file); });
  return 0;
}

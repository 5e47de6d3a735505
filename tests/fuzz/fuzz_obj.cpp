// libFuzzer target: Wavefront OBJ and its MTL through loadObj. An input is the OBJ text,
// optionally followed by a line "#celvk-fuzz-mtl" and the MTL text, which is written to
// fuzz.mtl beside it (seed files say `mtllib fuzz.mtl` to reach it).
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celvk;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kSeparator = "\n#celvk-fuzz-mtl\n";
  const std::size_t split = input.find(kSeparator);
  const std::string_view obj = input.substr(0, split);
  const std::string_view mtl = split == std::string_view::npos
                                   ? std::string_view()
                                   : input.substr(split + kSeparator.size());
  fuzz::writeInput("fuzz.mtl", mtl);
  const std::filesystem::path path = fuzz::writeInput("input.obj", obj);
  fuzz::loadAndCheck(path, [](const std::filesystem::path& file) { return loadObj(file); });
  return 0;
}

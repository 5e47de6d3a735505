// Ramp and X-Toon files: the checks that name the file, then the decoded image's texels.
#include "engine/io/toon_lookup_file.h"

#include <system_error>

#include "engine/core/check.h"
#include "engine/io/image_file.h"

namespace celvk {
namespace {

ToonLookup readLookupFile(const std::filesystem::path& path, bool firstRow) {
  std::error_code ignored;
  if (!std::filesystem::exists(path, ignored)) throw Error(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ignored))
    throw Error(path.string() + ": is a folder, not an image");
  if (std::filesystem::file_size(path, ignored) == 0)
    throw Error(path.string() + ": empty file, not an image");
  RgbaImage image;
  try {
    image = readImage(path);
  } catch (const Error&) {
    throw Error(path.string() + ": not an image stb_image or OpenImageIO can read");
  }
  return firstRow ? rampFromImage(image) : lookupFromImage(image);
}

}  // namespace

ToonLookup readRampFile(const std::filesystem::path& path) {
  return readLookupFile(path, true);
}

ToonLookup readXToonFile(const std::filesystem::path& path) {
  return readLookupFile(path, false);
}

}  // namespace celvk

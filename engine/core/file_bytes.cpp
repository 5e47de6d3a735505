#include "engine/core/file_bytes.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "engine/core/check.h"

namespace celvk {

std::string readFileBytes(const std::filesystem::path& path, std::string_view kind) {
  const auto fail = [&](const std::string& why) {
    return Error("cannot read " + std::string(kind) + path.string() + ": " + why);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw fail("read error");
  return bytes;
}

}  // namespace celvk

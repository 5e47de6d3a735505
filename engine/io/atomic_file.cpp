// Temporary file, flush, close, rename; on any failure the temporary file is removed.
#include "io/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <string>
#include <system_error>

#include "core/check.h"

namespace celvk {

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  if (path.has_parent_path() && !std::filesystem::is_directory(path.parent_path()))
    throw Error("cannot write " + path.string() + ": folder " + path.parent_path().string() +
                " does not exist");
  const std::filesystem::path temporary =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  auto fail = [&](const std::string& why) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error("cannot write " + path.string() + ": " + why);
  };
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) fail("cannot create " + temporary.string());
    file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    file.close();
    if (!file) fail("write failed");
  }
  std::error_code renameError;
  std::filesystem::rename(temporary, path, renameError);
  if (renameError) fail(renameError.message());
}

}  // namespace celvk

// Temporary file, flush, close, rename; on any failure the temporary file is removed.
#include "engine/core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "engine/core/check.h"

namespace celvk {

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  if (path.has_parent_path() && !std::filesystem::is_directory(path.parent_path()))
    throw Error("cannot write " + path.string() + ": folder " + path.parent_path().string() +
                " does not exist");
  // Renaming over a device, pipe or socket would replace it (as root, /dev/full itself).
  if (std::error_code ignored;
      std::filesystem::exists(path, ignored) && !std::filesystem::is_regular_file(path, ignored))
    throw Error("cannot write " + path.string() +
                ": it exists and is not a regular file (outputs are written to a temporary "
                "file that is renamed over the target)");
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
    errno = 0;
    file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    file.close();
    // errno says why (ENOSPC: a full disk) where the stream's last write or close set it.
    if (!file)
      fail(errno != 0 ? std::string("write failed: ") + std::strerror(errno)
                      : std::string("write failed"));
  }
  std::error_code renameError;
  std::filesystem::rename(temporary, path, renameError);
  if (renameError) fail(renameError.message());
}

}  // namespace celvk

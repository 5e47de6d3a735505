// Folder existence and access(2) for write permission.
#include "apps/common/output_path.h"

#include <unistd.h>

#include "apps/common/render_options.h"

namespace celvk {

void checkWritableOutput(const std::string& flag, const std::filesystem::path& path) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(folder))
    throw UsageError(flag + ": folder " + folder.string() + " does not exist");
  if (std::filesystem::is_directory(path))
    throw UsageError(flag + ": " + path.string() + " is a folder");
  if (std::filesystem::exists(path) && !std::filesystem::is_regular_file(path))
    throw UsageError(flag + ": " + path.string() +
                     " is not a regular file (a device, pipe or socket)");
  if (::access(folder.c_str(), W_OK) != 0)
    throw UsageError(flag + ": folder " + folder.string() + " is not writable");
}

}  // namespace celvk

// Text files written whole or not at all: the bytes go to a temporary file beside the
// target, which is renamed over it (as writePng does for images). Reports and tables use it
// so an interrupted run never leaves half a JSON or CSV file behind.
#pragma once

#include <filesystem>
#include <string_view>

namespace celvk {

// Throws celvk::Error naming the file when it cannot be written; then no file is left.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace celvk

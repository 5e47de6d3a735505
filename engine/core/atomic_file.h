// Files written whole or not at all: the bytes go to a temporary file beside the target,
// which is renamed over it. Images, reports, tables and the pipeline cache use it, so an
// interrupted run never leaves half a PNG, JSON, CSV or cache file behind. In core/, below
// io/, because the Context saves the pipeline cache with it.
#pragma once

#include <filesystem>
#include <string_view>

namespace celvk {

// Throws celvk::Error naming the file when it cannot be written; then no file is left.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace celvk

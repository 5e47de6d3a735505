// Checks on an output file named by a flag, done before any GPU work so a bad path costs
// nothing: the folder exists and is writable, and the path is not a folder, device, pipe or
// socket (a regular file is replaced). Failures are
// UsageErrors naming the flag (exit code 2).
#pragma once

#include <filesystem>
#include <string>

namespace celvk {

void checkWritableOutput(const std::string& flag, const std::filesystem::path& path);

}  // namespace celvk

// The pipeline cache on disk: where it lives, the file's name for one device and driver, and
// its format (our header, then the bytes vkGetPipelineCacheData returned). Owns no Vulkan
// object: the Context creates the VkPipelineCache from what readPipelineCacheFile returns and
// saves it with writePipelineCacheFile. Pure CPU, so the unit tests reach every check.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace celvk {

// $XDG_CACHE_HOME/celvk when XDG_CACHE_HOME is set and absolute (the XDG base directory
// specification ignores a relative one), else $HOME/.cache/celvk, else empty: no file.
std::filesystem::path defaultPipelineCacheFolder();

// The file in `folder` for this device: vendor, device and driver version and the pipeline
// cache UUID in the name, so that another GPU or a driver update starts a file of its own
// instead of overwriting (or being refused by) this one.
std::filesystem::path pipelineCacheFile(const std::filesystem::path& folder,
                                        const VkPhysicalDeviceProperties& device);

// The file's bytes: the header below, then `data` (what vkGetPipelineCacheData returned).
std::string encodePipelineCacheFile(const VkPhysicalDeviceProperties& device,
                                    std::span<const std::uint8_t> data);

struct PipelineCacheFileContents {
  std::vector<std::uint8_t> data;  // for VkPipelineCacheCreateInfo::pInitialData
  std::string problem;             // why the file was not used; empty when it was, or is absent
};

// The data in `bytes` when they are a whole, intact file written for this device and driver,
// and the data starts with Vulkan's own header for it (VkPipelineCacheHeaderVersionOne);
// otherwise no data and the problem, as a phrase that follows the file's name.
PipelineCacheFileContents decodePipelineCacheFile(std::span<const std::uint8_t> bytes,
                                                  const VkPhysicalDeviceProperties& device);

// decodePipelineCacheFile of the file at `path`. A missing file is no problem (the first run).
PipelineCacheFileContents readPipelineCacheFile(const std::filesystem::path& path,
                                                const VkPhysicalDeviceProperties& device);

// Creates the folder if missing and writes the file atomically (core/atomic_file.h). Returns
// the problem, or empty when the file was written.
std::string writePipelineCacheFile(const std::filesystem::path& path,
                                   const VkPhysicalDeviceProperties& device,
                                   std::span<const std::uint8_t> data);

}  // namespace celvk

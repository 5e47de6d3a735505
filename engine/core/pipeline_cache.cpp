// The file is our 56-byte header, then Vulkan's data unchanged. The header names the device
// and driver and carries the data's size and an FNV-1a checksum, because a driver handed a
// truncated or corrupt cache is allowed to crash: every check runs before the data is used.
// Fields are in the machine's byte order; the file never leaves the machine that wrote it.
#include "engine/core/pipeline_cache.h"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

#include "engine/core/atomic_file.h"
#include "engine/core/check.h"

namespace celvk {
namespace {

constexpr std::array<char, 8> kCacheMagic{'c', 'e', 'l', 'v', 'k', 'p', 'c', '\n'};
constexpr std::uint32_t kCacheFormatVersion = 1;
// Far above any cache celvk's few hundred pipelines make; a bigger file is not ours.
constexpr std::uint64_t kMaxCacheDataBytes = std::uint64_t(1) << 30;

struct CacheFileHeader {
  std::array<char, 8> magic;
  std::uint32_t formatVersion;
  std::uint32_t vendorID;
  std::uint32_t deviceID;
  std::uint32_t driverVersion;
  std::array<std::uint8_t, VK_UUID_SIZE> pipelineCacheUUID;
  std::uint64_t dataSize;
  std::uint64_t dataChecksum;  // FNV-1a 64 over the data
};
static_assert(sizeof(CacheFileHeader) == 56, "the header is packed by its natural alignment");

std::uint64_t fnv1a64(std::span<const std::uint8_t> bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::uint8_t byte : bytes) {
    hash ^= byte;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string hexText(std::uint64_t value, int digits) {
  char text[24];
  std::snprintf(text, sizeof(text), "%0*llx", digits, static_cast<unsigned long long>(value));
  return text;
}

std::string uuidHex(const std::uint8_t* uuid) {
  std::string text;
  for (std::size_t i = 0; i < VK_UUID_SIZE; ++i) text += hexText(uuid[i], 2);
  return text;
}

std::string deviceText(std::uint32_t vendor, std::uint32_t device, std::uint32_t driver) {
  return "vendor 0x" + hexText(vendor, 4) + ", device 0x" + hexText(device, 4) + ", driver 0x" +
         hexText(driver, 8);
}

// Empty when Vulkan's own header at the start of `data` is the one this device writes.
std::string vulkanHeaderProblem(std::span<const std::uint8_t> data,
                                const VkPhysicalDeviceProperties& device) {
  VkPipelineCacheHeaderVersionOne header{};
  if (data.size() < sizeof(header))
    return "holds " + std::to_string(data.size()) + " bytes of cache data, less than Vulkan's " +
           std::to_string(sizeof(header)) + "-byte header";
  std::memcpy(&header, data.data(), sizeof(header));
  if (header.headerSize < sizeof(header) || header.headerSize > data.size())
    return "has a Vulkan header size of " + std::to_string(header.headerSize) + " bytes in " +
           std::to_string(data.size()) + " bytes of cache data";
  if (header.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE)
    return "has Vulkan pipeline cache header version " + std::to_string(header.headerVersion) +
           ", not 1";
  if (header.vendorID != device.vendorID || header.deviceID != device.deviceID ||
      std::memcmp(header.pipelineCacheUUID, device.pipelineCacheUUID, VK_UUID_SIZE) != 0)
    return "holds Vulkan cache data of another device (vendor 0x" + hexText(header.vendorID, 4) +
           ", device 0x" + hexText(header.deviceID, 4) + ", UUID " +
           uuidHex(header.pipelineCacheUUID) + ")";
  return {};
}

}  // namespace

std::filesystem::path defaultPipelineCacheFolder() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME");
      xdg && *xdg && std::filesystem::path(xdg).is_absolute())
    return std::filesystem::path(xdg) / "celvk";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "celvk";
  return {};
}

std::filesystem::path pipelineCacheFile(const std::filesystem::path& folder,
                                        const VkPhysicalDeviceProperties& device) {
  return folder / ("pipeline-cache-" + hexText(device.vendorID, 4) + "-" +
                   hexText(device.deviceID, 4) + "-" + hexText(device.driverVersion, 8) + "-" +
                   uuidHex(device.pipelineCacheUUID) + ".bin");
}

std::string encodePipelineCacheFile(const VkPhysicalDeviceProperties& device,
                                    std::span<const std::uint8_t> data) {
  CacheFileHeader header{.magic = kCacheMagic,
                         .formatVersion = kCacheFormatVersion,
                         .vendorID = device.vendorID,
                         .deviceID = device.deviceID,
                         .driverVersion = device.driverVersion,
                         .pipelineCacheUUID = {},
                         .dataSize = data.size(),
                         .dataChecksum = fnv1a64(data)};
  std::memcpy(header.pipelineCacheUUID.data(), device.pipelineCacheUUID, VK_UUID_SIZE);
  std::string bytes(sizeof(header) + data.size(), '\0');
  std::memcpy(bytes.data(), &header, sizeof(header));
  if (!data.empty()) std::memcpy(bytes.data() + sizeof(header), data.data(), data.size());
  return bytes;
}

PipelineCacheFileContents decodePipelineCacheFile(std::span<const std::uint8_t> bytes,
                                                  const VkPhysicalDeviceProperties& device) {
  auto problem = [](std::string why) { return PipelineCacheFileContents{{}, std::move(why)}; };
  if (bytes.empty()) return problem("is empty (0 bytes)");
  CacheFileHeader header{};
  if (bytes.size() < sizeof(header))
    return problem("is truncated: " + std::to_string(bytes.size()) + " bytes, less than its " +
                   std::to_string(sizeof(header)) + "-byte header");
  std::memcpy(&header, bytes.data(), sizeof(header));
  if (header.magic != kCacheMagic)
    return problem("is not a celvk pipeline cache (no celvkpc magic)");
  if (header.formatVersion != kCacheFormatVersion)
    return problem("has format version " + std::to_string(header.formatVersion) +
                   "; this build reads version " + std::to_string(kCacheFormatVersion));
  if (header.vendorID != device.vendorID || header.deviceID != device.deviceID ||
      header.driverVersion != device.driverVersion ||
      std::memcmp(header.pipelineCacheUUID.data(), device.pipelineCacheUUID, VK_UUID_SIZE) != 0)
    return problem("was written for another device or driver (" +
                   deviceText(header.vendorID, header.deviceID, header.driverVersion) + ", UUID " +
                   uuidHex(header.pipelineCacheUUID.data()) + "), not this one (" +
                   deviceText(device.vendorID, device.deviceID, device.driverVersion) + ")");
  const std::uint64_t held = bytes.size() - sizeof(header);
  if (header.dataSize > kMaxCacheDataBytes)
    return problem("claims " + std::to_string(header.dataSize) + " bytes of cache data, more " +
                   "than the " + std::to_string(kMaxCacheDataBytes) + " allowed");
  if (held < header.dataSize)
    return problem("is truncated: " + std::to_string(held) + " of its " +
                   std::to_string(header.dataSize) + " bytes of cache data");
  if (held > header.dataSize)
    return problem("has " + std::to_string(held - header.dataSize) + " bytes after its cache data");
  const std::span<const std::uint8_t> data = bytes.subspan(sizeof(header));
  if (fnv1a64(data) != header.dataChecksum)
    return problem("is corrupt: the checksum of its cache data does not match");
  if (std::string why = vulkanHeaderProblem(data, device); !why.empty())
    return problem(std::move(why));
  return {{data.begin(), data.end()}, {}};
}

PipelineCacheFileContents readPipelineCacheFile(const std::filesystem::path& path,
                                                const VkPhysicalDeviceProperties& device) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) return {};
  if (error) return {{}, "cannot be read: " + error.message()};
  if (status.type() != std::filesystem::file_type::regular) return {{}, "is not a regular file"};
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return {{}, "cannot be read: " + error.message()};
  if (size > kMaxCacheDataBytes + sizeof(CacheFileHeader))
    return {{}, "is " + std::to_string(size) + " bytes, larger than any celvk pipeline cache"};
  std::vector<std::uint8_t> bytes(size);
  errno = 0;
  std::ifstream file(path, std::ios::binary);
  if (!file || !file.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
    return {{},
            std::string("cannot be read: ") +
                (errno != 0 ? std::strerror(errno) : "the read came up short")};
  return decodePipelineCacheFile(bytes, device);
}

std::string writePipelineCacheFile(const std::filesystem::path& path,
                                   const VkPhysicalDeviceProperties& device,
                                   std::span<const std::uint8_t> data) {
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  if (error)
    return "cannot create the folder " + path.parent_path().string() + ": " + error.message();
  try {
    writeFileAtomically(path, encodePipelineCacheFile(device, data));
  } catch (const Error& failure) {
    return failure.what();
  }
  return {};
}

}  // namespace celvk

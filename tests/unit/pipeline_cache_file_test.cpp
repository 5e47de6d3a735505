// The pipeline cache file without a GPU: where it lives, its name, and every check that
// keeps a bad file away from the driver (tests/gpu/pipeline_cache_test.cpp runs them
// through a real Context).
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>

#include <gtest/gtest.h>

#include "engine/core/pipeline_cache.h"

namespace celvk {
namespace {

// Sets or unsets an environment variable for one test, and puts it back.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnvironment() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

VkPhysicalDeviceProperties someDevice() {
  VkPhysicalDeviceProperties device{};
  device.vendorID = 0x10de;
  device.deviceID = 0x2684;
  device.driverVersion = 0x86a10000;
  for (std::uint8_t i = 0; i < VK_UUID_SIZE; ++i) device.pipelineCacheUUID[i] = i * 17;
  return device;
}

// What a driver returns: Vulkan's header for `device`, then its own bytes.
std::vector<std::uint8_t> driverData(const VkPhysicalDeviceProperties& device,
                                     std::size_t payload = 100) {
  const VkPipelineCacheHeaderVersionOne header{
      .headerSize = sizeof(VkPipelineCacheHeaderVersionOne),
      .headerVersion = VK_PIPELINE_CACHE_HEADER_VERSION_ONE,
      .vendorID = device.vendorID,
      .deviceID = device.deviceID};
  std::vector<std::uint8_t> data(sizeof(header) + payload);
  std::memcpy(data.data(), &header, sizeof(header));
  std::memcpy(data.data() + offsetof(VkPipelineCacheHeaderVersionOne, pipelineCacheUUID),
              device.pipelineCacheUUID, VK_UUID_SIZE);
  for (std::size_t i = sizeof(header); i < data.size(); ++i) data[i] = std::uint8_t(i * 7);
  return data;
}

std::vector<std::uint8_t> bytesOf(const std::string& text) {
  return {text.begin(), text.end()};
}

// The problem decoding `bytes` reports; fails the test if it took the data.
std::string problemOf(const std::vector<std::uint8_t>& bytes) {
  const PipelineCacheFileContents contents = decodePipelineCacheFile(bytes, someDevice());
  EXPECT_TRUE(contents.data.empty());
  EXPECT_FALSE(contents.problem.empty());
  EXPECT_EQ(contents.problem.find('\n'), std::string::npos) << contents.problem;
  return contents.problem;
}

TEST(PipelineCacheFile, FolderFollowsXdgCacheHomeThenHome) {
  {
    const ScopedEnvironment xdg("XDG_CACHE_HOME", "/var/cache/someone");
    EXPECT_EQ(defaultPipelineCacheFolder(), "/var/cache/someone/celvk");
  }
  const ScopedEnvironment home("HOME", "/home/someone");
  {
    // The XDG specification: a relative path is invalid and ignored.
    const ScopedEnvironment xdg("XDG_CACHE_HOME", "relative/cache");
    EXPECT_EQ(defaultPipelineCacheFolder(), "/home/someone/.cache/celvk");
  }
  {
    const ScopedEnvironment xdg("XDG_CACHE_HOME", nullptr);
    EXPECT_EQ(defaultPipelineCacheFolder(), "/home/someone/.cache/celvk");
    const ScopedEnvironment noHome("HOME", nullptr);
    EXPECT_TRUE(defaultPipelineCacheFolder().empty());
  }
}

TEST(PipelineCacheFile, NameHoldsDeviceDriverAndUuid) {
  const std::filesystem::path file = pipelineCacheFile("/cache", someDevice());
  EXPECT_EQ(file.parent_path(), "/cache");
  EXPECT_EQ(file.filename(),
            "pipeline-cache-10de-2684-86a10000-00112233445566778899aabbccddeeff.bin");
}

TEST(PipelineCacheFile, EncodedDataDecodeUnchanged) {
  const std::vector<std::uint8_t> data = driverData(someDevice());
  const PipelineCacheFileContents contents =
      decodePipelineCacheFile(bytesOf(encodePipelineCacheFile(someDevice(), data)), someDevice());
  EXPECT_EQ(contents.problem, "");
  EXPECT_EQ(contents.data, data);
}

TEST(PipelineCacheFile, DamagedFilesSayWhatIsWrong) {
  const std::vector<std::uint8_t> good =
      bytesOf(encodePipelineCacheFile(someDevice(), driverData(someDevice())));
  EXPECT_NE(problemOf({}).find("empty"), std::string::npos);

  std::vector<std::uint8_t> bytes(good.begin(), good.begin() + 30);
  EXPECT_NE(problemOf(bytes).find("truncated: 30 bytes, less than its 56-byte header"),
            std::string::npos);

  bytes.assign(good.begin(), good.end() - 5);
  EXPECT_NE(problemOf(bytes).find("truncated: 127 of its 132 bytes"), std::string::npos);

  bytes = good;
  bytes.push_back(0);
  EXPECT_NE(problemOf(bytes).find("1 bytes after its cache data"), std::string::npos);

  bytes = good;
  bytes[0] = 'X';
  EXPECT_NE(problemOf(bytes).find("not a celvk pipeline cache"), std::string::npos);

  bytes = good;
  bytes[8] = 2;  // the format version
  EXPECT_NE(problemOf(bytes).find("format version 2"), std::string::npos);

  bytes = good;
  bytes[100] ^= 1;
  EXPECT_NE(problemOf(bytes).find("corrupt"), std::string::npos);

  bytes = good;
  bytes[48 - 1] = 0x7f;  // the data size's top byte: a size no file of ours has
  EXPECT_NE(problemOf(bytes).find("more than the"), std::string::npos);
}

TEST(PipelineCacheFile, AnotherDeviceOrDriverIsRefused) {
  const std::vector<std::uint8_t> data = driverData(someDevice());
  for (int field = 0; field < 4; ++field) {
    VkPhysicalDeviceProperties other = someDevice();
    if (field == 0) other.vendorID += 1;
    if (field == 1) other.deviceID += 1;
    if (field == 2) other.driverVersion += 1;
    if (field == 3) other.pipelineCacheUUID[15] += 1;
    EXPECT_NE(problemOf(bytesOf(encodePipelineCacheFile(other, data))).find("another device"),
              std::string::npos)
        << "field " << field;
  }
}

TEST(PipelineCacheFile, VulkanHeaderIsChecked) {
  auto problemWith = [](auto change) {
    std::vector<std::uint8_t> data = driverData(someDevice());
    VkPipelineCacheHeaderVersionOne header{};
    std::memcpy(&header, data.data(), sizeof(header));
    change(header, data);
    std::memcpy(data.data(), &header, sizeof(header));
    return problemOf(bytesOf(encodePipelineCacheFile(someDevice(), data)));
  };
  using Header = VkPipelineCacheHeaderVersionOne;
  using Data = std::vector<std::uint8_t>;
  EXPECT_NE(problemWith([](Header& h, Data&) { h.headerSize = 16; }).find("header size of 16"),
            std::string::npos);
  EXPECT_NE(problemWith([](Header& h, Data&) { h.headerSize = 4096; }).find("header size"),
            std::string::npos);
  EXPECT_NE(problemWith([](Header& h, Data&) {
              h.headerVersion = VkPipelineCacheHeaderVersion(7);
            }).find("header version 7"),
            std::string::npos);
  EXPECT_NE(problemWith([](Header& h, Data&) { h.vendorID = 1; }).find("another device"),
            std::string::npos);
  EXPECT_NE(
      problemWith([](Header& h, Data&) { h.pipelineCacheUUID[0] ^= 1; }).find("another device"),
      std::string::npos);
  // Less than Vulkan's header: our header holds 8 bytes of data and a right checksum.
  const std::vector<std::uint8_t> shortData(8, 1);
  EXPECT_NE(problemOf(bytesOf(encodePipelineCacheFile(someDevice(), shortData)))
                .find("less than Vulkan's 32-byte header"),
            std::string::npos);
}

TEST(PipelineCacheFile, WrittenFileReadsBackAndMissingFileIsNoProblem) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                     ("celvk-unit-pipeline-cache-" + std::to_string(::getpid()));
  const std::filesystem::path folder = root / "new";  // writePipelineCacheFile creates it
  std::filesystem::remove_all(root);
  const std::filesystem::path file = pipelineCacheFile(folder, someDevice());

  const PipelineCacheFileContents missing = readPipelineCacheFile(file, someDevice());
  EXPECT_TRUE(missing.data.empty());
  EXPECT_EQ(missing.problem, "");

  const std::vector<std::uint8_t> data = driverData(someDevice());
  EXPECT_EQ(writePipelineCacheFile(file, someDevice(), data), "");
  const PipelineCacheFileContents read = readPipelineCacheFile(file, someDevice());
  EXPECT_EQ(read.problem, "");
  EXPECT_EQ(read.data, data);

  std::filesystem::remove(file);
  std::filesystem::create_directory(file);
  EXPECT_NE(readPipelineCacheFile(file, someDevice()).problem.find("not a regular file"),
            std::string::npos);
  EXPECT_NE(writePipelineCacheFile(file, someDevice(), data), "");
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace celvk

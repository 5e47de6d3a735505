// The Context's pipeline cache file: saved and loaded back unchanged, and every kind of bad
// file (truncated, corrupt, empty, another device's) ignored with exactly one warning line
// while the context still builds pipelines. lavapipe (Mesa 22.3) keeps no pipelines in its
// cache: vkGetPipelineCacheData returns Vulkan's 32-byte header alone, so on lavapipe the
// round trip proves the file and its checks, not a faster start (docs/performance.md).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/pipeline_cache.h"
#include "engine/core/shader_module.h"
#include "engine/render/outline_pass.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/test_output.h"

namespace celvk::test {
namespace {

std::vector<std::uint8_t> cacheData(const Context& context) {
  std::size_t size = 0;
  EXPECT_EQ(vkGetPipelineCacheData(context.device(), context.pipelineCache(), &size, nullptr),
            VK_SUCCESS);
  std::vector<std::uint8_t> data(size);
  EXPECT_EQ(vkGetPipelineCacheData(context.device(), context.pipelineCache(), &size, data.data()),
            VK_SUCCESS);
  return data;
}

std::vector<std::uint8_t> fileBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::filesystem::path& path, const void* bytes, std::size_t size) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(static_cast<const char*>(bytes), std::streamsize(size));
}

std::size_t lineCount(const std::string& text) {
  return std::size_t(std::count(text.begin(), text.end(), '\n'));
}

class PipelineCacheTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = testOutputDir() / ("pipeline-cache-" + name);
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }

  ContextOptions optionsWithFolder(const std::filesystem::path& folder) const {
    ContextOptions options = testContextOptions();
    options.pipelineCacheFolder = folder;
    return options;
  }

  // A context on folder_ that made a pipeline and saved its cache: the file every bad-file
  // test starts from. Returns the data that were saved.
  std::vector<std::uint8_t> saveAGoodFile() {
    Context context(optionsWithFolder(folder_));
    buildPipelines(context);
    const std::vector<std::uint8_t> data = cacheData(context);
    context.savePipelineCache();
    EXPECT_TRUE(std::filesystem::is_regular_file(context.pipelineCacheFile()));
    file_ = context.pipelineCacheFile();
    EXPECT_EQ(context.validationCounters().total(), 0u);
    return data;
  }

  // Pipelines through context.pipelineCache() (the Sobel outline's two), which must work
  // whatever the cache started from.
  static void buildPipelines(const Context& context) {
    const OutlinePipelines pipelines(context, resolveShaderDirectory(), VK_FORMAT_R8G8B8A8_UNORM);
    EXPECT_NE(pipelines.overlay(), VK_NULL_HANDLE);
  }

  // A context over the damaged file_: exactly one warning line naming the file and
  // `problem`, then a working context whose cache started empty, and whose save repairs it.
  void expectIgnoredWithOneWarning(const std::string& problem) {
    ::testing::internal::CaptureStderr();
    std::string err;
    {
      Context context(optionsWithFolder(folder_));
      err = ::testing::internal::GetCapturedStderr();
      EXPECT_EQ(lineCount(err), 1u) << err;
      EXPECT_NE(err.find("warning"), std::string::npos) << err;
      EXPECT_NE(err.find(file_.string()), std::string::npos) << err;
      EXPECT_NE(err.find(problem), std::string::npos) << err;

      Context fresh(testContextOptions());
      EXPECT_EQ(cacheData(context), cacheData(fresh)) << "the bad file's data reached the cache";
      buildPipelines(context);
      context.savePipelineCache();
      EXPECT_EQ(context.validationCounters().total(), 0u);
      EXPECT_EQ(fresh.validationCounters().total(), 0u);
    }
    ::testing::internal::CaptureStderr();
    {
      const Context reloaded(optionsWithFolder(folder_));
      EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "the save did not repair it";
    }
  }

  std::filesystem::path folder_;
  std::filesystem::path file_;
};

TEST_F(PipelineCacheTest, SavedCacheLoadsBackUnchanged) {
  const std::vector<std::uint8_t> saved = saveAGoodFile();
  // Every driver's data start with Vulkan's header; lavapipe's are nothing more.
  ASSERT_GE(saved.size(), sizeof(VkPipelineCacheHeaderVersionOne));
  VkPipelineCacheHeaderVersionOne header{};
  std::memcpy(&header, saved.data(), sizeof(header));
  EXPECT_EQ(header.headerVersion, VK_PIPELINE_CACHE_HEADER_VERSION_ONE);
  EXPECT_EQ(header.deviceID, gpu().context.properties().deviceID);
  if (saved.size() == sizeof(header))
    std::cout << "note: this driver's pipeline cache holds only Vulkan's header (" << saved.size()
              << " bytes): no pipelines are kept between runs\n";

  // The name tells devices and drivers apart: vendor, device, driver version, UUID in hex.
  const VkPhysicalDeviceProperties& device = gpu().context.properties();
  char ids[40];
  std::snprintf(ids, sizeof(ids), "%04x-%04x-%08x-%02x", device.vendorID, device.deviceID,
                device.driverVersion, device.pipelineCacheUUID[0]);
  EXPECT_NE(file_.filename().string().find(ids), std::string::npos) << file_;
  EXPECT_EQ(decodePipelineCacheFile(fileBytes(file_), gpu().context.properties()).data, saved);

  ::testing::internal::CaptureStderr();
  Context loaded(optionsWithFolder(folder_));
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "loading a good file warned";
  EXPECT_EQ(cacheData(loaded), saved);

  // Nothing new since the load: the file is not rewritten.
  const auto written = std::filesystem::last_write_time(file_);
  loaded.savePipelineCache();
  EXPECT_EQ(std::filesystem::last_write_time(file_), written);
  EXPECT_EQ(loaded.validationCounters().total(), 0u);
}

TEST_F(PipelineCacheTest, NoFolderMeansNoFile) {
  Context context(testContextOptions());
  EXPECT_TRUE(context.pipelineCacheFile().empty());
  EXPECT_NE(context.pipelineCache(), VK_NULL_HANDLE);
  buildPipelines(context);
  context.savePipelineCache();
  EXPECT_TRUE(std::filesystem::is_empty(folder_));
}

TEST_F(PipelineCacheTest, SaveCreatesTheFolder) {
  const std::filesystem::path nested = folder_ / "not" / "yet";
  Context context(optionsWithFolder(nested));
  EXPECT_EQ(context.pipelineCacheFile().parent_path(), nested);
  context.savePipelineCache();
  EXPECT_TRUE(std::filesystem::is_regular_file(context.pipelineCacheFile()));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(nested), {}), 1)
      << "a temporary file was left beside the cache";
}

TEST_F(PipelineCacheTest, TruncatedFileIsIgnoredWithOneWarning) {
  saveAGoodFile();
  const std::vector<std::uint8_t> bytes = fileBytes(file_);
  writeBytes(file_, bytes.data(), bytes.size() - 1);
  expectIgnoredWithOneWarning("truncated");
}

TEST_F(PipelineCacheTest, TruncatedHeaderIsIgnoredWithOneWarning) {
  saveAGoodFile();
  const std::vector<std::uint8_t> bytes = fileBytes(file_);
  writeBytes(file_, bytes.data(), 20);
  expectIgnoredWithOneWarning("truncated");
}

TEST_F(PipelineCacheTest, CorruptFileIsIgnoredWithOneWarning) {
  saveAGoodFile();
  std::vector<std::uint8_t> bytes = fileBytes(file_);
  bytes.back() ^= 0x5a;  // in Vulkan's data, past our header: only the checksum sees it
  writeBytes(file_, bytes.data(), bytes.size());
  expectIgnoredWithOneWarning("corrupt");
}

TEST_F(PipelineCacheTest, ZeroLengthFileIsIgnoredWithOneWarning) {
  saveAGoodFile();
  writeBytes(file_, "", 0);
  expectIgnoredWithOneWarning("empty");
}

TEST_F(PipelineCacheTest, OtherDevicesFileIsIgnoredWithOneWarning) {
  const std::vector<std::uint8_t> data = saveAGoodFile();
  VkPhysicalDeviceProperties other = gpu().context.properties();
  other.deviceID += 1;
  const std::string bytes = encodePipelineCacheFile(other, data);
  writeBytes(file_, bytes.data(), bytes.size());
  expectIgnoredWithOneWarning("another device");
}

// Our header right, Vulkan's wrong (a file copied between machines and re-wrapped, or a
// bug): the driver must still never see it.
TEST_F(PipelineCacheTest, OtherDevicesVulkanDataIsIgnoredWithOneWarning) {
  std::vector<std::uint8_t> data = saveAGoodFile();
  VkPipelineCacheHeaderVersionOne header{};
  std::memcpy(&header, data.data(), sizeof(header));
  header.deviceID += 1;
  std::memcpy(data.data(), &header, sizeof(header));
  const std::string bytes = encodePipelineCacheFile(gpu().context.properties(), data);
  writeBytes(file_, bytes.data(), bytes.size());
  expectIgnoredWithOneWarning("Vulkan cache data of another device");
}

// A folder that cannot be created (its parent is a file): as root too, where permissions
// would not stop the write.
TEST_F(PipelineCacheTest, UnwritableFolderWarnsOnceAtSaveAndWritesNothing) {
  const std::filesystem::path notAFolder = folder_ / "file";
  writeBytes(notAFolder, "x", 1);
  ::testing::internal::CaptureStderr();
  Context context(optionsWithFolder(notAFolder / "celvk"));
  buildPipelines(context);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "a missing file warned";
  ::testing::internal::CaptureStderr();
  context.savePipelineCache();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(lineCount(err), 1u) << err;
  EXPECT_NE(err.find("pipeline cache not saved"), std::string::npos) << err;
  EXPECT_NE(err.find(notAFolder.string()), std::string::npos) << err;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder_), {}), 1)
      << "something besides the blocking file was written";
  EXPECT_EQ(context.validationCounters().total(), 0u);
}

}  // namespace
}  // namespace celvk::test

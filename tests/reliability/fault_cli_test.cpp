// Faults as a user meets them, through the built celvk-render: no Vulkan driver or device,
// missing or corrupt SPIR-V, a model beyond the device's limits, an output that cannot be
// written (read-only folder, a device node, a full disk, also under an animated GIF),
// running out of memory and SIGINT / SIGTERM mid-render.
// Each must give one line on stderr, a non-zero exit code and no output file (nor a
// leftover temporary file) at all.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include <gtest/gtest.h>

#include "engine/core/shader_module.h"
#include "tests/support/run_program.h"
#include "tests/support/test_output.h"

extern char** environ;

namespace celvk::test {
namespace {

std::size_t lineCount(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A private mount namespace (user namespaces need no root) in which a tmpfs can be mounted
// read-only or tiny; false when the kernel or container forbids it.
// AddressSanitizer reserves terabytes of address space for its shadow memory, so a process
// under `ulimit -v` cannot even start: the out-of-memory tests run in the other builds.
constexpr bool kAddressSanitizer =
#if defined(__SANITIZE_ADDRESS__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

bool privateMountsAvailable() {
  static const bool available =
      std::system("unshare --user --map-root-user --mount true >/dev/null 2>&1") == 0;
  return available;
}

class FaultCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = testOutputDir() / ("fault-" + name);
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
    target_ = folder_ / "out.png";
  }

  ProcessResult render(const std::string& arguments, const std::string& environment = "") const {
    return runProgram(CELVK_RENDER_EXE, arguments + " --out '" + target_.string() + "'",
                      environment, folder_);
  }

  // The contract of every fault: `exitCode`, exactly one line on stderr holding every one
  // of `parts`, and the output folder left empty.
  void expectFault(const ProcessResult& result, int exitCode,
                   const std::vector<std::string>& parts) const {
    EXPECT_EQ(result.exitCode, exitCode) << result.err;
    EXPECT_EQ(lineCount(result.err), 1u) << "not one line:\n" << result.err;
    for (const std::string& part : parts) EXPECT_TRUE(contains(result.err, part)) << result.err;
    EXPECT_TRUE(std::filesystem::is_empty(folder_)) << "files were left in " << folder_;
  }

  std::filesystem::path folder_;
  std::filesystem::path target_;
};

TEST_F(FaultCliTest, NoVulkanDriverAtAll) {
  // The loader finds no ICD manifest: vkCreateInstance fails with INCOMPATIBLE_DRIVER.
  const std::string none = "/nonexistent/celvk-no-icd.json";
  const ProcessResult result =
      render("--size 32x32", "VK_ICD_FILENAMES=" + none + " VK_DRIVER_FILES=" + none);
  expectFault(result, 1, {"celvk-render: ", "no Vulkan", "mesa-vulkan-drivers"});
}

TEST_F(FaultCliTest, NoLavapipeLibrary) {
  // A manifest whose driver library is missing (lavapipe uninstalled under a stale manifest).
  const std::filesystem::path manifest = testOutputDir() / "fault-missing-lavapipe-icd.json";
  std::ofstream(manifest) << R"({"file_format_version": "1.0.0", "ICD": {"library_path": )"
                          << R"("/nonexistent/libvulkan_lvp.so", "api_version": "1.3.230"}})";
  const ProcessResult result = render("--size 32x32", "VK_ICD_FILENAMES=" + manifest.string() +
                                                          " VK_DRIVER_FILES=" + manifest.string());
  std::filesystem::remove(manifest);
  expectFault(result, 1, {"no Vulkan", "mesa-vulkan-drivers"});
}

TEST_F(FaultCliTest, DriverWithoutADevice) {
  // A real Mesa driver for hardware this machine lacks: an instance, but no device in it.
  const std::filesystem::path radeon = "/usr/share/vulkan/icd.d/radeon_icd.x86_64.json";
  if (!std::filesystem::exists(radeon)) GTEST_SKIP() << radeon << " is not installed";
  const ProcessResult result = render("--size 32x32", "VK_ICD_FILENAMES=" + radeon.string() +
                                                          " VK_DRIVER_FILES=" + radeon.string() +
                                                          " MESA_VK_IGNORE_CONFORMANCE_WARNING=1");
  if (result.exitCode == 0) GTEST_SKIP() << "this machine has an AMD GPU";
  expectFault(result, 1, {"no Vulkan device"});
}

TEST_F(FaultCliTest, MissingSpirvFolder) {
  const ProcessResult result = render("--size 32x32 --shader-dir /nonexistent/celvk-spirv");
  expectFault(result, 1, {"/nonexistent/celvk-spirv/", ".spv", "--shader-dir"});
}

TEST_F(FaultCliTest, CorruptSpirvFile) {
  // A copy of the build's shaders with one file cut short, outside the output folder.
  const std::filesystem::path shaders = testOutputDir() / "fault-corrupt-spirv";
  std::filesystem::remove_all(shaders);
  std::filesystem::create_directories(shaders);
  for (const auto& entry : std::filesystem::directory_iterator(resolveShaderDirectory()))
    if (entry.path().extension() == ".spv")
      std::filesystem::copy_file(entry.path(), shaders / entry.path().filename());
  std::filesystem::resize_file(shaders / "cel.frag.spv", 10);
  const ProcessResult result = render("--size 32x32 --shader-dir '" + shaders.string() + "'");
  expectFault(result, 1, {"cel.frag.spv", "not SPIR-V"});
}

TEST_F(FaultCliTest, MoreVerticesThanAnIndexHolds) {
  const std::string model =
      std::string(CELVK_RELIABILITY_DATA_DIR) + "/vertices_beyond_uint32.gltf";
  const ProcessResult result = render("--size 32x32 --model '" + model + "'");
  expectFault(result, 1, {model, "4294967297 vertices", "allowed"});
}

TEST_F(FaultCliTest, TextureBeyondTheImageLimit) {
  // 16385 x 1 pixels: one more than lavapipe's maxImageDimension2D (and the loader's limit).
  const std::string model = std::string(CELVK_TEST_DATA_DIR) + "/gltf/texture_too_large.gltf";
  const ProcessResult result = render("--size 32x32 --model '" + model + "'");
  expectFault(result, 1, {model, "16385"});
}

TEST_F(FaultCliTest, OutputIsADeviceNode) {
  // Rename-over-target would replace /dev/full itself (as root); it must be refused.
  const ProcessResult result =
      runProgram(CELVK_RENDER_EXE, "--size 32x32 --out /dev/full", "", folder_);
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(lineCount(result.err), 1u) << result.err;
  EXPECT_TRUE(contains(result.err, "--out: /dev/full is not a regular file")) << result.err;
  struct stat status {};
  ASSERT_EQ(::stat("/dev/full", &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode)) << "/dev/full was replaced";
  for (const auto& entry : std::filesystem::directory_iterator("/dev"))
    EXPECT_FALSE(contains(entry.path().filename().string(), "full.tmp-")) << entry.path();
}

// Runs celvk-render inside a private mount namespace with a tmpfs at `mountPoint` mounted
// with `mountOptions`; what the tmpfs held afterwards is listed into `listing` (the mount
// vanishes with the namespace).
ProcessResult renderIntoMount(const std::filesystem::path& mountPoint,
                              const std::string& mountOptions, const std::string& arguments,
                              const std::filesystem::path& listing,
                              const std::filesystem::path& capture) {
  const std::filesystem::path script = capture.string() + ".sh";
  std::ofstream(script) << "mount -t tmpfs -o " << mountOptions << " celvk-test '"
                        << mountPoint.string() << "' || exit 99\n'" << CELVK_RENDER_EXE << "' "
                        << arguments << "\nrc=$?\nls -A '" << mountPoint.string() << "' > '"
                        << listing.string() << "'\nexit $rc\n";
  ProcessResult result = runProgram(
      "unshare", "--user --map-root-user --mount sh '" + script.string() + "'", "", capture);
  std::filesystem::remove(script);
  return result;
}

TEST_F(FaultCliTest, ReadOnlyFolder) {
  if (!privateMountsAvailable()) GTEST_SKIP() << "unshare --user --mount is not permitted here";
  // Read-only even for root, unlike a chmod'ed folder.
  const std::filesystem::path mount = folder_ / "mnt";
  const std::filesystem::path listing = folder_.string() + ".listing";
  std::filesystem::create_directories(mount);
  const ProcessResult result = renderIntoMount(
      mount, "ro,size=64k", "--size 32x32 --out '" + (mount / "x.png").string() + "'", listing,
      folder_.string() + "-ro");
  ASSERT_NE(result.exitCode, 99) << "mounting failed: " << result.err;
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(lineCount(result.err), 1u) << result.err;
  EXPECT_TRUE(contains(result.err, "--out: folder " + mount.string() + " is not writable"))
      << result.err;
  EXPECT_EQ(slurp(listing), "");
  std::filesystem::remove(listing);
}

// celvk-render writing `file` (the output flags are `outputFlags(path)`) into a 16 KiB
// tmpfs it outgrows: exit code 1, one line naming the file, nothing left on the disk and no
// path printed.
void expectFullDiskFault(const std::filesystem::path& folder, const std::string& file,
                         const std::function<std::string(const std::string&)>& outputFlags) {
  const std::filesystem::path mount = folder / "mnt";
  const std::filesystem::path listing = folder.string() + ".listing";
  std::filesystem::create_directories(mount);
  const std::filesystem::path target = mount / file;
  const ProcessResult result = renderIntoMount(mount, "size=16k", outputFlags(target.string()),
                                               listing, folder.string() + "-full");
  ASSERT_NE(result.exitCode, 99) << "mounting failed: " << result.err;
  EXPECT_EQ(result.exitCode, 1) << result.err;
  EXPECT_EQ(lineCount(result.err), 1u) << result.err;
  EXPECT_TRUE(contains(result.err, "cannot write " + target.string())) << result.err;
  EXPECT_EQ(slurp(listing), "") << "the full disk kept a partial or temporary file";
  EXPECT_EQ(result.out, "") << "printed a path it did not write";
  std::filesystem::remove(listing);
}

TEST_F(FaultCliTest, FullDisk) {
  if (!privateMountsAvailable()) GTEST_SKIP() << "unshare --user --mount is not permitted here";
  // The PNG of a 1024x1024 knot (about 55 KiB) cannot fit. (OpenImageIO's own PNG file
  // output ignored this and left a truncated 16 KiB file with exit code 0.)
  expectFullDiskFault(folder_, "knot.png", [](const std::string& target) {
    return "--size 1024x1024 --out '" + target + "'";
  });
}

// An animated GIF that outgrows the disk: its frames are all encoded, the write fails, and
// neither the file nor a temporary one is left.
TEST_F(FaultCliTest, FullDiskUnderAnAnimation) {
  if (!privateMountsAvailable()) GTEST_SKIP() << "unshare --user --mount is not permitted here";
  expectFullDiskFault(folder_, "turn.gif", [](const std::string& target) {
    return "--size 192x192 --turntable 1 --fps 8 --quiet --sequence '" + target + "'";
  });
}

// Starts celvk-render without a shell (so no shell's signal dispositions get in the way),
// sends `signal` after `delay`, and returns how it ended.
ProcessResult renderAndSignal(const std::vector<std::string>& arguments, int signal,
                              std::chrono::milliseconds delay,
                              const std::filesystem::path& capture) {
  const std::string outPath = capture.string() + ".stdout";
  const std::string errPath = capture.string() + ".stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<std::string> words{CELVK_RENDER_EXE};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ProcessResult result;
  if (posix_spawn(&pid, CELVK_RENDER_EXE, &actions, nullptr, argv.data(), environ) != 0) {
    posix_spawn_file_actions_destroy(&actions);
    result.err = "posix_spawn failed";
    return result;
  }
  posix_spawn_file_actions_destroy(&actions);
  std::this_thread::sleep_for(delay);
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = slurp(outPath);
  result.err = slurp(errPath);
  std::filesystem::remove(outPath);
  std::filesystem::remove(errPath);
  return result;
}

// A render far longer than the test (a million frames), stopped after it has started.
// Start-up (instance, layer, pipelines) takes from under a second to many under ASan on a
// loaded machine: a stop that came before the first frame is clean too, but not what this
// test is about, so it is tried again with twice the delay. So is a signal that came before
// main() could install its handlers (the dynamic loader alone took over 2 s at load 9): the
// process dies of it silently. A program that never handles the signal fails at the end.
void expectCleanStop(const std::filesystem::path& folder, int signal, const std::string& name) {
  const std::filesystem::path target = folder / "long.png";
  ProcessResult result;
  for (int delay = 2000; delay <= 32000; delay *= 2) {
    result =
        renderAndSignal({"--size", "64x64", "--frames", "1000000", "--out", target.string()},
                        signal, std::chrono::milliseconds(delay), folder.string() + "-capture");
    const bool beforeMain = result.exitCode == -1 && result.err.empty();
    if (!beforeMain && !contains(result.err, "before the first frame")) break;
    EXPECT_TRUE(beforeMain || result.exitCode == 128 + signal) << result.err;
    EXPECT_TRUE(std::filesystem::is_empty(folder)) << "a file was left behind";
  }
  EXPECT_EQ(result.exitCode, 128 + signal) << result.err;
  EXPECT_EQ(lineCount(result.err), 1u) << result.err;
  EXPECT_TRUE(contains(result.err, "celvk-render: interrupted by " + name + " ")) << result.err;
  EXPECT_TRUE(contains(result.err, " of 1000000 frames; no file written")) << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_TRUE(std::filesystem::is_empty(folder)) << "a file was left behind";
}

// runProgram's environment is shell text before the program: here an address-space limit.
// Two rasterizer threads, so that lavapipe's own start-up (a malloc arena per thread) takes
// the same share of the limit on any machine.
std::string addressSpaceLimit(int kibibytes) {
  return "ulimit -v " + std::to_string(kibibytes) + "; LP_NUM_THREADS=2";
}

// The knot at --detail 1024 is 8,388,608 vertices and 16,777,216 triangles (512 MiB): past a
// 1 GB limit it cannot even be built; nothing of the driver's runs short of memory first.
TEST_F(FaultCliTest, OutOfMemoryBuildingAMesh) {
  if (kAddressSanitizer) GTEST_SKIP() << "ASan cannot run under an address-space limit";
  const ProcessResult result =
      render("--model builtin:knot --detail 1024 --no-pipeline-cache", addressSpaceLimit(1000000));
  expectFault(result, 1,
              {"celvk-render: building builtin:knot at detail 1024: ", "8,388,608 vertices",
               "384 MiB of vertices and 192 MiB of indices: out of memory"});
  EXPECT_FALSE(contains(result.err, "bad_alloc")) << result.err;
}

// Under a 2 GB limit the knot at --detail 1024 (576 MiB) is built, and the driver builds the
// outline's pipelines beside it with room to spare; preparing and uploading it (about 1.2 GiB
// more) does not fit: a std::bad_alloc or a failed vkAllocateMemory, named either way.
TEST_F(FaultCliTest, OutOfMemoryUploadingAMesh) {
  if (kAddressSanitizer) GTEST_SKIP() << "ASan cannot run under an address-space limit";
  const ProcessResult result =
      render("--model builtin:knot --detail 1024 --no-pipeline-cache", addressSpaceLimit(2000000));
  expectFault(result, 1,
              {"celvk-render: uploading mesh 'knot' (8,388,608 vertices, 16,777,216 triangles) "
               "needs about ",
               "out of memory"});
  EXPECT_FALSE(contains(result.err, "bad_alloc")) << result.err;
}

TEST_F(FaultCliTest, SigintDuringALongRender) {
  expectCleanStop(folder_, SIGINT, "SIGINT");
}

TEST_F(FaultCliTest, SigtermDuringALongRender) {
  expectCleanStop(folder_, SIGTERM, "SIGTERM");
}

// Ctrl-C while an animated WebP's frames are encoded (a 1000-second turn at 60 fps): the
// frames so far are dropped with the encoder, and neither the file nor a temporary is left.
TEST_F(FaultCliTest, SigintDuringAnAnimation) {
  // The handler is the one SigintDuringALongRender checks under ASan too; this needs seconds
  // of ASan start-up and frames, which the suite's time budget keeps for other tests.
  if (kAddressSanitizer) GTEST_SKIP() << "the release build checks it";
  const std::filesystem::path target = folder_ / "turn.webp";
  ProcessResult result;
  for (int delay = 2000; delay <= 32000; delay *= 2) {
    result = renderAndSignal({"--size", "64x64", "--turntable", "1000", "--fps", "60", "--quiet",
                              "--sequence", target.string()},
                             SIGINT, std::chrono::milliseconds(delay), folder_.string() + "-anim");
    if (contains(result.err, "of the sequence")) break;  // stopped between frames, as meant
  }
  EXPECT_EQ(result.exitCode, 128 + SIGINT) << result.err;
  EXPECT_EQ(lineCount(result.err), 1u) << result.err;
  EXPECT_TRUE(contains(result.err, "celvk-render: interrupted by SIGINT after ")) << result.err;
  EXPECT_TRUE(contains(result.err, " frames of the sequence; no file written")) << result.err;
  EXPECT_TRUE(std::filesystem::is_empty(folder_)) << "a file was left behind";
}

}  // namespace
}  // namespace celvk::test

// The Vulkan instance, the optional validation messenger, the chosen physical device,
// the logical device, its graphics queue and the device's one pipeline cache (loaded from
// and saved to a file when asked: core/pipeline_cache.h). Owns nothing else; every other
// object is owned by whoever created it from this context and must die before it.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace celvk {

struct ContextOptions {
  // Khronos validation layer plus a debug-utils messenger that counts what it reports.
  // The default comes from the CMake option CELVK_ENABLE_VALIDATION; the environment
  // variable CELVK_VALIDATION=0/1 overrides it (see defaultContextOptions()).
  bool validation = false;
  // Adds synchronization validation (hazards between passes) to the layer.
  bool synchronizationValidation = true;
  // Adds GPU-assisted validation (the layer instruments shaders to catch out-of-bounds
  // descriptor and buffer accesses). Slow; with validation only. The environment variable
  // CELVK_GPU_AV=1 turns it on for any context, so that a test run can add it throughout.
  bool gpuAssistedValidation = false;
  // Picks a physical device by index ("1") or case-insensitive name substring
  // ("llvmpipe"); empty picks a real GPU when present, lavapipe otherwise.
  std::string deviceSelector;
  // Extra extensions a presenting app needs (surface, swapchain); the engine needs none.
  std::vector<const char*> instanceExtensions;
  std::vector<const char*> deviceExtensions;
  // On a CPU device (lavapipe), keep the memory the driver frees every frame in the
  // process instead of letting glibc return it to the kernel (core/cpu_driver_memory.h).
  // CELVK_KEEP_FREED_MEMORY=0 turns it off, to measure what it saves.
  bool keepFreedMemoryOnCpuDevice = true;
  // Where the pipeline cache persists between runs (one file per device and driver in it,
  // core/pipeline_cache.h); empty: the cache lives in memory only and nothing is read or
  // written. The apps pass defaultPipelineCacheFolder() unless --no-pipeline-cache.
  std::filesystem::path pipelineCacheFolder;
};

// Options from the build defaults and the environment: CELVK_VALIDATION, CELVK_DEVICE.
// (CELVK_GPU_AV is read by the Context itself, whatever options it is given.) No pipeline
// cache folder: tests and tools that do not ask for one never touch the user's cache.
ContextOptions defaultContextOptions();

// What the messenger saw; shared with the callback, so it outlives the instance.
struct ValidationCounters {
  std::atomic<unsigned> warnings{0};
  std::atomic<unsigned> errors{0};
  unsigned total() const { return warnings.load() + errors.load(); }
};

// One line per physical device, as shown when the selector matches none.
std::vector<std::string> describePhysicalDevices(VkInstance instance);

class Context {
 public:
  explicit Context(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
  VkDevice device() const { return device_; }
  VkQueue graphicsQueue() const { return graphicsQueue_; }
  uint32_t graphicsQueueFamily() const { return graphicsQueueFamily_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memoryProperties_; }
  // Bits of each timestamp that are meaningful on the graphics queue; 0: no timestamps.
  uint32_t timestampValidBits() const { return timestampValidBits_; }
  bool wireframeSupported() const { return wireframeSupported_; }
  bool validationEnabled() const { return validationEnabled_; }
  bool gpuAssistedValidationEnabled() const { return gpuAssistedValidationEnabled_; }
  // Whether this context raised malloc's thresholds for a CPU device (reports say so).
  bool freedMemoryKept() const { return freedMemoryKept_; }
  const ValidationCounters& validationCounters() const { return *counters_; }

  // The one pipeline cache of the device, for every vkCreate*Pipelines call. When the
  // options named a folder, it starts from that folder's file for this device, if the file
  // passed every check; a file that did not is ignored with one warning line on stderr.
  VkPipelineCache pipelineCache() const { return pipelineCache_; }
  // The file the cache is loaded from and saved to; empty without a folder.
  const std::filesystem::path& pipelineCacheFile() const { return pipelineCacheFile_; }
  // Writes the cache to pipelineCacheFile() (a temporary file renamed over it), creating
  // the folder if needed; does nothing without a folder or when the cache's data are what
  // the file already holds. Call it when a run ends well. A failure to write is one warning
  // line on stderr, never an error: the next run only builds its pipelines again.
  void savePipelineCache();

  // Records with `record` into a one-time command buffer, submits it and waits for it.
  // For uploads and other set-up work, never inside a frame loop.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record) const;

 private:
  void destroy() noexcept;

  // Declared in creation order; the destructor tears down in reverse, instance last, so
  // the validation layer can still report anything leaked.
  std::unique_ptr<ValidationCounters> counters_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue graphicsQueue_ = VK_NULL_HANDLE;
  VkPipelineCache pipelineCache_ = VK_NULL_HANDLE;
  VkCommandPool uploadPool_ = VK_NULL_HANDLE;
  std::filesystem::path pipelineCacheFile_;
  std::vector<std::uint8_t> savedPipelineCacheData_;  // what the file holds now, to skip rewrites
  uint32_t graphicsQueueFamily_ = 0;
  uint32_t timestampValidBits_ = 0;
  bool wireframeSupported_ = false;
  bool validationEnabled_ = false;
  bool gpuAssistedValidationEnabled_ = false;
  bool freedMemoryKept_ = false;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memoryProperties_{};
};

}  // namespace celvk

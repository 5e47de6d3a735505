// Instance, validation messenger, physical-device choice and device creation.
// Device choice: a selector (index or name) wins; otherwise the first discrete GPU, then
// integrated, virtual and CPU (lavapipe) devices. A device qualifies only with Vulkan 1.3,
// dynamic rendering, synchronization2 and a graphics queue.
#include "engine/core/context.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "engine/core/check.h"
#include "engine/core/cpu_driver_memory.h"
#include "engine/core/handle.h"
#include "engine/core/pipeline_cache.h"

#ifndef CELVK_VALIDATION_DEFAULT
#define CELVK_VALIDATION_DEFAULT 0
#endif

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CELVK_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CELVK_ADDRESS_SANITIZER 1
#endif
#ifdef CELVK_ADDRESS_SANITIZER
#include <dlfcn.h>
#include <link.h>
#endif

namespace celvk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
  auto* counters = static_cast<ValidationCounters*>(user);
  const char* label = "warning";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    counters->errors++;
    label = "error";
  } else {
    counters->warnings++;
  }
  std::fprintf(stderr, "celvk: vulkan validation %s: %s\n", label,
               data && data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;  // never abort the call: the counters make tests fail instead
}

#ifdef CELVK_ADDRESS_SANITIZER
// Sanitizer builds only: the loader dlclose()s the driver and the layers when the instance
// dies, before LeakSanitizer looks at the heap at exit, so their leaks would be reported as
// "<unknown module>" and could not be told from ours, nor suppressed by library name
// (tests/reliability/lsan.supp). Pinning them with RTLD_NODELETE keeps them mapped.
void pinVulkanLibraries() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void*) {
        const std::string name = info->dlpi_name ? info->dlpi_name : "";
        if (name.find("libvulkan_") != std::string::npos ||
            name.find("libVkLayer_") != std::string::npos)
          dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
}
#else
void pinVulkanLibraries() {}
#endif

bool layerAvailable(const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
    return std::strcmp(l.layerName, name) == 0;
  });
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "CPU";
    default:
      return "other";
  }
}

// Lower is preferred: a real GPU first, lavapipe last.
int typeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 3;
    default:
      return 4;
  }
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
  uint32_t count = 0;
  // The loader answers INITIALIZATION_FAILED when every driver it found has no device
  // (a Mesa hardware driver on a machine without that GPU): that is "no device".
  if (VkResult result = vkEnumeratePhysicalDevices(instance, &count, nullptr);
      result == VK_ERROR_INITIALIZATION_FAILED)
    return {};
  else
    VK_CHECK(result);
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
  return devices;
}

std::optional<uint32_t> graphicsFamily(VkPhysicalDevice device) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (uint32_t i = 0; i < count; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return i;
  return std::nullopt;
}

// Empty when the device can run celvk, otherwise why not.
std::string unsuitableReason(VkPhysicalDevice device) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device, &properties);
  if (properties.apiVersion < VK_API_VERSION_1_3) return "no Vulkan 1.3";
  VkPhysicalDeviceVulkan13Features features13{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
                                     .pNext = &features13};
  vkGetPhysicalDeviceFeatures2(device, &features);
  if (!features13.dynamicRendering) return "no dynamic rendering";
  if (!features13.synchronization2) return "no synchronization2";
  if (!features13.maintenance4) return "no maintenance4";
  if (!graphicsFamily(device)) return "no graphics queue";
  return {};
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

VkPhysicalDevice choosePhysicalDevice(VkInstance instance, const std::string& selector) {
  const std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
  if (devices.empty())
    throw Error(
        "no Vulkan device found: install a driver (scripts/install-deps.sh installs Mesa's "
        "lavapipe) or check VK_ICD_FILENAMES / VK_DRIVER_FILES");

  auto listing = [&] {
    std::string text;
    for (const std::string& line : describePhysicalDevices(instance)) text += "; " + line;
    return text;
  };

  if (!selector.empty()) {
    const bool isIndex = std::all_of(selector.begin(), selector.end(),
                                     [](unsigned char c) { return std::isdigit(c); });
    for (size_t i = 0; i < devices.size(); ++i) {
      VkPhysicalDeviceProperties properties;
      vkGetPhysicalDeviceProperties(devices[i], &properties);
      const bool matches =
          isIndex ? std::to_string(i) == selector
                  : lowercase(properties.deviceName).find(lowercase(selector)) != std::string::npos;
      if (!matches) continue;
      if (std::string reason = unsuitableReason(devices[i]); !reason.empty())
        throw Error("Vulkan device '" + selector + "' (" + properties.deviceName +
                    ") cannot run celvk: " + reason);
      return devices[i];
    }
    throw Error("no Vulkan device matches '" + selector + "' (CELVK_DEVICE or --device); found" +
                listing());
  }

  VkPhysicalDevice best = VK_NULL_HANDLE;
  int bestRank = 1 << 30;
  for (VkPhysicalDevice device : devices) {
    if (!unsuitableReason(device).empty()) continue;
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(device, &properties);
    if (typeRank(properties.deviceType) < bestRank) {
      best = device;
      bestRank = typeRank(properties.deviceType);
    }
  }
  if (best == VK_NULL_HANDLE)
    throw Error(
        "no Vulkan device supports Vulkan 1.3 with dynamic rendering and "
        "synchronization2; found" +
        listing());
  return best;
}

// A problem the run survives, as the app's own warnings look ("celvk-render: warning: ...");
// the engine does not know the app's name, glibc does.
void printWarning(const std::string& message) {
  std::fprintf(stderr, "%s: warning: %s\n", program_invocation_short_name, message.c_str());
}

// The cache's data; empty when the driver has no host memory left to copy them into
// (or, against the specification, returns not even its header).
std::vector<std::uint8_t> pipelineCacheData(VkDevice device, VkPipelineCache cache) {
  std::vector<std::uint8_t> data;
  for (;;) {
    std::size_t size = 0;
    VkResult result = vkGetPipelineCacheData(device, cache, &size, nullptr);
    if (result == VK_ERROR_OUT_OF_HOST_MEMORY) return {};
    VK_CHECK(result);
    data.resize(size);
    result = vkGetPipelineCacheData(device, cache, &size, data.data());
    // INCOMPLETE: the cache grew between the two calls (another thread made a pipeline).
    if (result == VK_INCOMPLETE) continue;
    if (result == VK_ERROR_OUT_OF_HOST_MEMORY) return {};
    VK_CHECK(result);
    data.resize(size);
    return data;
  }
}

bool environmentFlag(const char* name, bool fallback) {
  const char* value = std::getenv(name);
  if (!value || !*value) return fallback;
  const std::string text = lowercase(value);
  return !(text == "0" || text == "off" || text == "false" || text == "no");
}

}  // namespace

ContextOptions defaultContextOptions() {
  ContextOptions options;
  options.validation = environmentFlag("CELVK_VALIDATION", CELVK_VALIDATION_DEFAULT != 0);
  if (const char* device = std::getenv("CELVK_DEVICE")) options.deviceSelector = device;
  return options;
}

std::vector<std::string> describePhysicalDevices(VkInstance instance) {
  std::vector<std::string> lines;
  const std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
  for (size_t i = 0; i < devices.size(); ++i) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(devices[i], &properties);
    std::string line = std::to_string(i) + ": " + properties.deviceName + " [" +
                       deviceTypeName(properties.deviceType) + "]";
    if (std::string reason = unsuitableReason(devices[i]); !reason.empty())
      line += " (unsuitable: " + reason + ")";
    lines.push_back(line);
  }
  return lines;
}

Context::Context(const ContextOptions& options)
    : counters_(std::make_unique<ValidationCounters>()) {
  std::vector<const char*> layers;
  std::vector<const char*> extensions = options.instanceExtensions;
  validationEnabled_ = options.validation;
  if (validationEnabled_) {
    if (!layerAvailable(kValidationLayer))
      throw Error(std::string("validation was requested but ") + kValidationLayer +
                  " is not installed (Debian package vulkan-validationlayers; or set "
                  "CELVK_VALIDATION=0)");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  const VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
      .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
      .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
      .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
      .pfnUserCallback = onValidationMessage,
      .pUserData = counters_.get()};
  gpuAssistedValidationEnabled_ = validationEnabled_ && (options.gpuAssistedValidation ||
                                                         environmentFlag("CELVK_GPU_AV", false));
  std::vector<VkValidationFeatureEnableEXT> enabledFeatures;
  if (options.synchronizationValidation)
    enabledFeatures.push_back(VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT);
  if (gpuAssistedValidationEnabled_) {
    enabledFeatures.push_back(VK_VALIDATION_FEATURE_ENABLE_GPU_ASSISTED_EXT);
    // The layer binds its own descriptor set in the last slot; reserving it lowers the
    // reported maxBoundDescriptorSets by one so that no pipeline layout can collide with it.
    enabledFeatures.push_back(VK_VALIDATION_FEATURE_ENABLE_GPU_ASSISTED_RESERVE_BINDING_SLOT_EXT);
  }
  const VkValidationFeaturesEXT validationFeatures{
      .sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
      .pNext = &messengerInfo,
      .enabledValidationFeatureCount = static_cast<uint32_t>(enabledFeatures.size()),
      .pEnabledValidationFeatures = enabledFeatures.data()};

  const VkApplicationInfo appInfo{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                                  .pApplicationName = "celvk",
                                  .applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
                                  .pEngineName = "celvk",
                                  .engineVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
                                  .apiVersion = VK_API_VERSION_1_3};
  const VkInstanceCreateInfo instanceInfo{
      .sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
      .pNext = validationEnabled_ ? &validationFeatures : nullptr,
      .pApplicationInfo = &appInfo,
      .enabledLayerCount = static_cast<uint32_t>(layers.size()),
      .ppEnabledLayerNames = layers.data(),
      .enabledExtensionCount = static_cast<uint32_t>(extensions.size()),
      .ppEnabledExtensionNames = extensions.data()};
  if (VkResult result = vkCreateInstance(&instanceInfo, nullptr, &instance_);
      result == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw Error(
        "no Vulkan 1.3 driver found: install mesa-vulkan-drivers (scripts/install-deps.sh)");
  else if (result != VK_SUCCESS)
    throw VulkanError(result, "vkCreateInstance", __FILE__, __LINE__);
  pinVulkanLibraries();

  try {
    if (validationEnabled_) {
      auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
      VK_CHECK(create(instance_, &messengerInfo, nullptr, &messenger_));
    }

    physicalDevice_ = choosePhysicalDevice(instance_, options.deviceSelector);
    vkGetPhysicalDeviceProperties(physicalDevice_, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memoryProperties_);
    if (properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU &&
        options.keepFreedMemoryOnCpuDevice && environmentFlag("CELVK_KEEP_FREED_MEMORY", true))
      freedMemoryKept_ = keepFreedMemoryInProcess();
    graphicsQueueFamily_ = *graphicsFamily(physicalDevice_);
    {
      uint32_t count = 0;
      vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &count, nullptr);
      std::vector<VkQueueFamilyProperties> families(count);
      vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &count, families.data());
      timestampValidBits_ = families[graphicsQueueFamily_].timestampValidBits;
    }

    VkPhysicalDeviceFeatures supported;
    vkGetPhysicalDeviceFeatures(physicalDevice_, &supported);
    wireframeSupported_ = supported.fillModeNonSolid == VK_TRUE;

    const float priority = 1.0f;
    const VkDeviceQueueCreateInfo queueInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                            .queueFamilyIndex = graphicsQueueFamily_,
                                            .queueCount = 1,
                                            .pQueuePriorities = &priority};
    VkPhysicalDeviceVulkan13Features features13{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
        .synchronization2 = VK_TRUE,
        .dynamicRendering = VK_TRUE,
        // Required of every 1.3 device; SPIR-V 1.6 compute shaders size their workgroups
        // with LocalSizeId, which needs it on (deform.comp).
        .maintenance4 = VK_TRUE};
    const VkPhysicalDeviceFeatures2 features{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
        .pNext = &features13,
        .features = {.fillModeNonSolid = supported.fillModeNonSolid}};
    const VkDeviceCreateInfo deviceInfo{
        .sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
        .pNext = &features,
        .queueCreateInfoCount = 1,
        .pQueueCreateInfos = &queueInfo,
        .enabledExtensionCount = static_cast<uint32_t>(options.deviceExtensions.size()),
        .ppEnabledExtensionNames = options.deviceExtensions.data()};
    VK_CHECK(vkCreateDevice(physicalDevice_, &deviceInfo, nullptr, &device_));
    vkGetDeviceQueue(device_, graphicsQueueFamily_, 0, &graphicsQueue_);

    // Whatever the file holds has passed every check in readPipelineCacheFile before the
    // driver sees it: a driver may trust its own header and crash on a damaged body.
    if (!options.pipelineCacheFolder.empty()) {
      pipelineCacheFile_ = celvk::pipelineCacheFile(options.pipelineCacheFolder, properties_);
      PipelineCacheFileContents loaded = readPipelineCacheFile(pipelineCacheFile_, properties_);
      if (!loaded.problem.empty())
        printWarning("pipeline cache " + pipelineCacheFile_.string() + " " + loaded.problem +
                     "; ignored, starting with an empty cache");
      savedPipelineCacheData_ = std::move(loaded.data);
    }
    const VkPipelineCacheCreateInfo cacheInfo{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO,
        .initialDataSize = savedPipelineCacheData_.size(),
        .pInitialData = savedPipelineCacheData_.empty() ? nullptr : savedPipelineCacheData_.data()};
    VK_CHECK(vkCreatePipelineCache(device_, &cacheInfo, nullptr, &pipelineCache_));

    const VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                           .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                           .queueFamilyIndex = graphicsQueueFamily_};
    VK_CHECK(vkCreateCommandPool(device_, &poolInfo, nullptr, &uploadPool_));
  } catch (...) {
    destroy();  // a throwing constructor runs no destructor: tear down what exists
    throw;
  }
}

Context::~Context() {
  destroy();
}

void Context::destroy() noexcept {
  if (device_) {
    vkDeviceWaitIdle(device_);  // shutdown only; never in a frame loop
    if (uploadPool_) vkDestroyCommandPool(device_, uploadPool_, nullptr);
    if (pipelineCache_) vkDestroyPipelineCache(device_, pipelineCache_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  uploadPool_ = VK_NULL_HANDLE;
  pipelineCache_ = VK_NULL_HANDLE;
  device_ = VK_NULL_HANDLE;
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
  instance_ = VK_NULL_HANDLE;
}

void Context::savePipelineCache() {
  if (pipelineCacheFile_.empty()) return;
  std::vector<std::uint8_t> data = pipelineCacheData(device_, pipelineCache_);
  if (data.empty()) {
    printWarning("pipeline cache not saved: the driver gave no cache data");
    return;
  }
  if (data == savedPipelineCacheData_) return;  // lavapipe's header-only data, every run
  if (std::string problem = writePipelineCacheFile(pipelineCacheFile_, properties_, data);
      !problem.empty()) {
    printWarning("pipeline cache not saved: " + problem);
    return;
  }
  savedPipelineCacheData_ = std::move(data);
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) const {
  const VkCommandBufferAllocateInfo allocateInfo{
      .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
      .commandPool = uploadPool_,
      .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
      .commandBufferCount = 1};
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &allocateInfo, &commandBuffer));
  struct FreeOnExit {
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer buffer;
    ~FreeOnExit() { vkFreeCommandBuffers(device, pool, 1, &buffer); }
  } freeOnExit{device_, uploadPool_, commandBuffer};

  const VkCommandBufferBeginInfo beginInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                           .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  VK_CHECK(vkBeginCommandBuffer(commandBuffer, &beginInfo));
  record(commandBuffer);
  VK_CHECK(vkEndCommandBuffer(commandBuffer));

  const VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device_, &fenceInfo, nullptr, &fence));
  const FenceHandle fenceOwner(device_, fence);
  const VkCommandBufferSubmitInfo commandInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                              .commandBuffer = commandBuffer};
  const VkSubmitInfo2 submitInfo{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                                 .commandBufferInfoCount = 1,
                                 .pCommandBufferInfos = &commandInfo};
  VK_CHECK(vkQueueSubmit2(graphicsQueue_, 1, &submitInfo, fence));
  VK_CHECK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX));
}

}  // namespace celvk

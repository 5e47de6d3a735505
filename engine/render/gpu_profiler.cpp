// Query pools per frame slot, timestamps at pass boundaries and their non-blocking readout.
#include "engine/render/gpu_profiler.h"

#include <cassert>
#include <cstdlib>

#include "engine/core/check.h"
#include "engine/core/context.h"

namespace celvk {
namespace {

constexpr std::uint32_t kQueriesPerPass = 2;  // begin, end
constexpr std::uint32_t passIndex(Pass pass) {
  return static_cast<std::uint32_t>(pass);
}

static_assert(
    [] {
      for (std::size_t i = 0; i < kPasses.size(); ++i)
        if (static_cast<std::size_t>(kPasses[i].pass) != i) return false;
      return true;
    }(),
    "kPasses must list the passes in the order of enum Pass");

std::string versionText(std::uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
         std::to_string(VK_API_VERSION_MINOR(version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(version));
}

// driverVersion is vendor-encoded; NVIDIA packs 10.8.8.6 bits, Mesa and most others use
// VK_MAKE_VERSION's 10.10.12.
std::string driverVersionText(std::uint32_t vendorId, std::uint32_t version) {
  if (vendorId == 0x10DE)
    return std::to_string(version >> 22) + "." + std::to_string((version >> 14) & 0xFF) + "." +
           std::to_string((version >> 6) & 0xFF) + "." + std::to_string(version & 0x3F);
  return std::to_string(version >> 22) + "." + std::to_string((version >> 12) & 0x3FF) + "." +
         std::to_string(version & 0xFFF);
}

}  // namespace

TimestampSupport TimestampSupport::of(const Context& context) {
  return {.validBits = context.timestampValidBits(),
          .periodNs = context.properties().limits.timestampPeriod};
}

std::uint64_t timestampTicks(std::uint64_t begin, std::uint64_t end, std::uint32_t validBits) {
  const std::uint64_t mask = validBits >= 64 ? ~0ull : (1ull << validBits) - 1;
  return (end - begin) & mask;
}

void PassClock::begin(VkCommandBuffer commands, Pass pass) const {
  if (pool_ == VK_NULL_HANDLE) return;
  vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_,
                       passIndex(pass) * kQueriesPerPass);
}

void PassClock::end(VkCommandBuffer commands, Pass pass) const {
  if (pool_ == VK_NULL_HANDLE) return;
  vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_,
                       passIndex(pass) * kQueriesPerPass + 1);
  *recorded_ |= 1u << passIndex(pass);
}

GpuProfiler::GpuProfiler(const Context& context, std::uint32_t frameSlots)
    : GpuProfiler(context, frameSlots, TimestampSupport::of(context)) {}

GpuProfiler::GpuProfiler(const Context& context, std::uint32_t frameSlots, TimestampSupport support)
    : device_(context.device()), support_(support) {
  if (support.validBits == 0 || support.periodNs <= 0.0f) {
    disabledReason_ = std::string("GPU timestamps are not supported on the graphics queue of ") +
                      context.properties().deviceName +
                      " (timestampValidBits = " + std::to_string(support.validBits) +
                      "); GPU pass times are off, CPU frame times are still recorded";
    return;
  }
  const VkQueryPoolCreateInfo poolInfo{
      .sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
      .queryType = VK_QUERY_TYPE_TIMESTAMP,
      .queryCount = static_cast<std::uint32_t>(kPasses.size()) * kQueriesPerPass};
  for (std::uint32_t i = 0; i < frameSlots; ++i) {
    VkQueryPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateQueryPool(device_, &poolInfo, nullptr, &pool));
    pools_.emplace_back(device_, pool);
  }
  recorded_.assign(frameSlots, 0);
}

PassClock GpuProfiler::beginFrame(VkCommandBuffer commands, std::uint32_t slot) {
  if (!enabled()) return {};
  assert(slot < pools_.size());
  const VkQueryPool pool = pools_[slot].get();
  vkCmdResetQueryPool(commands, pool, 0,
                      static_cast<std::uint32_t>(kPasses.size()) * kQueriesPerPass);
  recorded_[slot] = 0;
  return PassClock(pool, &recorded_[slot]);
}

PassTimes GpuProfiler::collect(std::uint32_t slot) {
  PassTimes times{};
  if (!enabled()) return times;
  assert(slot < pools_.size());
  for (const PassInfo& info : kPasses) {
    const std::uint32_t pass = passIndex(info.pass);
    // Only passes recorded since the reset: reading a reset, never-written query is legal
    // but would count as unavailable forever.
    if (!(recorded_[slot] & (1u << pass))) continue;
    // Per query: the value, then the availability word (VK_QUERY_RESULT_WITH_AVAILABILITY_BIT).
    std::array<std::uint64_t, 2 * kQueriesPerPass> words{};
    const VkResult result =
        vkGetQueryPoolResults(device_, pools_[slot].get(), pass * kQueriesPerPass, kQueriesPerPass,
                              sizeof(words), words.data(), 2 * sizeof(std::uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
    if (result != VK_NOT_READY) VK_CHECK(result);
    if (result == VK_NOT_READY || words[1] == 0 || words[3] == 0) {
      ++unavailable_;
      continue;
    }
    const std::uint64_t mask = support_.validBits >= 64 ? ~0ull : (1ull << support_.validBits) - 1;
    PassTime time{.beginTicks = words[0] & mask, .endTicks = words[2] & mask};
    time.milliseconds = double(timestampTicks(time.beginTicks, time.endTicks, support_.validBits)) *
                        double(support_.periodNs) / 1e6;
    times[pass] = time;
  }
  recorded_[slot] = 0;
  return times;
}

DeviceDescription describeDevice(const Context& context) {
  VkPhysicalDeviceDriverProperties driver{.sType =
                                              VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                         .pNext = &driver};
  vkGetPhysicalDeviceProperties2(context.physicalDevice(), &properties);
  const VkPhysicalDeviceProperties& core = properties.properties;
  return {.name = core.deviceName,
          .driverName = driver.driverName,
          .driverInfo = driver.driverInfo,
          .driverVersion = driverVersionText(core.vendorID, core.driverVersion),
          .apiVersion = versionText(core.apiVersion),
          .freedMemoryKept = context.freedMemoryKept()};
}

std::string lavapipeThreads() {
  const char* value = std::getenv("LP_NUM_THREADS");
  return value ? value : "";
}

}  // namespace celvk

// GPU timestamps around each pass of a frame: one query pool per frame slot, a begin and an
// end timestamp per pass, results read after the slot's fence with the availability bit and
// never with VK_QUERY_RESULT_WAIT_BIT. It owns the pools and the tick arithmetic; which
// passes exist is the table below; when a frame is recorded is the frame loop's business.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/handle.h"

namespace celvk {

class Context;

// The timed passes. To time a new one (outline, composite, blit to the swapchain): add it
// here and to kPasses, then record it inside `clock.time(commands, Pass::X, [&] { ... })`.
enum class Pass : std::uint32_t { Frame, Skin, Shadow, Scene, Outline, Readback, Overlay, Present };

struct PassInfo {
  Pass pass;
  std::string_view name;
  std::string_view description;
};

inline constexpr std::array<PassInfo, 8> kPasses{{
    {Pass::Frame, "frame", "the whole command buffer of the frame"},
    {Pass::Skin, "skin",
     "skins and morph targets: the compute pre-pass that poses the deformed objects"},
    {Pass::Shadow, "shadow", "depth of the drawn objects into each casting light's shadow maps"},
    {Pass::Scene, "scene", "clear, draw every object into colour and depth, transitions"},
    {Pass::Outline, "outline",
     "the outline: Sobel edges blended over the colour, or the inverted hulls"},
    {Pass::Readback, "readback", "copy of the colour target into host memory"},
    {Pass::Overlay, "overlay",
     "celvk-demo's tuning overlay (Dear ImGui's draw lists) over the colour target"},
    {Pass::Present, "present",
     "copy (or blit, when formats differ) of the colour target into the swapchain image "
     "(celvk-demo)"},
}};

constexpr std::string_view passName(Pass pass) {
  return kPasses[static_cast<std::size_t>(pass)].name;
}

// What the queue can time. validBits 0 means no timestamps at all.
struct TimestampSupport {
  std::uint32_t validBits = 0;  // VkQueueFamilyProperties::timestampValidBits, graphics queue
  float periodNs = 1.0f;        // VkPhysicalDeviceLimits::timestampPeriod: nanoseconds per tick
  static TimestampSupport of(const Context& context);
};

// end - begin in ticks, modulo 2^validBits: only the low validBits of a timestamp count, and
// the counter may wrap between the two.
std::uint64_t timestampTicks(std::uint64_t begin, std::uint64_t end, std::uint32_t validBits);

// One pass of one frame, as the GPU timed it. Ticks are raw values masked to validBits.
struct PassTime {
  std::uint64_t beginTicks = 0;
  std::uint64_t endTicks = 0;
  double milliseconds = 0.0;
};

// Per pass (indexed by Pass); empty where the pass was not recorded or not yet available.
using PassTimes = std::array<std::optional<PassTime>, kPasses.size()>;

// Writes one frame slot's timestamps. A default PassClock writes nothing, so recording code
// brackets its passes whether or not anyone profiles.
class PassClock {
 public:
  PassClock() = default;

  // Every timestamp is written at ALL_COMMANDS: it waits for the work before it, so passes
  // are disjoint intervals within the frame on any device. On lavapipe any stage but
  // top-of-pipe flushes the rasterizer; at pass boundaries the barriers flush it anyway.
  void begin(VkCommandBuffer commands, Pass pass) const;
  void end(VkCommandBuffer commands, Pass pass) const;
  template <typename Record>
  void time(VkCommandBuffer commands, Pass pass, Record&& record) const {
    begin(commands, pass);
    record();
    end(commands, pass);
  }

 private:
  friend class GpuProfiler;
  PassClock(VkQueryPool pool, std::uint32_t* recorded) : pool_(pool), recorded_(recorded) {}
  VkQueryPool pool_ = VK_NULL_HANDLE;
  std::uint32_t* recorded_ = nullptr;  // the slot's bit per pass whose timestamps were written
};

class GpuProfiler {
 public:
  // Detects support from the context; without timestamps the profiler is off (enabled()
  // false, disabledReason() says why) and every clock it hands out writes nothing.
  GpuProfiler(const Context& context, std::uint32_t frameSlots);
  GpuProfiler(const Context& context, std::uint32_t frameSlots, TimestampSupport support);

  bool enabled() const { return !pools_.empty(); }
  const std::string& disabledReason() const { return disabledReason_; }
  const TimestampSupport& support() const { return support_; }

  // Resets `slot`'s queries and returns its clock. Record outside any rendering, first in
  // the frame's command buffer; the slot's previous results must have been collected.
  PassClock beginFrame(VkCommandBuffer commands, std::uint32_t slot);

  // The slot's timestamps; call after its submission's fence signalled. Never waits: a
  // timestamp that is not available is left empty and counted in unavailable().
  PassTimes collect(std::uint32_t slot);

  std::uint64_t unavailable() const { return unavailable_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  TimestampSupport support_;
  std::string disabledReason_;
  std::vector<QueryPoolHandle> pools_;   // per slot: begin and end query of every pass
  std::vector<std::uint32_t> recorded_;  // per slot: bit per pass written since beginFrame
  std::uint64_t unavailable_ = 0;
};

// What timings were measured on, for reports.
struct DeviceDescription {
  std::string name;              // "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string driverName;        // "llvmpipe"
  std::string driverInfo;        // "Mesa 22.3.6 (LLVM 15.0.6)"
  std::string driverVersion;     // decoded VkPhysicalDeviceProperties::driverVersion
  std::string apiVersion;        // "1.3.230"
  bool freedMemoryKept = false;  // malloc keeps what a CPU driver frees (Context says why)
};

DeviceDescription describeDevice(const Context& context);

// LP_NUM_THREADS (lavapipe's rasterizer threads) as set, empty when unset: every timing
// on lavapipe depends on it, so every report records it.
std::string lavapipeThreads();

}  // namespace celvk

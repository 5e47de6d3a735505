// Counts of the Vulkan objects alive right now, for leak checks (the soak test): every
// handle owned by a DeviceHandle (core/handle.h) and every allocation made by core/memory.
// Objects the Context owns itself (instance, device, its upload pool) and what a pool owns
// (command buffers, descriptor sets) are not counted: they live and die with their owner.
// Header-only, relaxed atomics: a few nanoseconds per create or destroy.
#pragma once

#include <atomic>
#include <cstdint>

namespace celvk {

struct LiveObjectCounts {
  std::int64_t handles = 0;         // DeviceHandle owners holding a handle, memory included
  std::int64_t allocations = 0;     // vkAllocateMemory calls not yet freed
  std::int64_t allocatedBytes = 0;  // their total size

  friend bool operator==(const LiveObjectCounts&, const LiveObjectCounts&) = default;
};

namespace live_objects {

inline std::atomic<std::int64_t> handles{0};
inline std::atomic<std::int64_t> allocations{0};
inline std::atomic<std::int64_t> allocatedBytes{0};

}  // namespace live_objects

inline LiveObjectCounts liveObjectCounts() {
  return {.handles = live_objects::handles.load(std::memory_order_relaxed),
          .allocations = live_objects::allocations.load(std::memory_order_relaxed),
          .allocatedBytes = live_objects::allocatedBytes.load(std::memory_order_relaxed)};
}

}  // namespace celvk

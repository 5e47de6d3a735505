// Running out of memory as a user-facing error like any other: the message says what was
// being built and how much it needed ("building builtin:knot at detail 1024 needs 384 MiB of
// vertices and 192 MiB of indices: out of memory"). The places that allocate in proportion
// to the input (meshes, models, images, device memory) turn std::bad_alloc and Vulkan's
// out-of-memory results into an OutOfMemoryError; each app's main still catches a stray
// std::bad_alloc as its last resort.
#pragma once

#include <cstdint>
#include <new>
#include <string>

#include "engine/core/check.h"

namespace celvk {

class OutOfMemoryError : public Error {
 public:
  using Error::Error;
};

// "512 bytes", "3.4 KiB", "320 MiB", "3.1 GiB": three significant digits at most.
std::string formatBytes(std::uint64_t bytes);

// "8,388,608": counts in messages, readable at a glance.
std::string formatCount(std::uint64_t count);

// Runs `build`; a std::bad_alloc inside it becomes OutOfMemoryError("<what> needs <need>:
// out of memory"), where `need` says how much (formatBytes of the estimate, with its parts).
// An OutOfMemoryError from deeper down (a device allocation) is kept and given `what`.
template <typename Build>
decltype(auto) explainOutOfMemory(const std::string& what, const std::string& need, Build&& build) {
  try {
    return build();
  } catch (const std::bad_alloc&) {
    throw OutOfMemoryError(what + " needs " + need + ": out of memory");
  } catch (const OutOfMemoryError& inner) {
    throw OutOfMemoryError(what + " needs " + need + ": " + inner.what());
  }
}

}  // namespace celvk

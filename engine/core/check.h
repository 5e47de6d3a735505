// Error handling for the whole engine (house rule 6).
// VK_CHECK turns an unexpected VkResult into a VulkanError naming the call, the result
// and file:line; expected codes are handled by name at the call site, never here.
// celvk::Error is the user-facing failure (missing file, bad flag, unsupported device):
// its message is one line a user can act on, printed by each main's single catch.
#pragma once

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace celvk {

// A failure the user can do something about; what() is a single line.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A Vulkan call failed with a code the caller did not expect.
class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const char* call, const char* file, int line);
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

// The enum's name ("VK_ERROR_DEVICE_LOST"), or its number when unknown.
std::string resultName(VkResult result);

}  // namespace celvk

#define VK_CHECK(call)                                                     \
  do {                                                                     \
    const VkResult celvkResult_ = (call);                                  \
    if (celvkResult_ != VK_SUCCESS)                                        \
      throw ::celvk::VulkanError(celvkResult_, #call, __FILE__, __LINE__); \
  } while (false)

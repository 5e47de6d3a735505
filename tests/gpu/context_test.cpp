// The context's contract: the validation messenger really counts, and device selection
// either finds the asked-for device or says which devices exist.
#include <cstring>

#include <gtest/gtest.h>

#include "engine/core/check.h"
#include "tests/support/gpu_environment.h"

namespace celvk::test {
namespace {

TEST(ContextTest, MessengerCountsWarningsAndErrors) {
  Context context(testContextOptions());
  ASSERT_TRUE(context.validationEnabled());
  auto submit = reinterpret_cast<PFN_vkSubmitDebugUtilsMessageEXT>(
      vkGetInstanceProcAddr(context.instance(), "vkSubmitDebugUtilsMessageEXT"));
  ASSERT_NE(submit, nullptr);
  const VkDebugUtilsMessengerCallbackDataEXT data{
      .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CALLBACK_DATA_EXT,
      .pMessage = "celvk test: an injected message (expected in this test)"};
  submit(context.instance(), VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT,
         VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT, &data);
  EXPECT_EQ(context.validationCounters().warnings.load(), 1u);
  submit(context.instance(), VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
         VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT, &data);
  EXPECT_EQ(context.validationCounters().errors.load(), 1u);
}

TEST(ContextTest, ValidationLayerReportsRealMisuse) {
  Context context(testContextOptions());
  // A buffer with no usage bits is invalid (VUID-VkBufferCreateInfo-usage-requiredbitmask);
  // the layer must report it, or every "zero messages" check in the suite proves nothing.
  const VkBufferCreateInfo bufferInfo{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                      .size = 16,
                                      .usage = 0,
                                      .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
  VkBuffer buffer = VK_NULL_HANDLE;
  const unsigned before = context.validationCounters().errors.load();
  if (vkCreateBuffer(context.device(), &bufferInfo, nullptr, &buffer) == VK_SUCCESS)
    vkDestroyBuffer(context.device(), buffer, nullptr);
  EXPECT_GT(context.validationCounters().errors.load(), before);
}

TEST(ContextTest, UnknownDeviceSelectorListsTheDevices) {
  ContextOptions options = testContextOptions();
  options.deviceSelector = "no-such-gpu-anywhere";
  try {
    Context context(options);
    FAIL() << "a context was created for a device that does not exist";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("no-such-gpu-anywhere"), std::string::npos) << message;
    EXPECT_NE(message.find("0: "), std::string::npos) << "the message lists no device: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  }
}

TEST(ContextTest, SelectsByIndexAndByName) {
  const std::string chosenName = gpu().context.properties().deviceName;
  ContextOptions byName = testContextOptions();
  byName.deviceSelector = chosenName.substr(0, std::min<std::size_t>(chosenName.size(), 8));
  Context named(byName);
  EXPECT_STREQ(named.properties().deviceName, chosenName.c_str());

  ContextOptions byIndex = testContextOptions();
  byIndex.deviceSelector = std::to_string(0);
  Context indexed(byIndex);
  EXPECT_TRUE(indexed.properties().apiVersion >= VK_API_VERSION_1_3);
}

TEST(ContextTest, DeviceHasWhatTheRendererNeeds) {
  const Context& context = gpu().context;
  EXPECT_GE(context.properties().apiVersion, VK_API_VERSION_1_3);
  EXPECT_GE(context.properties().limits.maxPushConstantsSize, 128u);
  EXPECT_GE(context.properties().limits.maxImageDimension2D, 4096u);
}

}  // namespace
}  // namespace celvk::test

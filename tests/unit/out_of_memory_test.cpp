// Out-of-memory messages: sizes and counts as printed, and explainOutOfMemory turning a
// std::bad_alloc (or a deeper OutOfMemoryError) into one line saying what needed how much.
#include <new>
#include <stdexcept>

#include <gtest/gtest.h>

#include "engine/core/out_of_memory.h"

namespace celvk {
namespace {

TEST(OutOfMemory, BytesAndCountsReadAtAGlance) {
  EXPECT_EQ(formatBytes(0), "0 bytes");
  EXPECT_EQ(formatBytes(1023), "1023 bytes");
  EXPECT_EQ(formatBytes(1536), "1.5 KiB");
  EXPECT_EQ(formatBytes(std::uint64_t(320) << 20), "320 MiB");
  EXPECT_EQ(formatBytes(std::uint64_t(3400) << 20), "3.3 GiB");
  EXPECT_EQ(formatBytes(std::uint64_t(5) << 40), "5.0 TiB");
  EXPECT_EQ(formatCount(0), "0");
  EXPECT_EQ(formatCount(999), "999");
  EXPECT_EQ(formatCount(1000), "1,000");
  EXPECT_EQ(formatCount(8388608), "8,388,608");
}

TEST(OutOfMemory, BadAllocBecomesOneLineSayingWhatNeededHowMuch) {
  try {
    explainOutOfMemory("building the thing", "2.0 GiB", []() -> int { throw std::bad_alloc(); });
    FAIL() << "nothing was thrown";
  } catch (const OutOfMemoryError& error) {
    EXPECT_STREQ(error.what(), "building the thing needs 2.0 GiB: out of memory");
  }
  EXPECT_EQ(explainOutOfMemory("adding", "nothing", [] { return 1 + 2; }), 3);
}

TEST(OutOfMemory, DeeperOutOfMemoryErrorsAreNamedAndOtherErrorsPass) {
  try {
    explainOutOfMemory("uploading mesh 'm'", "about 1.0 GiB", [] {
      throw OutOfMemoryError("allocating 512 MiB of device memory: out of memory");
    });
    FAIL() << "nothing was thrown";
  } catch (const OutOfMemoryError& error) {
    EXPECT_STREQ(error.what(),
                 "uploading mesh 'm' needs about 1.0 GiB: allocating 512 MiB of device memory: out "
                 "of memory");
  }
  EXPECT_THROW(explainOutOfMemory("x", "y", [] { throw Error("a bad file"); }), Error);
  try {
    explainOutOfMemory("x", "y", [] { throw Error("a bad file"); });
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "a bad file");  // not an out-of-memory message
  }
}

}  // namespace
}  // namespace celvk

#include "src/config/frame_size.h"

#include <gtest/gtest.h>

namespace swarmsense {
namespace {

TEST(FrameSize, ReadsEvenSizesWithinTheLimits) {
  const std::optional<FrameSize> hd = ParseFrameSize("1280x720");
  ASSERT_TRUE(hd);
  EXPECT_EQ(hd->width, 1280);
  EXPECT_EQ(hd->height, 720);
  EXPECT_TRUE(ParseFrameSize("16x16"));
  EXPECT_TRUE(ParseFrameSize("4096x4096"));  // the renderer's largest
  EXPECT_TRUE(ParseFrameSize("3840x2160"));  // 4K UHD
}

TEST(FrameSize, RefusesWrapAroundSignsAndOddSizes) {
  // 4294967312 = 2^32 + 16 was read as 16 by sscanf("%d")
  for (const char* bad : {"4294967312x16", "16x4294967312", "99999999999999999999x16",
                          "-16x16",        "+16x16",        " 16x16",
                          "16x16 ",        "16 x16",        "16X16",
                          "16x",           "x16",           "",
                          "15x16",         "16x15",         "14x16",
                          "4098x16",       "16x4098",       "7680x4320",
                          "1280x720x3",    "0x10x16",       "1e3x16"})
    EXPECT_FALSE(ParseFrameSize(bad)) << "'" << bad << "'";
}

TEST(FrameSize, RuleNamesTheLimits) {
  EXPECT_EQ(FrameSizeRule(), "WIDTHxHEIGHT, both even and in 16..4096 (e.g. 1280x720)");
}

}  // namespace
}  // namespace swarmsense

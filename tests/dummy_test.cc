#include <gtest/gtest.h>
TEST(Dummy, Works) { EXPECT_EQ(1, 1); }

// JSON text (src/core/json_text.h) against values written by hand.
#include "src/core/json_text.h"

#include <gtest/gtest.h>

#include <limits>

namespace swarmsense {
namespace {

TEST(JsonText, EscapesQuotesBackslashesSlashesAndControlCharacters) {
  // a"b\c</d<newline>: \" and \\ escaped, / as \/ (so "</script>" cannot end a page's
  // script), a control character as a space
  EXPECT_EQ(Json(std::string("a\"b\\c</d\n")), "\"a\\\"b\\\\c<\\/d \"");
  EXPECT_EQ(Json(std::string()), "\"\"");
}

TEST(JsonText, NumbersAndLists) {
  EXPECT_EQ(Json(0.5), "0.5");
  EXPECT_EQ(Json(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(Json(std::vector<std::string>{"kinematic", "aquatic"}), "[\"kinematic\",\"aquatic\"]");
  EXPECT_EQ(Json(std::vector<double>{1, 2.25}), "[1,2.25]");
  EXPECT_EQ(Json(std::vector<std::string>{}), "[]");
}

}  // namespace
}  // namespace swarmsense

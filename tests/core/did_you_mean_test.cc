#include "src/core/did_you_mean.h"

#include <gtest/gtest.h>

namespace swarmsense {
namespace {

TEST(DidYouMean, EditDistanceCountsSingleEdits) {
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);  // k->s, e->i, +g
  EXPECT_EQ(EditDistance("evolv", "evolve"), 1);    // one insertion
  EXPECT_EQ(EditDistance("", "abc"), 3);
  EXPECT_EQ(EditDistance("same", "same"), 0);
  EXPECT_EQ(EditDistance("generatoins", "generations"), 2);  // a swap is two substitutions
}

TEST(DidYouMean, ClosestWordAllowsMoreEditsForLongerWords) {
  const std::vector<std::string> verbs = {"evolve", "evaluate", "replay", "render", "report"};
  EXPECT_EQ(ClosestWord("evolv", verbs), "evolve");
  EXPECT_EQ(ClosestWord("rendr", verbs), "render");
  // 4 letters allow 1 edit: "rply" is 2 from "replay" and no prefix of anything
  EXPECT_EQ(ClosestWord("rply", verbs), "");
  // "reprot" is 2 from "report" (6 letters allow 2) and 3 from "replay"
  EXPECT_EQ(ClosestWord("reprot", verbs), "report");
  EXPECT_EQ(ClosestWord("frobnicate", verbs), "");
}

TEST(DidYouMean, AnAbbreviationNamesTheWordItStarts) {
  const std::vector<std::string> flags = {"generations", "population", "samples"};
  // "pop" is 7 edits from "population", but starts it
  EXPECT_EQ(ClosestWord("pop", flags), "population");
  // two letters are too few to guess from
  EXPECT_EQ(ClosestWord("po", flags), "");
}

TEST(DidYouMean, TiesGoToTheEarlierCandidate) {
  // "cat" is one edit from both
  EXPECT_EQ(ClosestWord("cat", {"cut", "cot"}), "cut");
  EXPECT_EQ(ClosestWord("cat", {"cot", "cut"}), "cot");
}

TEST(DidYouMean, MessageTextHasThePrefix) {
  EXPECT_EQ(DidYouMean("popul", {"population"}, "--"), " (did you mean '--population'?)");
  EXPECT_EQ(DidYouMean("zzz", {"population"}), "");
}

}  // namespace
}  // namespace swarmsense

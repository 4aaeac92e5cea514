// The style file's `render:` section is read strictly: defaults when absent, values when
// given, and an error naming the file and key for anything unknown.
#include "renderers/render_style.h"

#include <gtest/gtest.h>

#include "src/config/config_node.h"
#include "src/core/input_error.h"

namespace swarmsense {
namespace {

RenderStyle Read(const std::string& text) {
  return ReadRenderStyle(ParseYaml(text, "s.yaml"), "s.yaml");
}

TEST(RenderStyle, DefaultsWhenAbsent) {
  const RenderStyle style = Read("{}");
  EXPECT_FALSE(style.nice);
  EXPECT_TRUE(style.sectors && style.wall_sectors && style.trails && style.links &&
              style.estimates && style.thrusts && style.text);
  EXPECT_EQ(style.trail_seconds, 30);
}

TEST(RenderStyle, ReadsEveryKey) {
  const RenderStyle style = Read(
      "render:\n  quality: nice\n  sectors: false\n  wall_sectors: false\n  trails: false\n"
      "  trail_seconds: 0\n  links: false\n  estimates: false\n  thrusts: false\n"
      "  text: false\n");
  EXPECT_TRUE(style.nice);
  EXPECT_FALSE(style.sectors || style.wall_sectors || style.trails || style.links ||
               style.estimates || style.thrusts || style.text);
  EXPECT_EQ(style.trail_seconds, 0);
}

TEST(RenderStyle, UnknownKeysAndBadValuesAreErrors) {
  try {
    Read("render:\n  shadows: true\n");
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("shadows"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Read("render:\n  quality: ultra\n"), InputError);
  EXPECT_THROW(Read("render:\n  trails: maybe\n"), InputError);
  EXPECT_THROW(Read("colours: {}\n"), InputError);
}

}  // namespace
}  // namespace swarmsense

// What the renderer writes and draws so that a frame reads at any size: the font scale, the
// scale bar (length by hand from the camera model of episode_renderer.h), the legend's
// swatches, minimum on-screen sizes with a heading mark, estimates as crosses, and labels.
#include "renderers/annotations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "renderers/episode_renderer.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {
namespace {

// A 4 x 4 m floor, a robot 1 cm in radius (planar joints) and a prey 1 cm in radius (mocap).
constexpr char kTinyScene[] = R"(
<mujoco model="tiny">
  <option timestep="0.02" gravity="0 0 0"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.8 0.8 0.8 1"/>
    <body name="robot" pos="0 0 0.01">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <geom type="cylinder" size="0.01 0.005" rgba="0.85 0.2 0.15 1"/>
    </body>
    <body name="prey" mocap="true" pos="0 0 0.005">
      <geom type="cylinder" size="0.01 0.005" rgba="0.1 0.65 0.1 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>)";

constexpr int kWidth = 320, kHeight = 240;
// the camera by hand (as episode_renderer_test.cc): half extent (2, 2) in a 4:3 frame shows a
// half height of 1.03 x 2 = 2.06 m: 120 / 2.06 = 58.25 px per metre
constexpr double kScale = 120 / 2.06;

std::pair<int, int> PixelOf(double x, double y) {
  return {static_cast<int>(std::floor(kWidth / 2.0 + x * kScale)),
          static_cast<int>(std::floor(kHeight / 2.0 - y * kScale))};
}

// "(r, g, b)" of a pixel, for messages.
std::string Rgb(const uint8_t* p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
}

bool Near(const uint8_t* p, double r, double g, double b, double tolerance = 10) {
  return std::abs(p[0] - 255 * r) < tolerance && std::abs(p[1] - 255 * g) < tolerance &&
         std::abs(p[2] - 255 * b) < tolerance;
}

// Pixels of colour (r, g, b) in columns [u0, u1) x rows [v0, v1).
int CountColour(const Image& image, int u0, int u1, int v0, int v1, double r, double g, double b) {
  int n = 0;
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) n += Near(image.Pixel(u, v), r, g, b);
  return n;
}

class AnnotationsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = CompileMjcf(kTinyScene, "tiny.xml", "test scene");
    data_ = MakeData(model_.get());
    // the robot at (-1, 0.5) heading +x, the prey at (0.8, -0.9)
    data_->qpos[0] = -1.0;
    data_->qpos[1] = 0.5;
    view_.markers.push_back({0, Vec2(0.8, -0.9), true});
    view_.robots.push_back(Vec2(-1.0, 0.5));
    view_.frame_half_extent = Vec2(2, 2);
  }
  static RenderStyle Only(bool text) {
    RenderStyle style;
    style.sectors = style.trails = style.links = style.estimates = false;
    style.text = text;
    return style;
  }
  ModelPtr model_;
  DataPtr data_;
  SceneView view_;
};

TEST(FontScale, AboutOneHundredPercentPer480Pixels) {
  EXPECT_EQ(FontScale(240), 50);
  EXPECT_EQ(FontScale(360), 100);  // 75 %: a tie goes up
  EXPECT_EQ(FontScale(480), 100);
  EXPECT_EQ(FontScale(720), 150);
  EXPECT_EQ(FontScale(1080), 250);  // 225 % goes up
  EXPECT_EQ(FontScale(4000), 300);
  EXPECT_EQ(FontScale(16), 50);
}

TEST(ScaleBar, TheLongestOneTwoOrFiveTimesAPowerOfTenThatFits) {
  EXPECT_DOUBLE_EQ(ScaleBarMetres(58.25, 64), 1);     // 1.099 m fit
  EXPECT_DOUBLE_EQ(ScaleBarMetres(100, 199), 1);      // 1.99 m
  EXPECT_DOUBLE_EQ(ScaleBarMetres(100, 200), 2);      // exactly 2 m
  EXPECT_DOUBLE_EQ(ScaleBarMetres(1, 600), 500);      // 600 m
  EXPECT_DOUBLE_EQ(ScaleBarMetres(10, 0.45), 0.02);   // 4.5 cm
  EXPECT_DOUBLE_EQ(ScaleBarMetres(1000, 0.5), 1e-3);  // less than 1 mm: 1 mm
}

TEST_F(AnnotationsTest, ScaleBarIsOneMetreAt58PixelsPerMetre) {
  EpisodeRenderer renderer(kTinyScene, kWidth, kHeight, Only(true));
  const Image& image = renderer.Render(data_.get(), view_, 0);
  // 320 / 5 = 64 px at most: 1 m = round(58.25) = 58 px; margin 240 / 60 = 4 px; the bar's
  // bottom-left corner 8 px from the image's: columns 8..65, rows 240 - 8 - 4 = 228..231
  int dark = 0;
  for (int u = 0; u < 120; ++u) dark += image.Pixel(u, 230)[0] < 60;
  EXPECT_EQ(dark, 58);
  EXPECT_LT(image.Pixel(8, 230)[0], 60);
  EXPECT_LT(image.Pixel(65, 230)[0], 60);
  EXPECT_GT(image.Pixel(66, 230)[0], 150);
}

TEST_F(AnnotationsTest, LegendShowsTheColoursOnScreenOnly) {
  RenderStyle style = Only(true);
  style.links = style.estimates = true;
  constexpr int w = 640, h = 480;
  EpisodeRenderer renderer(kTinyScene, w, h, style);
  // no links and no estimates in the view: robot and prey swatches only, in the bottom-right
  // quarter (the links' teal and the estimates' magenta nowhere there)
  const Image& plain = renderer.Render(data_.get(), view_, 0);
  EXPECT_GT(CountColour(plain, w / 2, w, h / 2, h, 0.85, 0.2, 0.15), 4) << "robot swatch";
  EXPECT_GT(CountColour(plain, w / 2, w, h / 2, h, 0.1, 0.65, 0.1), 4) << "prey swatch";
  EXPECT_EQ(CountColour(plain, w / 2, w, h / 2, h, 0.0, 0.6, 0.55), 0);
  EXPECT_EQ(CountColour(plain, w / 2, w, h / 2, h, 0.9, 0.0, 0.75), 0);
  // a link and an estimate far from that quarter: their swatches appear
  view_.links.push_back({Vec2(-1.5, 1.5), Vec2(-0.5, 1.5)});
  view_.estimates.push_back(Vec2(-1.5, 1.0));
  const Image& both = renderer.Render(data_.get(), view_, 0);
  EXPECT_GT(CountColour(both, w / 2, w, h / 2, h, 0.0, 0.6, 0.55), 4) << "message swatch";
  EXPECT_GT(CountColour(both, w / 2, w, h / 2, h, 0.9, 0.0, 0.75), 4) << "estimate swatch";
  // below 360 px there is no room for a legend: no robot swatch in that quarter at 320x240
  EpisodeRenderer small(kTinyScene, kWidth, kHeight, style);
  const Image& tiny = small.Render(data_.get(), view_, 0);
  EXPECT_EQ(CountColour(tiny, kWidth / 2, kWidth, kHeight / 2, kHeight, 0.85, 0.2, 0.15), 0);
}

TEST_F(AnnotationsTest, TinyBodiesGrowToTheMinimumWithAHeadingMark) {
  EpisodeRenderer renderer(kTinyScene, kWidth, kHeight, Only(false));
  const Image& image = renderer.Render(data_.get(), view_, 0);
  // 1 cm is 0.58 px; at 240 px the minimum radii are 3 px (robots) and 2 px (preys)
  const auto [u, v] = PixelOf(-1, 0.5);
  EXPECT_TRUE(Near(image.Pixel(u, v - 2), 0.85, 0.2, 0.15)) << "robot disc, 2 px above: " << Rgb(image.Pixel(u, v - 2));
  EXPECT_TRUE(Near(image.Pixel(u, v + 2), 0.85, 0.2, 0.15)) << "robot disc, 2 px below: " << Rgb(image.Pixel(u, v + 2));
  EXPECT_TRUE(Near(image.Pixel(u, v + 5), 0.8, 0.8, 0.8)) << "floor 5 px below";
  // the heading mark along +x from 1.5 to 5.1 px (0.5 and 1.7 x 3 px), 1 px wide
  bool mark = false;
  for (int row = v - 1; row <= v + 1; ++row) mark |= image.Pixel(u + 4, row)[0] < 60;
  EXPECT_TRUE(mark) << "heading mark 4 px right of the centre";
  EXPECT_TRUE(Near(image.Pixel(u - 5, v), 0.8, 0.8, 0.8)) << "no mark behind the robot";
  const auto [pu, pv] = PixelOf(0.8, -0.9);
  EXPECT_TRUE(Near(image.Pixel(pu + 1, pv + 1), 0.1, 0.65, 0.1)) << "prey disc";
  EXPECT_TRUE(Near(image.Pixel(pu + 4, pv), 0.8, 0.8, 0.8)) << "floor 4 px from the prey";
}

TEST_F(AnnotationsTest, EstimatesAreMagentaCrosses) {
  RenderStyle style = Only(false);
  style.estimates = true;
  EpisodeRenderer renderer(kTinyScene, kWidth, kHeight, style);
  view_.estimates.push_back(Vec2(0.5, 0.5));
  const Image& image = renderer.Render(data_.get(), view_, 0);
  // 1.5 x 0.012 x 2 = 0.036 m from the centre to each tip (2.1 px): the centre and a pixel on
  // a diagonal are magenta, the pixel 2 px straight above the centre is floor
  const auto [u, v] = PixelOf(0.5, 0.5);
  EXPECT_TRUE(Near(image.Pixel(u, v), 0.9, 0.0, 0.75, 40)) << "centre";
  EXPECT_TRUE(Near(image.Pixel(u, v - 3), 0.8, 0.8, 0.8)) << "3 px above the centre";
}

TEST_F(AnnotationsTest, ALabelIsWrittenBelowRightOfItsPlace) {
  EpisodeRenderer renderer(kTinyScene, kWidth, kHeight, Only(true));
  const std::vector<uint8_t> without = renderer.Render(data_.get(), view_, 0).rgb;
  view_.labels.push_back({Vec2(0.2, 1.0), "nest"});
  const Image& with = renderer.Render(data_.get(), view_, 0);
  // every changed pixel lies right of and below (0.2, 1.0) (pixel (171, 61)), within 100 px
  const auto [u, v] = PixelOf(0.2, 1.0);
  int changed = 0, outside = 0;
  for (int row = 0; row < kHeight; ++row)
    for (int column = 0; column < kWidth; ++column) {
      const size_t i = 3 * (static_cast<size_t>(row) * kWidth + column);
      if (without[i] == with.rgb[i] && without[i + 1] == with.rgb[i + 1]) continue;
      ++changed;
      outside += column < u || row < v || column > u + 100 || row > v + 100;
    }
  EXPECT_GT(changed, 20);
  EXPECT_EQ(outside, 0);
}

TEST_F(AnnotationsTest, TextCoversLittleOfTheFrameAtAnySize) {
  view_.caption = "preys 3  range 1.95 m  opening 45 deg";
  for (const auto& [w, h] : {std::make_pair(320, 240), std::make_pair(1280, 720)}) {
    EpisodeRenderer off(kTinyScene, w, h, Only(false)), on(kTinyScene, w, h, Only(true));
    const std::vector<uint8_t> a = off.Render(data_.get(), view_, 12).rgb;
    const std::vector<uint8_t>& b = on.Render(data_.get(), view_, 12).rgb;
    size_t changed = 0;
    for (size_t i = 0; i < a.size(); i += 3) changed += a[i] != b[i] || a[i + 1] != b[i + 1];
    const double share = static_cast<double>(changed) / (w * h);
    // before this (one item a line, 100 % font at any height) the box alone covered about half
    // of a 320x240 frame; now 16.5 % there and 4.1 % at 1280x720 (text box and scale bar)
    EXPECT_GT(share, 0.01) << w << "x" << h;
    EXPECT_LT(share, 0.2) << w << "x" << h;
  }
}

}  // namespace
}  // namespace swarmsense

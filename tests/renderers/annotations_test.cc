// What the renderer writes and draws so that a frame reads at any size: the font scale, the
// scale bar (length by hand from the camera model of episode_renderer.h), the annotations in
// their bands beside the world, the legend's swatches and their shapes, a legend fixed by
// FixContents, the fitness's fixed format, minimum on-screen sizes with a heading mark,
// estimates as crosses, and labels.
#include "renderers/annotations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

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

// Pixels per metre of the 4 x 4 m frame in a w x h image with annotation bands `band` px wide
// (episode_renderer.h): the half height 1.03 x max(2, 2 h / (w - 2 band)).
double ScaleWithBands(int w, int h, int band) {
  return (h / 2.0) / (1.03 * std::max(2.0, 2.0 * h / (w - 2.0 * band)));
}

// "(r, g, b)" of a pixel, for messages.
std::string Rgb(const uint8_t* p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
         ")";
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

TEST_F(AnnotationsTest, ScaleBarFitsItsBand) {
  EpisodeRenderer renderer(kTinyScene, kWidth, kHeight, Only(true));
  const Image& image = renderer.Render(data_.get(), view_, 0);
  // the text box's band narrows the world: the scale by hand from the band, the bar the
  // longest 1-2-5 length within the band less 4 margins (240 / 60 = 4 px), its bottom-left
  // corner 8 px from the image's: rows 240 - 8 - 4 = 228..231 from column 8
  const int band = renderer.layout().band;
  ASSERT_GT(band, 20);
  const double scale = ScaleWithBands(kWidth, kHeight, band);
  const double metres = ScaleBarMetres(scale, band - 16);
  const int length = static_cast<int>(std::lround(metres * scale));
  EXPECT_LE(length, band - 16);
  int dark = 0;
  for (int u = 0; u < kWidth / 2; ++u) dark += image.Pixel(u, 230)[0] < 60;
  EXPECT_EQ(dark, length) << metres << " m at " << scale << " px/m";
  EXPECT_LT(image.Pixel(8, 230)[0], 60);
  EXPECT_LT(image.Pixel(8 + length - 1, 230)[0], 60);
  EXPECT_GT(image.Pixel(8 + length, 230)[0], 150);
}

TEST_F(AnnotationsTest, LegendShowsWhatTheFrameShowsWithoutContents) {
  RenderStyle style = Only(true);
  style.links = style.estimates = true;
  constexpr int w = 640, h = 480;
  EpisodeRenderer renderer(kTinyScene, w, h, style);
  // no links and no estimates in the view: robot and prey swatches only, in the right band
  // (the links' teal and the estimates' magenta nowhere there)
  const Image& plain = renderer.Render(data_.get(), view_, 0);
  const int band = renderer.layout().band;
  EXPECT_EQ(renderer.layout().labels, (std::vector<std::string>{"robot", "prey"}));
  EXPECT_GT(CountColour(plain, w - band, w, 0, h, 0.85, 0.2, 0.15), 4) << "robot swatch";
  EXPECT_GT(CountColour(plain, w - band, w, 0, h, 0.1, 0.65, 0.1), 4) << "prey swatch";
  EXPECT_EQ(CountColour(plain, w - band, w, 0, h, 0.0, 0.6, 0.55), 0);
  EXPECT_EQ(CountColour(plain, w - band, w, 0, h, 0.9, 0.0, 0.75), 0);
  // a link and an estimate: their swatches appear
  view_.links.push_back({Vec2(-1.5, 1.5), Vec2(-0.5, 1.5)});
  view_.estimates.push_back(Vec2(-1.5, 1.0));
  const Image& both = renderer.Render(data_.get(), view_, 0);
  const int wider = renderer.layout().band;
  EXPECT_GT(CountColour(both, w - wider, w, 0, h, 0.0, 0.6, 0.55), 4) << "message swatch";
  EXPECT_GT(CountColour(both, w - wider, w, 0, h, 0.9, 0.0, 0.75), 4) << "estimate swatch";
  // below 360 px there is no room for a legend: no robot swatch in the right band at 320x240
  EpisodeRenderer small(kTinyScene, kWidth, kHeight, style);
  const Image& tiny = small.Render(data_.get(), view_, 0);
  const int small_band = small.layout().band;
  EXPECT_TRUE(small.layout().labels.empty());
  EXPECT_EQ(CountColour(tiny, kWidth - small_band, kWidth, 0, kHeight, 0.85, 0.2, 0.15), 0);
}

TEST_F(AnnotationsTest, FixedContentsGiveOneLegendForEveryFrame) {
  RenderStyle style = Only(true);
  style.links = style.estimates = true;
  constexpr int w = 640, h = 480;
  EpisodeRenderer renderer(kTinyScene, w, h, style);
  // a video whose trial has messages later on: the message swatch from the first frame on
  VideoContents contents;
  NoteContents(view_, 0, &contents);
  SceneView later = view_;
  later.links.push_back({Vec2(-1.5, 1.5), Vec2(-0.5, 1.5)});
  later.fitness = 11.0;
  NoteContents(later, 90, &contents);
  renderer.FixContents(contents);
  view_.fitness = 6.003;
  const Image& first = renderer.Render(data_.get(), view_, 0);
  EXPECT_EQ(renderer.layout().labels, (std::vector<std::string>{"robot", "prey", "message"}));
  const int band = renderer.layout().band;
  const std::vector<uint8_t> first_pixels = first.rgb;
  const Image& last = renderer.Render(data_.get(), later, 90);
  EXPECT_EQ(renderer.layout().band, band) << "the bands keep their width";
  // the right band (the legend) is the same picture in both frames
  int differ = 0;
  for (int v = 0; v < h; ++v)
    for (int u = w - band; u < w; ++u)
      differ += std::memcmp(first_pixels.data() + 3 * (static_cast<size_t>(v) * w + u),
                            last.Pixel(u, v), 3) != 0;
  EXPECT_EQ(differ, 0);
}

TEST_F(AnnotationsTest, SwatchesHaveTheShapesOfWhatTheyStandFor) {
  RenderStyle style = Only(true);
  style.links = style.estimates = style.sectors = true;
  constexpr int w = 1280, h = 720;
  EpisodeRenderer renderer(kTinyScene, w, h, style);
  view_.markers[0].highlight = 2;
  SceneView detected = view_;
  detected.markers[0].highlight = 1;
  detected.links.push_back({Vec2(-1.5, 1.5), Vec2(-0.5, 1.5)});
  detected.estimates.push_back(Vec2(-1.5, 1.0));
  detected.sectors.push_back({Vec2(-1, 0.5), 0, 0.5, 1.0, 0});
  detected.sector_names[0] = "eyes 0.8 m";
  VideoContents contents;
  NoteContents(view_, 0, &contents);
  NoteContents(detected, 1, &contents);
  renderer.FixContents(contents);
  const Image& image = renderer.Render(data_.get(), view_, 0);
  const AnnotationLayout& layout = renderer.layout();
  ASSERT_EQ(layout.labels, (std::vector<std::string>{"robot", "prey", "eyes 0.8 m", "detected",
                                                     "target (closest)", "message", "estimate"}));
  ASSERT_EQ(layout.swatches.size(), layout.labels.size());
  // a swatch's pixel at (fx, fy) of its half side from its centre (y down)
  auto at = [&](size_t entry, double fx, double fy) {
    const AnnotationLayout::Box& b = layout.swatches[entry];
    const double half = b.width / 2.0;
    return image.Pixel(static_cast<int>(b.left + half + fx * half),
                       static_cast<int>(b.top + half + fy * half));
  };
  const double white = 1.0, ink = 0.08;
  // robot: a disc (its centre in colour, its corner white)
  EXPECT_TRUE(Near(at(0, 0, 0), 0.85, 0.2, 0.15)) << Rgb(at(0, 0, 0));
  EXPECT_TRUE(Near(at(0, -0.95, -0.95), white, white, white)) << Rgb(at(0, -0.95, -0.95));
  // sensor: a sector opening to the right from the left edge's middle (40 % blue over the floor)
  EXPECT_TRUE(
      Near(at(2, 0.5, 0), 0.4 * 0.1 + 0.6 * 0.93, 0.4 * 0.35 + 0.6 * 0.93, 0.4 * 0.95 + 0.6 * 0.93))
      << Rgb(at(2, 0.5, 0));
  EXPECT_TRUE(Near(at(2, -0.8, -0.8), white, white, white)) << Rgb(at(2, -0.8, -0.8));
  // detected: a thin ring (white inside, ink on it); target: a thicker ring
  EXPECT_TRUE(Near(at(3, 0, 0), white, white, white)) << Rgb(at(3, 0, 0));
  EXPECT_TRUE(Near(at(3, 0.7, 0), ink, ink, ink)) << Rgb(at(3, 0.7, 0));
  EXPECT_TRUE(Near(at(3, 0.4, 0), white, white, white)) << "thin: " << Rgb(at(3, 0.4, 0));
  EXPECT_TRUE(Near(at(4, 0, 0), white, white, white)) << Rgb(at(4, 0, 0));
  EXPECT_TRUE(Near(at(4, 0.45, 0), ink, ink, ink)) << "thick: " << Rgb(at(4, 0.45, 0));
  // message: a horizontal line (colour at the centre, white above it)
  EXPECT_TRUE(Near(at(5, 0.5, 0), 0.0, 0.6, 0.55)) << Rgb(at(5, 0.5, 0));
  EXPECT_TRUE(Near(at(5, 0, -0.5), white, white, white)) << Rgb(at(5, 0, -0.5));
  // estimate: an x (colour at the centre and on a diagonal, white straight above the centre)
  EXPECT_TRUE(Near(at(6, 0, 0), 0.9, 0.0, 0.75)) << Rgb(at(6, 0, 0));
  EXPECT_TRUE(Near(at(6, 0.5, 0.5), 0.9, 0.0, 0.75)) << Rgb(at(6, 0.5, 0.5));
  EXPECT_TRUE(Near(at(6, 0, -0.6), white, white, white)) << Rgb(at(6, 0, -0.6));
}

TEST(FitnessText, OneWidthForTheWholeVideo) {
  VideoContents c;
  c.fitness_magnitude = 11;  // 2 digits before the point: 2 decimals, 5 characters
  EXPECT_EQ(FitnessText(6.003, c), " 6.00");
  EXPECT_EQ(FitnessText(11, c), "11.00");
  c.fitness_magnitude = 0.5;
  EXPECT_EQ(FitnessText(0.25, c), "0.250");
  c.negative_fitness = true;
  EXPECT_EQ(FitnessText(0.25, c), " 0.250");
  EXPECT_EQ(FitnessText(-0.5, c), "-0.500");
  c = VideoContents();
  c.fitness_magnitude = 9.702e-06;  // below 0.01: scientific
  EXPECT_EQ(FitnessText(9.702e-06, c), "9.702e-06");
  EXPECT_EQ(FitnessText(0, c), "0.000e+00");
  EXPECT_EQ(FitnessText(0, VideoContents()), "0.000");
}

TEST_F(AnnotationsTest, TinyBodiesGrowToTheMinimumWithAHeadingMark) {
  EpisodeRenderer renderer(kTinyScene, kWidth, kHeight, Only(false));
  const Image& image = renderer.Render(data_.get(), view_, 0);
  // 1 cm is 0.58 px; at 240 px the minimum radii are 3 px (robots) and 2 px (preys)
  const auto [u, v] = PixelOf(-1, 0.5);
  EXPECT_TRUE(Near(image.Pixel(u, v - 2), 0.85, 0.2, 0.15))
      << "robot disc, 2 px above: " << Rgb(image.Pixel(u, v - 2));
  EXPECT_TRUE(Near(image.Pixel(u, v + 2), 0.85, 0.2, 0.15))
      << "robot disc, 2 px below: " << Rgb(image.Pixel(u, v + 2));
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
  constexpr int w = 640, h = 480;  // room right of the place, inside the world
  EpisodeRenderer renderer(kTinyScene, w, h, Only(true));
  const std::vector<uint8_t> without = renderer.Render(data_.get(), view_, 0).rgb;
  view_.labels.push_back({Vec2(0.2, 1.0), "nest"});
  const Image& with = renderer.Render(data_.get(), view_, 0);
  // every changed pixel lies right of and below (0.2, 1.0), within 100 px (the camera model
  // with the bands)
  const double scale = ScaleWithBands(w, h, renderer.layout().band);
  const int u = static_cast<int>(std::floor(w / 2.0 + 0.2 * scale));
  const int v = static_cast<int>(std::floor(h / 2.0 - 1.0 * scale));
  int changed = 0, outside = 0;
  for (int row = 0; row < h; ++row)
    for (int column = 0; column < w; ++column) {
      const size_t i = 3 * (static_cast<size_t>(row) * w + column);
      if (without[i] == with.rgb[i] && without[i + 1] == with.rgb[i + 1]) continue;
      ++changed;
      outside += column < u || row < v || column > u + 100 || row > v + 100;
    }
  EXPECT_GT(changed, 20);
  EXPECT_EQ(outside, 0) << "band " << renderer.layout().band << ", place (" << u << ", " << v
                        << ")";
}

TEST_F(AnnotationsTest, LabelsSharingAPlaceAreStacked) {
  constexpr int w = 640, h = 480;
  EpisodeRenderer renderer(kTinyScene, w, h, Only(true));
  // rows that differ between two pictures: the first and the last
  auto rows = [&](const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    int first = -1, last = -1;
    for (int row = 0; row < h; ++row)
      for (int column = 0; column < w; ++column) {
        const size_t i = 3 * (static_cast<size_t>(row) * w + column);
        if (std::memcmp(a.data() + i, b.data() + i, 3) == 0) continue;
        if (first < 0) first = row;
        last = row;
      }
    return std::make_pair(first, last);
  };
  const std::vector<uint8_t> none = renderer.Render(data_.get(), view_, 0).rgb;
  view_.labels.push_back({Vec2(0.2, 1.0), "cluster: 9 units"});
  const std::vector<uint8_t> one = renderer.Render(data_.get(), view_, 0).rgb;
  view_.labels.push_back({Vec2(0.2, 1.0), "memory: 7 robots"});
  const std::vector<uint8_t> two = renderer.Render(data_.get(), view_, 0).rgb;
  // C's cluster and the memory of it at one place: the second box begins where the first ends
  const auto [first_top, first_bottom] = rows(none, one);
  const auto [second_top, second_bottom] = rows(one, two);
  ASSERT_GE(first_top, 0);
  ASSERT_GE(second_top, 0);
  EXPECT_GE(second_top, first_bottom - 1)
      << "first label rows " << first_top << "-" << first_bottom;
  EXPECT_GT(second_bottom, first_bottom + 5);
}

TEST_F(AnnotationsTest, AnnotationsStayInTheirBandsAtAnySize) {
  view_.caption = "preys 3  range 1.95 m  opening 45 deg";
  for (const auto& [w, h] :
       {std::make_pair(320, 240), std::make_pair(640, 360), std::make_pair(1280, 720)}) {
    RenderStyle style = Only(true);
    style.links = style.estimates = true;
    view_.links = {{Vec2(-1.5, 1.5), Vec2(1.5, -1.5)}};
    EpisodeRenderer renderer(kTinyScene, w, h, style);
    // the same frame without annotations (step -1) and with them: every changed pixel lies
    // in a band, and each band holds some (the text box left, the legend right from 360 px)
    const std::vector<uint8_t> bare = renderer.Render(data_.get(), view_, -1).rgb;
    const Image& annotated = renderer.Render(data_.get(), view_, 12);
    const int band = renderer.layout().band;
    int in_world = 0, left = 0, right = 0;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        if (std::memcmp(bare.data() + 3 * (static_cast<size_t>(v) * w + u), annotated.Pixel(u, v),
                        3) == 0)
          continue;
        in_world += u >= band && u < w - band;
        left += u < band;
        right += u >= w - band;
      }
    EXPECT_EQ(in_world, 0) << w << "x" << h;
    EXPECT_GT(left, 100) << w << "x" << h;
    if (h >= 360) {
      EXPECT_GT(right, 100) << w << "x" << h;
    }
    // the frame (4 x 4 m with its 3 % margin) fits between the bands, by the camera model
    const double scale = ScaleWithBands(w, h, band);
    EXPECT_LE(2 * 2.06 * scale, w - 2 * band + 1) << w << "x" << h;
    const AnnotationLayout& layout = renderer.layout();
    EXPECT_LE(layout.text.left + layout.text.width, band) << "text box " << w << "x" << h;
    EXPECT_LE(layout.scale_bar.left + layout.scale_bar.width, band) << "scale bar";
    if (h >= 360) {
      EXPECT_GE(layout.legend.left, w - band) << "legend";
      EXPECT_LE(layout.legend.left + layout.legend.width, w) << "legend";
    }
  }
}

}  // namespace
}  // namespace swarmsense

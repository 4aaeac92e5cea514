// One frame of a tiny hand-built scene, with pixel colours checked where the camera model of
// episode_renderer.h puts a robot, a prey and a wall, and the background elsewhere; and a
// sensor sector that covers the pixels inside its range and opening and no others.
#include "renderers/episode_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "src/core/input_error.h"
#include "src/physics/mujoco_runtime.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

// A 4 x 4 m floor, a wall, a robot (planar joints, as the experiment-A robot) and a prey
// (mocap body), in colours that are easy to tell apart.
constexpr char kScene[] = R"(
<mujoco model="tiny">
  <compiler angle="radian"/>
  <option timestep="0.02" gravity="0 0 0"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.8 0.8 0.8 1"/>
    <geom name="wall" type="box" pos="1.5 0 0.05" size="0.05 1 0.05" rgba="0.3 0.3 0.4 1"/>
    <body name="robot" pos="0 0 0.025">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <geom name="chassis" type="cylinder" size="0.1 0.015" rgba="0.85 0.2 0.15 1"/>
    </body>
    <body name="prey" mocap="true" pos="0 0 0.01">
      <geom type="cylinder" size="0.08 0.01" rgba="0.1 0.65 0.1 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>)";

constexpr int kWidth = 320, kHeight = 240;

// The camera of episode_renderer.h for a frame of half extent (2, 2) at the origin, by hand:
// the image's aspect is 4:3, so the ground shows a half height of 1.03 * max(2, 2 * 3/4) =
// 2.06 m: s = 120 / 2.06 = 58.25 px/m; the camera is H = 2.06 / tan(10 deg) = 11.683 m up.
constexpr double kScale = 120 / 2.06;
const double kCameraHeight = 2.06 / std::tan(10 * M_PI / 180);

// Pixel (column, row) where world point (x, y, z) appears.
std::pair<int, int> PixelOf(double x, double y, double z) {
  const double s = kScale * kCameraHeight / (kCameraHeight - z);
  return {static_cast<int>(std::floor(kWidth / 2.0 + x * s)),
          static_cast<int>(std::floor(kHeight / 2.0 - y * s))};
}

// Expects pixel (u, v) to be rgb (0..1 each) within 3 levels.
void ExpectColour(const Image& image, std::pair<int, int> pixel, double r, double g, double b,
                  const char* what) {
  const uint8_t* p = image.Pixel(pixel.first, pixel.second);
  const double want[3] = {255 * r, 255 * g, 255 * b};
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(p[c], want[c], 3.0)
        << what << " at pixel (" << pixel.first << ", " << pixel.second << "), channel " << c;
}

class EpisodeRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = CompileMjcf(kScene, "tiny.xml", "test scene");
    data_ = MakeData(model_.get());
    // the robot at (-1, 0.5), the prey at (0.8, -0.9)
    data_->qpos[0] = -1.0;
    data_->qpos[1] = 0.5;
    view_.markers.push_back({0, Vec2(0.8, -0.9), true});
    view_.robots.push_back(Vec2(-1.0, 0.5));
    view_.frame_half_extent = Vec2(2, 2);
  }
  // Only what a test turns on.
  static RenderStyle Bare() {
    RenderStyle style;
    style.sectors = style.trails = style.links = style.estimates = style.text = false;
    return style;
  }
  ModelPtr model_;
  DataPtr data_;
  SceneView view_;
};

TEST_F(EpisodeRendererTest, RobotPreyWallAndBackgroundWhereTheCameraPutsThem) {
  EpisodeRenderer renderer(kScene, kWidth, kHeight, Bare());
  const Image& image = renderer.Render(data_.get(), view_, 0);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  // robot top (z 0.04) at (-1, 0.5): pixel (101, 90); prey top (z 0.02) at (0.8, -0.9):
  // pixel (206, 172); wall top (z 0.1) at (1.5, 0) and (1.5, 0.7): pixels (248, 120), (248, 78)
  EXPECT_EQ(PixelOf(-1, 0.5, 0.04), std::make_pair(101, 90));
  ExpectColour(image, PixelOf(-1, 0.5, 0.04), 0.85, 0.2, 0.15, "robot");
  ExpectColour(image, PixelOf(0.8, -0.9, 0.02), 0.1, 0.65, 0.1, "prey");
  ExpectColour(image, PixelOf(1.5, 0, 0.1), 0.3, 0.3, 0.4, "wall");
  ExpectColour(image, PixelOf(1.5, 0.7, 0.1), 0.3, 0.3, 0.4, "wall");
  // floor between them, white background beyond the floor's edge at x = -2 (pixel 43)
  ExpectColour(image, PixelOf(0.3, 0.9, 0), 0.8, 0.8, 0.8, "floor");
  ExpectColour(image, PixelOf(-0.2, -0.2, 0), 0.8, 0.8, 0.8, "floor");
  ExpectColour(image, {10, 120}, 1, 1, 1, "background");
  ExpectColour(image, {300, 230}, 1, 1, 1, "background");
  // just beside the robot's rim (radius 0.1 m = 5.8 px) it is floor again
  ExpectColour(image, PixelOf(-1 + 0.15, 0.5, 0), 0.8, 0.8, 0.8, "floor beside the robot");
}

TEST_F(EpisodeRendererTest, WithBandsTheBackgroundReachesTheWorldsCorners) {
  // the fast quality's background plane covers only the world between the bands: each of the
  // world's corner pixels is beyond the floor (the frame's half extents, 1.03 x 2 m at least,
  // exceed the floor's 2 m on both axes) and must show the white background, not the clear's black
  RenderStyle style = Bare();
  style.text = true;
  EpisodeRenderer renderer(kScene, kWidth, kHeight, style);
  const Image& image = renderer.Render(data_.get(), view_, 0);
  const int band = renderer.layout().band;
  ASSERT_GT(band, 0);
  for (const int u : {band, kWidth - band - 1})
    for (const int v : {0, kHeight - 1}) ExpectColour(image, {u, v}, 1, 1, 1, "world's corner");
}

TEST_F(EpisodeRendererTest, HiddenMarkersAndCarryingRobots) {
  EpisodeRenderer renderer(kScene, kWidth, kHeight, Bare());
  view_.markers[0].visible = false;
  view_.carrying = {0};
  const Image& image = renderer.Render(data_.get(), view_, 0);
  ExpectColour(image, PixelOf(0.8, -0.9, 0.02), 0.8, 0.8, 0.8, "hidden prey (floor)");
  ExpectColour(image, PixelOf(-1, 0.5, 0.04), 0.05, 0.05, 0.05, "carrying robot (black)");
}

TEST_F(EpisodeRendererTest, SectorCoversItsRangeAndOpeningOnly) {
  RenderStyle style = Bare();
  style.sectors = true;
  EpisodeRenderer renderer(kScene, kWidth, kHeight, style);
  // a target sensor at the origin looking along +x: range 1 m, opening 60 deg
  view_.sectors.push_back({Vec2(0, 0), 0.0, 1.0, 60 * M_PI / 180, 0});
  const Image& image = renderer.Render(data_.get(), view_, 0);
  // inside: 40 % of the target-sensor colour (0.1, 0.35, 0.95) over the 0.8 floor
  const double r = 0.4 * 0.1 + 0.6 * 0.8, g = 0.4 * 0.35 + 0.6 * 0.8, b = 0.4 * 0.95 + 0.6 * 0.8;
  const double z = 0;  // the sector lies a fraction of a millimetre above the floor
  // along the axis: 0.97 m inside (pixel 216), 1.04 m outside (pixel 220)
  EXPECT_EQ(PixelOf(0.97, 0, z).first, 216);
  ExpectColour(image, PixelOf(0.97, 0, z), r, g, b, "inside the range");
  ExpectColour(image, {220, 120}, 0.8, 0.8, 0.8, "just beyond the range");
  // across the opening at 0.6 m: 27 deg inside, 33 deg outside (the edge is at 30 deg)
  for (double sign : {-1.0, 1.0}) {
    const double in = sign * 27 * M_PI / 180, out = sign * 33 * M_PI / 180;
    ExpectColour(image, PixelOf(0.6 * std::cos(in), 0.6 * std::sin(in), z), r, g, b,
                 "inside the opening");
    ExpectColour(image, PixelOf(0.6 * std::cos(out), 0.6 * std::sin(out), z), 0.8, 0.8, 0.8,
                 "outside the opening");
  }
  // near the apex, and nothing behind it
  ExpectColour(image, PixelOf(0.1, 0, z), r, g, b, "near the apex");
  ExpectColour(image, PixelOf(-0.1, 0, z), 0.8, 0.8, 0.8, "behind the apex");
}

TEST_F(EpisodeRendererTest, SectorRangeScalesAndWideOpeningsAreTwoHalves) {
  RenderStyle style = Bare();
  style.sectors = true;
  EpisodeRenderer renderer(kScene, kWidth, kHeight, style);
  // 0.5 m range, 270 deg opening, axis +y: covers everything but the quarter around -y
  view_.sectors.push_back({Vec2(0, 0), M_PI / 2, 0.5, 270 * M_PI / 180, 0});
  const Image& image = renderer.Render(data_.get(), view_, 0);
  const double z = 0;
  auto covered = [&](double angle, double radius) {
    const auto [u, v] = PixelOf(radius * std::cos(angle), radius * std::sin(angle), z);
    return image.Pixel(u, v)[2] > image.Pixel(u, v)[0] + 20;  // tinted blue
  };
  EXPECT_TRUE(covered(M_PI / 2, 0.45));        // on the axis
  EXPECT_FALSE(covered(M_PI / 2, 0.56));       // beyond the 0.5 m range
  EXPECT_TRUE(covered(M_PI, 0.4));             // -x: 90 deg off the axis
  EXPECT_TRUE(covered(0, 0.4));                // +x
  EXPECT_TRUE(covered(-M_PI / 4 + 0.1, 0.4));  // just inside the 135 deg edge
  EXPECT_FALSE(covered(-M_PI / 2, 0.4));       // -y: the uncovered quarter
  EXPECT_FALSE(covered(-M_PI / 4 - 0.1, 0.4));
}

TEST_F(EpisodeRendererTest, SameStateSameFrame) {
  RenderStyle style;  // every overlay, text included
  view_.sectors.push_back({Vec2(-1, 0.5), 0.3, 1.2, 1.0, 0});
  view_.links.push_back({Vec2(-1, 0.5), Vec2(0.8, -0.9)});
  view_.estimates.push_back(Vec2(0.5, 0.5));
  view_.caption = "range 1.20 m  opening 57 deg";
  EpisodeRenderer a(kScene, kWidth, kHeight, style), b(kScene, kWidth, kHeight, style);
  const std::vector<uint8_t> first = a.Render(data_.get(), view_, 7).rgb;
  EXPECT_EQ(first, b.Render(data_.get(), view_, 7).rgb);
  EXPECT_EQ(first, a.Render(data_.get(), view_, 7).rgb);
}

TEST_F(EpisodeRendererTest, NeverLoadsLibEgl) {
  EpisodeRenderer renderer(kScene, kWidth, kHeight, Bare());
  renderer.Render(data_.get(), view_, 0);
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) EXPECT_EQ(line.find("libEGL"), std::string::npos) << line;
}

TEST(EpisodeRendererErrors, OddSizeAndBadSceneAreInputErrors) {
  EXPECT_THROW(EpisodeRenderer(kScene, 321, 240, RenderStyle()), InputError);
  EXPECT_THROW(EpisodeRenderer("<mujoco><worldbody><geom type=\"nope\"/></worldbody></mujoco>", 64,
                               64, RenderStyle()),
               InputError);
}

}  // namespace
}  // namespace swarmsense

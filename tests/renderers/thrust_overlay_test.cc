// One frame of a hand-built aquatic scene (a water plane named "water", one drone hull): the
// water shows its colour, each SceneView::Thrust is an arrow along its jet whose pixels are
// where the camera model of episode_renderer.h puts them and nowhere beside, trails stay white
// over the sensors' fields of view, and links and estimates show over the hulls.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "renderers/episode_renderer.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {
namespace {

// Water as models/arena.xml's class "water" draws it; a drone hull 0.8 m long whose top is
// 0.15 m above its body origin (box half sizes 0.4 x 0.2 x 0.1 at z 0.05), on planar joints.
constexpr char kScene[] = R"(
<mujoco model="pond">
  <compiler angle="radian"/>
  <option timestep="0.02" gravity="0 0 0"/>
  <worldbody>
    <geom name="water" type="plane" size="2 2 0.1" contype="0" conaffinity="0"
          rgba="0.16 0.42 0.62 1"/>
    <body name="drone" pos="0 0 0">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <geom name="hull" type="box" size="0.4 0.2 0.1" pos="0 0 0.05" group="2"
            rgba="0.95 0.55 0.1 1"/>
    </body>
  </worldbody>
</mujoco>)";

constexpr double kWater[3] = {0.16, 0.42, 0.62};
constexpr double kHull[3] = {0.95, 0.55, 0.1};
constexpr double kForward[3] = {1.0, 0.9, 0.0};  // overlays.cc: forward thrust, yellow
constexpr double kReverse[3] = {0.8, 0.3, 1.0};  // reverse thrust, purple

// The camera of episode_renderer.h for a 320 x 240 frame of half extent (2, 2) at the origin:
// the ground shows a half height of 1.03 * 2 = 2.06 m, s = 120 / 2.06 = 58.25 px/m, and the
// camera is H = 2.06 / tan(10 deg) = 11.683 m up.
constexpr int kWidth = 320, kHeight = 240;
constexpr double kScale = 120 / 2.06;
const double kCameraHeight = 2.06 / std::tan(10 * M_PI / 180);

// The arrows, by hand (episode_renderer.cc, overlays.cc): a robot's arrow at full thrust is
// 1.0 x its length = 0.8 m; its shaft's half width is max(0.05 x 0.8, 1 px = 2.06 / 120) =
// 0.04 m (2.4 px), the head's 1.75 x that = 0.07 m; the head is the last third of the arrow;
// it floats 0.05 m over the hull's top: z = 0 + 0.15 + 0.05 = 0.2 m, where s = 59.26 px/m.
constexpr double kArrowZ = 0.2;

std::pair<int, int> PixelOf(double x, double y, double z) {
  const double s = kScale * kCameraHeight / (kCameraHeight - z);
  return {static_cast<int>(std::floor(kWidth / 2.0 + x * s)),
          static_cast<int>(std::floor(kHeight / 2.0 - y * s))};
}

// Expects pixel (u, v) to be rgb (0..1 each) within `tolerance` levels.
void ExpectColour(const Image& image, std::pair<int, int> pixel, const double rgb[3],
                  const std::string& what, double tolerance = 3) {
  const uint8_t* p = image.Pixel(pixel.first, pixel.second);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(p[c], 255 * rgb[c], tolerance)
        << what << " at pixel (" << pixel.first << ", " << pixel.second << "), channel " << c;
}

class ThrustOverlayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = CompileMjcf(kScene, "pond.xml", "test scene");
    data_ = MakeData(model_.get());  // the drone at the origin, heading +x
    view_.robots.push_back(Vec2(0, 0));
    view_.frame_half_extent = Vec2(2, 2);
    // left thruster (y +0.14) at 75 % forward: the jet runs along -x from x -0.36 to -0.96
    // (shaft to -0.76), over the water behind the stern (x -0.4)
    view_.thrusts.push_back({Vec2(-0.36, 0.14), -0.03, 0.0, 0.75});
    // right thruster (y -0.14) at 50 % reverse: the jet runs along +x, over the hull, from
    // x -0.36 to +0.04 (shaft to -0.093)
    view_.thrusts.push_back({Vec2(-0.36, -0.14), -0.03, 0.0, -0.5});
    // idle thruster: nothing, even over the water
    view_.thrusts.push_back({Vec2(1.0, 1.0), -0.03, M_PI / 2, 0.0});
    // a thrust pushing along 135 deg at full thrust: a 0.8 m jet along -45 deg from (1, -1)
    view_.thrusts.push_back({Vec2(1.0, -1.0), -0.03, 3 * M_PI / 4, 1.0});
  }
  static RenderStyle Bare() {
    RenderStyle style;
    style.sectors = style.trails = style.links = style.estimates = style.text = false;
    return style;
  }
  ModelPtr model_;
  DataPtr data_;
  SceneView view_;
};

TEST_F(ThrustOverlayTest, WaterHullAndArrowsWhereTheCameraPutsThem) {
  EpisodeRenderer renderer(kScene, kWidth, kHeight, Bare());  // thrusts on by default
  const Image& image = renderer.Render(data_.get(), view_, 0);
  // water: the plane's rgba (one straight-down light), far from everything
  ExpectColour(image, PixelOf(1.5, 1.5, 0), kWater, "water");
  ExpectColour(image, PixelOf(-1.5, -1.2, 0), kWater, "water");
  ExpectColour(image, PixelOf(0.5, 0, 0), kWater, "water ahead of the bow");
  // hull top (z 0.15) where no arrow lies
  ExpectColour(image, PixelOf(0.2, 0.1, 0.15), kHull, "hull");
  // forward jet: yellow along its shaft's axis (y 0.14), e.g. x -0.6 at pixel (124, 111)
  EXPECT_EQ(PixelOf(-0.6, 0.14, kArrowZ), std::make_pair(124, 111));
  for (double x : {-0.45, -0.55, -0.65, -0.72})
    ExpectColour(image, PixelOf(x, 0.14, kArrowZ), kForward,
                 "forward jet at x " + std::to_string(x));
  // ... into its head (a cone: shaded, so only "yellow, not water" there)
  const uint8_t* head =
      image.Pixel(PixelOf(-0.82, 0.14, kArrowZ).first, PixelOf(-0.82, 0.14, kArrowZ).second);
  EXPECT_GT(head[0], 200);
  EXPECT_GT(head[1], 170);
  EXPECT_LT(head[2], 40);
  // water beyond the tip (x -0.96) and beside the arrow (0.12 m off its axis, past the head's
  // 0.07 m half width)
  ExpectColour(image, PixelOf(-1.02, 0.14, 0), kWater, "beyond the forward jet's tip");
  for (double dy : {-0.12, 0.12})
    for (double x : {-0.6, -0.85})
      ExpectColour(image, PixelOf(x, 0.14 + dy, 0), kWater, "beside the forward jet");
  // reverse jet: purple along its axis over the hull, hull again beyond its tip (x 0.04) and
  // beside it
  for (double x : {-0.3, -0.2, -0.12})
    ExpectColour(image, PixelOf(x, -0.14, kArrowZ), kReverse,
                 "reverse jet at x " + std::to_string(x));
  ExpectColour(image, PixelOf(0.1, -0.14, 0.15), kHull, "beyond the reverse jet's tip");
  ExpectColour(image, PixelOf(-0.2, -0.02, 0.15), kHull, "beside the reverse jet");
  // idle thruster: water where an arrow would be
  ExpectColour(image, PixelOf(1.0, 0.8, 0), kWater, "idle thruster");
  // the 135 deg thrust: its jet along (cos, sin)(-45 deg) from (1, -1), 0.8 m long
  const double c = std::sqrt(0.5);
  for (double t : {0.1, 0.25, 0.4})
    ExpectColour(image, PixelOf(1 + c * t, -1 - c * t, kArrowZ), kForward,
                 "oblique jet at " + std::to_string(t) + " m");
  for (double side : {-0.12, 0.12})  // across the jet: along (cos, sin)(45 deg)
    ExpectColour(image, PixelOf(1 + c * 0.3 + c * side, -1 - c * 0.3 + c * side, 0), kWater,
                 "beside the oblique jet");
  ExpectColour(image, PixelOf(1 - c * 0.15, -1 + c * 0.15, 0), kWater, "behind the oblique jet");
  ExpectColour(image, PixelOf(1 + c * 0.88, -1 - c * 0.88, 0), kWater, "beyond the oblique tip");
}

TEST_F(ThrustOverlayTest, ThrustsOffDrawsNoArrows) {
  RenderStyle style = Bare();
  style.thrusts = false;
  EpisodeRenderer renderer(kScene, kWidth, kHeight, style);
  const Image& image = renderer.Render(data_.get(), view_, 0);
  ExpectColour(image, PixelOf(-0.6, 0.14, 0), kWater, "no forward jet");
  ExpectColour(image, PixelOf(-0.2, -0.14, 0.15), kHull, "no reverse jet");
  ExpectColour(image, PixelOf(1 + std::sqrt(0.5) * 0.25, -1 - std::sqrt(0.5) * 0.25, 0), kWater,
               "no oblique jet");
}

TEST_F(ThrustOverlayTest, TrailsStayWhiteOverSectorsOnWater) {
  RenderStyle style = Bare();
  style.sectors = style.trails = true;
  EpisodeRenderer renderer(kScene, kWidth, kHeight, style);
  // a robot that went from (-1.5, -1.5) to (1.5, -1.5), and a target sensor's field of view
  // over the middle of its path (from (0, -0.9) looking along -y, 1 m range)
  view_.thrusts.clear();
  view_.robots = {Vec2(-1.5, -1.5)};
  view_.time = 0;
  renderer.Observe(view_);
  view_.robots = {Vec2(1.5, -1.5)};
  view_.time = 1;
  renderer.Observe(view_);
  view_.sectors.push_back({Vec2(0, -0.9), -M_PI / 2, 1.0, 90 * M_PI / 180, 0});
  const Image& image = renderer.Render(data_.get(), view_, 0);
  // on water the trail is white (0.92, 0.95, 1) and lies over the sector; the line is
  // 1 px wide (240 / 360 < 1), so one of the rows around y -1.5 (row 207) holds it
  auto trail_in_column = [&](double x) {
    const auto [u, v] = PixelOf(x, -1.5, 0);
    for (int row = v - 1; row <= v + 1; ++row) {
      const uint8_t* p = image.Pixel(u, row);
      if (p[0] > 225 && p[1] > 232 && p[2] > 245) return true;
    }
    return false;
  };
  EXPECT_TRUE(trail_in_column(0.0)) << "trail under the sector";
  EXPECT_TRUE(trail_in_column(0.3)) << "trail under the sector";
  EXPECT_TRUE(trail_in_column(-1.2)) << "trail over open water";
  // the sector itself still tints the water blue beside the trail: 40 % of (0.1, 0.35, 0.95)
  const double tinted[3] = {0.4 * 0.1 + 0.6 * kWater[0], 0.4 * 0.35 + 0.6 * kWater[1],
                            0.4 * 0.95 + 0.6 * kWater[2]};
  ExpectColour(image, PixelOf(0, -1.3, 0), tinted, "sector over the water");
}

TEST_F(ThrustOverlayTest, LinksAndEstimatesShowOverHullsOnWater) {
  RenderStyle style = Bare();
  style.links = style.estimates = true;
  style.thrusts = false;
  EpisodeRenderer renderer(kScene, kWidth, kHeight, style);
  // on water both go over the tallest hull: estimates at 0.15 + 0.06 = 0.21 m, links 0.01 m
  // higher; an estimate (a magenta cross 1.5 x 0.012 x 2 = 0.036 m from its centre to each tip)
  // on the hull, a link across it
  view_.estimates.push_back(Vec2(0.1, 0.1));
  view_.links.push_back({Vec2(-0.2, -1.5), Vec2(-0.2, 1.5)});
  const Image& image = renderer.Render(data_.get(), view_, 0);
  const double estimate[3] = {0.9, 0.0, 0.75}, link[3] = {0.3, 0.95, 0.4};
  ExpectColour(image, PixelOf(0.1, 0.1, 0.21), estimate, "estimate over the hull");
  // the link (green on water, 1 px wide) in one of the columns around x -0.2
  auto link_in_row = [&](double y, double z) {
    const auto [u, v] = PixelOf(-0.2, y, z);
    for (int column = u - 1; column <= u + 1; ++column) {
      const uint8_t* p = image.Pixel(column, v);
      if (std::abs(p[0] - 255 * link[0]) < 8 && std::abs(p[1] - 255 * link[1]) < 8 &&
          std::abs(p[2] - 255 * link[2]) < 8)
        return true;
    }
    return false;
  };
  EXPECT_TRUE(link_in_row(0.05, 0.22)) << "link over the hull";
  EXPECT_TRUE(link_in_row(1.0, 0.22)) << "link over the water";
}

}  // namespace
}  // namespace swarmsense

// The flattened cylinder list (renderers/flat_cylinder.h) against MuJoCo's own: a 5 x 5 grid of
// cylinders of different radii and heights, seen from straight above in the fast quality's light,
// rendered with MuJoCo's list and then with the flattened one. The two frames may differ only
// where a cylinder's side, seen edge-on as a sliver far thinner than a pixel, happens to cover a
// pixel's centre; every cylinder's top shows its own colour and the floor between them its own.
#include "renderers/flat_cylinder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "renderers/offscreen_context.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {
namespace {

constexpr int kWidth = 400, kHeight = 400;
constexpr int kGrid = 5;           // cylinders a row
constexpr double kSpacing = 0.75;  // m between cylinder centres
constexpr double kHalfView = 2.0;  // m of ground from the image's centre to its top edge
// colours (rgb 0..1): floor grey, cylinders orange (a flat face under the fast light shows its
// own colour: ambient 0.45 + diffuse 0.55 straight from above)
constexpr float kFloor[3] = {0.8f, 0.8f, 0.8f};
constexpr float kCylinder[3] = {0.9f, 0.5f, 0.1f};

// Cylinder (i, j) of the grid: radius 0.06 .. 0.3 m, half height 0.5 mm .. 37 mm.
double Radius(int i, int j) { return 0.06 + 0.01 * (i * kGrid + j); }
double HalfHeight(int i, int j) { return 0.0005 + 0.0015 * (j * kGrid + i); }
double Centre(int k) { return (k - (kGrid - 1) / 2.0) * kSpacing; }

std::string SceneXml() {
  std::string xml =
      "<mujoco><worldbody><geom type=\"plane\" size=\"3 3 0.1\" rgba=\"0.8 0.8 0.8 1\"/>";
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j)
      xml += "<geom type=\"cylinder\" pos=\"" + std::to_string(Centre(i)) + " " +
             std::to_string(Centre(j)) + " " + std::to_string(HalfHeight(i, j)) + "\" size=\"" +
             std::to_string(Radius(i, j)) + " " + std::to_string(HalfHeight(i, j)) +
             "\" rgba=\"0.9 0.5 0.1 1\"/>";
  return xml + "</worldbody></mujoco>";
}

// MuJoCo's context and scene for `m`, a camera straight down and the fast quality's light.
class TopView {
 public:
  explicit TopView(mjModel* m) : m_(m), gl_(kWidth, kHeight) {
    m->vis.global.offwidth = kWidth;
    m->vis.global.offheight = kHeight;
    m->vis.quality.offsamples = 0;
    mjr_defaultContext(&context_);
    mjr_makeContext(m, &context_, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    mjv_defaultScene(&scene_);
    mjv_makeScene(m, &scene_, 100);
  }
  ~TopView() {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }
  const mjrContext& context() const { return context_; }

  // The frame, top row first, RGB.
  std::vector<uint8_t> Render(const mjData* d) {
    mjvOption option;
    mjvPerturb perturb;
    mjvCamera camera;
    mjv_defaultOption(&option);
    mjv_defaultPerturb(&perturb);
    mjv_defaultCamera(&camera);
    mjv_updateScene(m_, const_cast<mjData*>(d), &option, &perturb, &camera, mjCAT_ALL, &scene_);
    // straight down from the height at which 2 m of ground fill half the image's height
    const double tan_half = std::tan(10 * M_PI / 180), h = kHalfView / tan_half;
    for (mjvGLCamera& c : scene_.camera) {
      c.pos[0] = c.pos[1] = 0, c.pos[2] = static_cast<float>(h);
      c.forward[0] = c.forward[1] = 0, c.forward[2] = -1;
      c.up[0] = 0, c.up[1] = 1, c.up[2] = 0;
      c.frustum_near = static_cast<float>(0.5 * h);
      c.frustum_far = static_cast<float>(1.5 * h);
      c.frustum_top = static_cast<float>(0.5 * h * tan_half);
      c.frustum_bottom = -c.frustum_top;
      c.frustum_center = 0;
    }
    scene_.enabletransform = 0;
    std::memset(scene_.flags, 0, sizeof(scene_.flags));
    scene_.flags[mjRND_CULL_FACE] = 1;
    scene_.nlight = 1;
    mjvLight& light = scene_.lights[0];
    std::memset(&light, 0, sizeof(light));
    light.dir[2] = -1;
    light.pos[2] = static_cast<float>(h);
    light.attenuation[0] = 1;
    light.cutoff = 180;
    light.directional = 1;
    for (int k = 0; k < 3; ++k) light.ambient[k] = 0.45f, light.diffuse[k] = 0.55f;
    const mjrRect viewport = {0, 0, kWidth, kHeight};
    mjr_render(viewport, &scene_, &context_);
    std::vector<uint8_t> bottom_up(kWidth * kHeight * 3), rgb(bottom_up.size());
    mjr_readPixels(bottom_up.data(), nullptr, viewport, &context_);
    for (int y = 0; y < kHeight; ++y)
      std::memcpy(&rgb[3 * kWidth * y], &bottom_up[3 * kWidth * (kHeight - 1 - y)], 3 * kWidth);
    return rgb;
  }

 private:
  mjModel* m_;
  OffscreenContext gl_;
  mjrContext context_;
  mjvScene scene_;
};

// Pixel (column, row) of ground point (x, y) at height z: 100 px per metre at the ground.
std::pair<double, double> PixelOf(double x, double y, double z) {
  const double h = kHalfView / std::tan(10 * M_PI / 180), s = (kHeight / 2.0) / kHalfView;
  const double magnify = h / (h - z);
  return {kWidth / 2.0 + x * s * magnify, kHeight / 2.0 - y * s * magnify};
}

bool Is(const std::vector<uint8_t>& rgb, int u, int v, const float colour[3]) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(rgb[3 * (v * kWidth + u) + c] - 255.0 * colour[c]) > 1.0) return false;
  return true;
}

TEST(FlatCylinder, SamePixelsAsMuJoCosCylinderButEdgeOnSides) {
  ModelPtr model = CompileMjcf(SceneXml(), "cylinders.xml", "test scene");
  DataPtr data = MakeData(model.get());
  mj_forward(model.get(), data.get());
  TopView view(model.get());
  const std::vector<uint8_t> mujoco = view.Render(data.get());
  ASSERT_TRUE(FlattenCylinderList(model.get(), view.context()));
  const std::vector<uint8_t> flat = view.Render(data.get());
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      // the top's centre in the cylinder's colour; the floor half way to the next cylinder
      const auto [u, v] = PixelOf(Centre(i), Centre(j), 2 * HalfHeight(i, j));
      EXPECT_TRUE(Is(flat, static_cast<int>(u), static_cast<int>(v), kCylinder))
          << "cylinder " << i << ", " << j;
      const auto [fu, fv] = PixelOf(Centre(i) + kSpacing / 2, Centre(j) + kSpacing / 2, 0);
      EXPECT_TRUE(Is(flat, static_cast<int>(fu), static_cast<int>(fv), kFloor))
          << "floor beside cylinder " << i << ", " << j;
    }
  // differences: few, each on a cylinder's outline (within 1.5 px of its top's rim)
  int differing = 0;
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u) {
      if (std::memcmp(&mujoco[3 * (v * kWidth + u)], &flat[3 * (v * kWidth + u)], 3) == 0) continue;
      ++differing;
      bool on_outline = false;
      for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
          const auto [cu, cv] = PixelOf(Centre(i), Centre(j), 2 * HalfHeight(i, j));
          const double rim = Radius(i, j) * (kHeight / 2.0) / kHalfView;
          on_outline |= std::abs(std::hypot(u + 0.5 - cu, v + 0.5 - cv) - rim) < 1.5;
        }
      EXPECT_TRUE(on_outline) << "pixel (" << u << ", " << v << ") differs off every outline";
    }
  EXPECT_LE(differing, 5) << "of " << kWidth * kHeight << " pixels";
}

}  // namespace
}  // namespace swarmsense

#include "renderers/episode_renderer.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "renderers/offscreen_context.h"
#include "renderers/overlays.h"
#include "renderers/sector_meshes.h"
#include "renderers/trails.h"
#include "src/core/input_error.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

namespace {

constexpr int kOverlayGeoms = 20000;                   // scene room beyond the model's own geoms
constexpr float kCarrying[3] = {0.05f, 0.05f, 0.05f};  // robots carrying something: black
constexpr float kBackground[4] = {1.0f, 1.0f, 1.0f, 1.0f};  // beyond the floor: white
// Thrust arrows: length at full thrust and shaft half width per metre of hull length, at least
// kThrustMinHalfWidthPx pixels wide, drawn kThrustClearance m above the hull's highest point.
constexpr double kThrustArrowLength = 1.0;
constexpr double kThrustHalfWidth = 0.05;
constexpr double kThrustMinHalfWidthPx = 1.0;
constexpr double kThrustClearance = 0.05;  // m

// Half extent along body axis `axis` (0 x, 2 z) of geom `g` in its body's frame.
double GeomHalfExtent(const mjModel* m, int g, int axis) {
  mjtNum r[9];
  mju_quat2Mat(r, m->geom_quat + 4 * g);  // columns: the geom's axes in the body frame
  const mjtNum* size = m->geom_size + 3 * g;
  const mjtNum* row = r + 3 * axis;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      return std::abs(row[0]) * size[0] + std::abs(row[1]) * size[1] + std::abs(row[2]) * size[2];
    case mjGEOM_SPHERE:
      return size[0];
    case mjGEOM_CAPSULE:
      return std::abs(row[2]) * size[1] + size[0];
    case mjGEOM_CYLINDER:
      return std::abs(row[2]) * size[1] + size[0] * std::sqrt(std::max(0.0, 1 - row[2] * row[2]));
    case mjGEOM_ELLIPSOID:
      return std::sqrt(std::pow(row[0] * size[0], 2) + std::pow(row[1] * size[1], 2) +
                       std::pow(row[2] * size[2], 2));
    default:
      return m->geom_rbound[g];
  }
}

// A robot's own geoms (groups 0-4) in its body frame: what sizes its thrust arrows.
struct RobotExtent {
  int body = -1;
  double length = 0.5;  // m, along the body's x axis
  double top = 0;       // m above the body's origin
};

RobotExtent MeasureRobot(const mjModel* m, int body) {
  RobotExtent hull;
  hull.body = body;
  double lo = INFINITY, hi = -INFINITY, top = -INFINITY;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body || m->geom_group[g] < 0 || m->geom_group[g] >= 5) continue;
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD) continue;
    if (m->geom_rgba[4 * g + 3] == 0) continue;  // invisible (e.g. a drone's bumper)
    const mjtNum* pos = m->geom_pos + 3 * g;
    const double x = GeomHalfExtent(m, g, 0), z = GeomHalfExtent(m, g, 2);
    lo = std::min(lo, pos[0] - x);
    hi = std::max(hi, pos[0] + x);
    top = std::max(top, pos[2] + z);
  }
  if (hi > lo) hull.length = hi - lo, hull.top = top;
  return hull;
}

// Font scale for an image `height` pixels tall (mjtFontScale).
int FontScale(int height) {
  if (height < 600) return mjFONTSCALE_100;
  return height < 1000 ? mjFONTSCALE_150 : mjFONTSCALE_200;
}

}  // namespace

struct EpisodeRenderer::Impl {
  Impl() {
    mjr_defaultContext(&context);
    mjv_defaultScene(&scene);
  }
  ~Impl() {
    // GL objects go with the context they were made in
    if (!gl) return;
    gl->MakeCurrent();
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }

  int width = 0, height = 0;
  RenderStyle style;
  ModelPtr model;
  DataPtr data;
  std::unique_ptr<OffscreenContext> gl;
  mjrContext context;
  mjvScene scene;
  mjvOption option;
  mjvPerturb perturb;
  mjvCamera camera;
  SectorMeshes sectors;
  Trails trails;
  std::vector<int> mobile_roots;         // top-level bodies with joints: the robots
  bool on_water = false;                 // the ground is a geom named "water"
  std::vector<RobotExtent> hulls;        // per mobile root
  std::vector<ThrustArrowSize> thrust_sizes;  // per view.thrusts entry, this frame
  std::vector<int> mocap_body;           // per mocap index: its body
  std::vector<char> hidden;              // per body: a hidden marker this frame
  std::vector<uint8_t> bottom_up;        // pixels as OpenGL reads them
  std::vector<uint8_t> plain, overlaid;  // nice quality: without shadows, without/with overlays
  Image image;

  void PlaceState(const mjData* state, const SceneView& view);
  void EditModelGeoms(const SceneView& view);
  void AddBackground(const SceneView& view);
  void AddOverlays(const SceneView& view);
  void SizeThrustArrows(const SceneView& view);
  void Draw(const SceneView& view, int step, std::vector<uint8_t>* pixels, bool shadows = false);
  double HalfHeight(const SceneView& view) const;
  double CameraHeight(const SceneView& view) const;
  void SetCameraAndLight(const SceneView& view);
  void DrawText(const SceneView& view, int step, const mjrRect& viewport);
};

EpisodeRenderer::EpisodeRenderer(const std::string& scene_xml, int width, int height,
                                 const RenderStyle& style)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  if (width < 16 || height < 16 || width > 4096 || height > 4096 || width % 2 || height % 2)
    throw InputError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be even and in 16..4096");
  r.width = width;
  r.height = height;
  r.style = style;
  r.trails = Trails(0.02, style.trail_seconds);
  // the display model: the scenario's scene plus sector meshes, with its own state
  r.model = CompileMjcf(WithSectorMeshes(scene_xml), "display.xml", "display scene");
  mjModel* m = r.model.get();
  r.data = MakeData(m);
  r.sectors = SectorMeshes(m);
  for (int b = 1; b < m->nbody; ++b)
    if (m->body_parentid[b] == 0 && m->body_jntnum[b] > 0) r.mobile_roots.push_back(b);
  for (int b : r.mobile_roots) r.hulls.push_back(MeasureRobot(m, b));
  r.on_water = mj_name2id(m, mjOBJ_GEOM, "water") >= 0;
  r.hidden.assign(m->nbody, 0);
  r.mocap_body.assign(m->nmocap, 0);
  for (int b = 0; b < m->nbody; ++b)
    if (m->body_mocapid[b] >= 0) r.mocap_body[m->body_mocapid[b]] = b;
  // the off-screen buffer's size and quality are read by mjr_makeContext
  m->vis.global.offwidth = width;
  m->vis.global.offheight = height;
  m->vis.quality.offsamples = style.nice ? 4 : 0;
  r.gl = std::make_unique<OffscreenContext>(width, height);
  mjr_makeContext(m, &r.context, FontScale(height));
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN || r.context.offWidth != width ||
      r.context.offHeight != height)
    throw std::runtime_error("MuJoCo cannot make a " + std::to_string(width) + "x" +
                             std::to_string(height) + " off-screen buffer in " +
                             r.gl->RendererName());
  // scene with room for overlays; groups 0-4 shown, 5 (sensor sites, references) hidden
  mjv_makeScene(m, &r.scene, m->ngeom + kOverlayGeoms);
  mjv_defaultOption(&r.option);
  for (int g = 0; g < mjNGROUP; ++g) r.option.geomgroup[g] = g < 5;
  mjv_defaultPerturb(&r.perturb);
  mjv_defaultCamera(&r.camera);
  // fast: no shadows, reflections, skybox, fog or haze; nice: reflections (and shadows, in
  // Render)
  std::memset(r.scene.flags, 0, sizeof(r.scene.flags));
  r.scene.flags[mjRND_REFLECTION] = style.nice;
  r.scene.flags[mjRND_CULL_FACE] = 1;
  r.bottom_up.resize(static_cast<size_t>(width) * height * 3);
  r.image.width = width;
  r.image.height = height;
  r.image.rgb.resize(r.bottom_up.size());
}

EpisodeRenderer::~EpisodeRenderer() = default;

int EpisodeRenderer::width() const { return impl_->width; }
int EpisodeRenderer::height() const { return impl_->height; }

void EpisodeRenderer::Observe(const SceneView& view) { impl_->trails.Record(view); }

const Image& EpisodeRenderer::Render(const mjData* state, const SceneView& view, int step) {
  Impl& r = *impl_;
  r.gl->MakeCurrent();
  // the episode's state in the display model, then the abstract scene, camera and light
  r.PlaceState(state, view);
  mjv_updateScene(r.model.get(), r.data.get(), &r.option, &r.perturb, &r.camera, mjCAT_ALL,
                  &r.scene);
  r.EditModelGeoms(view);
  r.AddBackground(view);
  r.SetCameraAndLight(view);
  const int model_geoms = r.scene.ngeom;
  if (!r.style.nice) {
    // fast: one pass with the overlays and the text
    r.AddOverlays(view);
    r.Draw(view, step, &r.bottom_up);
  } else {
    // nice: MuJoCo 2.2.2 lets every geom cast shadows, sectors on the ground included, so the
    // overlays are added to the shadowed picture as the difference they make without shadows
    r.Draw(view, -1, &r.plain);
    r.AddOverlays(view);
    r.Draw(view, -1, &r.overlaid);
    r.scene.ngeom = model_geoms;
    r.Draw(view, step, &r.bottom_up, true);
    for (size_t i = 0; i < r.bottom_up.size(); ++i)
      r.bottom_up[i] =
          static_cast<uint8_t>(std::clamp(r.bottom_up[i] + r.overlaid[i] - r.plain[i], 0, 255));
  }
  // OpenGL rows run bottom-up
  const size_t row = static_cast<size_t>(r.width) * 3;
  for (int y = 0; y < r.height; ++y)
    std::memcpy(r.image.rgb.data() + row * y, r.bottom_up.data() + row * (r.height - 1 - y), row);
  return r.image;
}

void EpisodeRenderer::Impl::Draw(const SceneView& view, int step, std::vector<uint8_t>* pixels,
                                 bool shadows) {
  // render (shadows only when asked), the text on top unless step < 0, read back
  const mjrRect viewport = {0, 0, width, height};
  scene.flags[mjRND_SHADOW] = shadows;
  scene.lights[0].castshadow = shadows;
  mjr_render(viewport, &scene, &context);
  if (style.text && step >= 0) DrawText(view, step, viewport);
  pixels->resize(static_cast<size_t>(width) * height * 3);
  mjr_readPixels(pixels->data(), nullptr, viewport, &context);
}

void EpisodeRenderer::Impl::AddBackground(const SceneView& view) {
  // the picture's ground beyond the scene's floor
  const double half_height = HalfHeight(view), half_width = half_height * width / height;
  swarmsense::AddBackground(view.frame_center, 1.2 * half_width, 1.2 * half_height, kBackground,
                            &scene);
}

void EpisodeRenderer::Impl::PlaceState(const mjData* state, const SceneView& view) {
  const mjModel* m = model.get();
  mjData* d = data.get();
  // joints: the physics model's layout is the display model's
  std::memcpy(d->qpos, state->qpos, sizeof(mjtNum) * m->nq);
  std::memcpy(d->qvel, state->qvel, sizeof(mjtNum) * m->nv);
  d->time = state->time;
  // task objects: mocap bodies moved in the plane, their height kept
  std::fill(hidden.begin(), hidden.end(), 0);
  for (const SceneView::Marker& marker : view.markers) {
    if (marker.mocap < 0 || marker.mocap >= m->nmocap) continue;
    d->mocap_pos[3 * marker.mocap + 0] = marker.position.x();
    d->mocap_pos[3 * marker.mocap + 1] = marker.position.y();
    if (!marker.visible) hidden[mocap_body[marker.mocap]] = 1;
  }
  mj_kinematics(m, d);
}

void EpisodeRenderer::Impl::EditModelGeoms(const SceneView& view) {
  const mjModel* m = model.get();
  const mjData* d = data.get();
  // robot i of the view is the mobile top-level body closest to its centre
  std::vector<char> black(m->nbody, 0);
  for (int i : view.carrying) {
    if (i < 0 || i >= static_cast<int>(view.robots.size())) continue;
    int best = -1;
    double best_d2 = INFINITY;
    for (int b : mobile_roots) {
      const double dx = d->xpos[3 * b] - view.robots[i].x(),
                   dy = d->xpos[3 * b + 1] - view.robots[i].y();
      if (dx * dx + dy * dy < best_d2) best_d2 = dx * dx + dy * dy, best = b;
    }
    if (best >= 0) black[best] = 1;
  }
  // drop hidden markers' geoms, paint carrying robots black
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    mjvGeom& geom = scene.geoms[i];
    if (geom.objtype == mjOBJ_GEOM) {
      const int body = m->geom_bodyid[geom.objid];
      if (hidden[body]) continue;
      if (black[m->body_rootid[body]]) std::copy(kCarrying, kCarrying + 3, geom.rgba);
    }
    scene.geoms[kept++] = geom;
  }
  scene.ngeom = kept;
}

void EpisodeRenderer::Impl::AddOverlays(const SceneView& view) {
  // sizes that read at any resolution: lines in pixels, markers relative to the frame
  const double line_px = std::max(1.0, height / 360.0);
  const double marker_m = 0.012 * std::max(view.frame_half_extent.x(), view.frame_half_extent.y());
  const double camera_height = CameraHeight(view);
  const OverlayPalette& palette = on_water ? WaterPalette() : FloorPalette();
  AddSectors(view, style, sectors, camera_height, palette, &scene);
  // on water, hulls stand ~0.2 m out of the plane: links and estimates go over the tallest
  double link_z = kLinkHeight, estimate_z = kEstimateHeight;
  if (on_water) {
    double top = 0;
    for (const RobotExtent& hull : hulls)
      top = std::max(top, data->xpos[3 * hull.body + 2] + hull.top);
    estimate_z = std::max(estimate_z, top + kThrustClearance + 0.01);
    link_z = std::max(link_z, estimate_z + 0.01);
  }
  if (style.links) AddLinks(view, line_px, link_z, palette, &scene);
  if (style.estimates) AddEstimates(view, marker_m, estimate_z, palette, &scene);
  if (style.trails) AddTrails(trails, view, line_px, camera_height, palette, &scene);
  if (style.thrusts && !view.thrusts.empty()) {
    SizeThrustArrows(view);
    AddThrusts(view, thrust_sizes, &scene);
  }
}

void EpisodeRenderer::Impl::SizeThrustArrows(const SceneView& view) {
  // each thruster belongs to the robot whose body origin is closest; its arrow scales with
  // that robot's length and floats just above it
  const mjData* d = data.get();
  const double metres_per_px = HalfHeight(view) / (height / 2.0);
  thrust_sizes.assign(view.thrusts.size(), ThrustArrowSize());
  for (size_t i = 0; i < view.thrusts.size(); ++i) {
    const SceneView::Thrust& thrust = view.thrusts[i];
    const RobotExtent* best = nullptr;
    double best_d2 = INFINITY;
    for (const RobotExtent& hull : hulls) {
      const double dx = d->xpos[3 * hull.body] - thrust.origin.x(),
                   dy = d->xpos[3 * hull.body + 1] - thrust.origin.y();
      if (dx * dx + dy * dy < best_d2) best_d2 = dx * dx + dy * dy, best = &hull;
    }
    const double length = best ? best->length : RobotExtent().length;
    ThrustArrowSize& size = thrust_sizes[i];
    size.full_length = kThrustArrowLength * length;
    size.half_width = std::max(kThrustHalfWidth * length, kThrustMinHalfWidthPx * metres_per_px);
    size.z = (best ? d->xpos[3 * best->body + 2] + best->top : thrust.z) + kThrustClearance;
  }
}

double EpisodeRenderer::Impl::HalfHeight(const SceneView& view) const {
  // the frame, with a margin, fitted to the image's aspect
  const double aspect = static_cast<double>(width) / height;
  return kFrameMargin *
         std::max({view.frame_half_extent.y(), view.frame_half_extent.x() / aspect, 1e-3});
}

double EpisodeRenderer::Impl::CameraHeight(const SceneView& view) const {
  return HalfHeight(view) / std::tan(0.5 * kCameraFovyDeg * M_PI / 180);
}

void EpisodeRenderer::Impl::SetCameraAndLight(const SceneView& view) {
  // straight down from the height at which the frame fills the image
  const double tan_half = std::tan(0.5 * kCameraFovyDeg * M_PI / 180);
  const double h = CameraHeight(view);
  for (mjvGLCamera& c : scene.camera) {
    const float pos[3] = {static_cast<float>(view.frame_center.x()),
                          static_cast<float>(view.frame_center.y()), static_cast<float>(h)};
    std::copy(pos, pos + 3, c.pos);
    c.forward[0] = 0, c.forward[1] = 0, c.forward[2] = -1;
    c.up[0] = 0, c.up[1] = 1, c.up[2] = 0;
    c.frustum_near = static_cast<float>(0.5 * h);
    c.frustum_far = static_cast<float>(1.5 * h);
    c.frustum_top = static_cast<float>(0.5 * h * tan_half);
    c.frustum_bottom = -c.frustum_top;
    c.frustum_center = 0;
  }
  scene.enabletransform = 0;
  // one light from above: ambient + diffuse = 1 reproduces each upward face's colour; the
  // nice quality tilts it a little so that its shadows show (Draw() turns them on)
  scene.nlight = 1;
  mjvLight& light = scene.lights[0];
  std::memset(&light, 0, sizeof(light));
  const float tilt = style.nice ? 0.25f : 0.0f, norm = std::sqrt(1 + 2 * tilt * tilt);
  light.dir[0] = tilt / norm, light.dir[1] = tilt / norm, light.dir[2] = -1 / norm;
  light.pos[0] = static_cast<float>(view.frame_center.x() - light.dir[0] * h);
  light.pos[1] = static_cast<float>(view.frame_center.y() - light.dir[1] * h);
  light.pos[2] = static_cast<float>(h);
  light.attenuation[0] = 1;
  light.cutoff = 180;
  light.directional = 1;
  // the shadow map covers the whole picture, whatever the model's extent
  context.shadowClip = static_cast<float>(1.5 * HalfHeight(view) *
                                          std::max(1.0, static_cast<double>(width) / height));
  for (int k = 0; k < 3; ++k) {
    light.ambient[k] = style.nice ? 0.4f : 0.45f;
    light.diffuse[k] = style.nice ? 0.62f : 0.55f;
    light.specular[k] = style.nice ? 0.15f : 0.0f;
  }
}

void EpisodeRenderer::Impl::DrawText(const SceneView& view, int step, const mjrRect& viewport) {
  // one item a line in the top-left corner: step, time, fitness, then the caption's items
  // (separated by two spaces, e.g. "preys 3  range 1.95 m  opening 45 deg")
  char head[160];
  std::snprintf(head, sizeof(head), "T = %d\nt = %.1f s\nfitness %.4g", step, view.time,
                view.fitness);
  std::string text = head;
  for (size_t begin = 0; begin < view.caption.size();) {
    const size_t end = std::min(view.caption.find("  ", begin), view.caption.size());
    if (end > begin) text.append("\n").append(view.caption, begin, end - begin);
    begin = view.caption.find_first_not_of(' ', end);
    if (begin == std::string::npos) break;
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), "", &context);
}

}  // namespace swarmsense

#include "renderers/episode_renderer.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "renderers/annotations.h"
#include "renderers/flat_cylinder.h"
#include "renderers/offscreen_context.h"
#include "renderers/overlays.h"
#include "renderers/sector_meshes.h"
#include "renderers/trails.h"
#include "src/config/frame_size.h"
#include "src/core/input_error.h"
#include "src/core/palette.h"
#include "src/physics/mujoco_runtime.h"

namespace swarmsense {

namespace {

constexpr int kOverlayGeoms = 20000;  // scene room beyond the model's own geoms
// robots carrying something, and the ground beyond the floor (src/core/palette.h)
constexpr float kCarryingRgb[3] = {kCarrying.r, kCarrying.g, kCarrying.b};
constexpr float kBackgroundRgba[4] = {kBackground.r, kBackground.g, kBackground.b, 1.0f};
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

// What a body looks like, from its visible geoms (groups 0-4, alpha > 0, no planes or height
// fields) in its own frame: the first one's colour, their radius around its origin, their
// length along its x axis (what sizes a robot's thrust arrows) and their top.
struct BodyLook {
  float rgba[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  double radius = 0;    // m
  double length = 0.5;  // m, along the body's x axis (0.5 without visible geoms)
  double top = 0;       // m above the body's origin
};

BodyLook MeasureLook(const mjModel* m, int body) {
  BodyLook look;
  bool coloured = false;
  double lo = INFINITY, hi = -INFINITY;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body || m->geom_group[g] < 0 || m->geom_group[g] >= 5) continue;
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD) continue;
    if (m->geom_rgba[4 * g + 3] == 0) continue;  // invisible (e.g. a drone's bumper)
    if (!coloured) std::copy(m->geom_rgba + 4 * g, m->geom_rgba + 4 * g + 4, look.rgba);
    coloured = true;
    const mjtNum* pos = m->geom_pos + 3 * g;
    const double x = GeomHalfExtent(m, g, 0);
    look.radius =
        std::max(look.radius, std::hypot(pos[0], pos[1]) + std::hypot(x, GeomHalfExtent(m, g, 1)));
    look.top = std::max(look.top, pos[2] + GeomHalfExtent(m, g, 2));
    lo = std::min(lo, pos[0] - x);
    hi = std::max(hi, pos[0] + x);
  }
  if (hi > lo) look.length = hi - lo;
  return look;
}

// Minimum on-screen radii in pixels of robots and task objects for an image `height` px tall
// (5 and 3 px at 720 px, never below 3 and 2), and the heading mark's length in robot radii.
double MinRobotPx(int height) { return std::max(3.0, 5.0 * height / 720); }
double MinTargetPx(int height) { return std::max(2.0, 3.0 * height / 720); }
constexpr double kHeadingRadii = 1.7;
constexpr int kMinLegendHeight = 360;  // px: smaller frames have no room for a legend
constexpr float kHeading[4] = {kInk.r, kInk.g, kInk.b, 1.0f};  // heading marks, rims, rings
// legend swatches of bodies when no view tells the model's colour (the palette's)
constexpr float kPreyRgba[4] = {kPrey.r, kPrey.g, kPrey.b, 1.0f};
constexpr float kIntruderRgba[4] = {kIntruder.r, kIntruder.g, kIntruder.b, 1.0f};
constexpr float kCarryingRgba[4] = {kCarrying.r, kCarrying.g, kCarrying.b, 1.0f};

// The items of a caption: its parts two spaces or more apart.
std::vector<std::string> CaptionItems(const std::string& caption) {
  std::vector<std::string> items;
  for (size_t begin = caption.find_first_not_of(' '); begin != std::string::npos;) {
    const size_t end = std::min(caption.find("  ", begin), caption.size());
    items.push_back(caption.substr(begin, end - begin));
    begin = caption.find_first_not_of(' ', end);
  }
  return items;
}

}  // namespace

void NoteContents(const SceneView& view, int step, VideoContents* c) {
  // kinds of bodies and overlays, their names, and the text's widest values
  c->robots |= !view.robots.empty();
  if (!view.target_name.empty()) c->target_name = view.target_name;
  for (const SceneView::Sector& sector : view.sectors)
    if (sector.kind >= 0 && sector.kind < 3) {
      c->sectors[sector.kind] = true;
      c->sector_names[sector.kind] = view.sector_names[sector.kind];
    }
  for (const SceneView::Marker& marker : view.markers) {
    c->detected |= marker.visible && marker.highlight == 1;
    c->target |= marker.visible && marker.highlight == 2;
  }
  c->links |= !view.links.empty();
  c->estimates |= !view.estimates.empty();
  c->carrying |= !view.carrying.empty();
  for (const SceneView::Thrust& thrust : view.thrusts) {
    c->forward_thrust |= thrust.fraction > 0;
    c->reverse_thrust |= thrust.fraction < 0;
  }
  if (std::isfinite(view.fitness)) {
    c->fitness_magnitude = std::max(c->fitness_magnitude, std::abs(view.fitness));
    c->negative_fitness |= view.fitness < 0;
  }
  c->last_step = std::max(c->last_step, step);
  c->last_time = std::max(c->last_time, view.time);
  const std::vector<std::string> items = CaptionItems(view.caption);
  if (c->caption_items.size() < items.size()) c->caption_items.resize(items.size());
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].size() > c->caption_items[i].size()) c->caption_items[i] = items[i];
}

std::string FitnessText(double fitness, const VideoContents& c) {
  // fixed point with 3-4 significant digits at the largest magnitude, padded to its width
  const double most = c.fitness_magnitude;
  char text[64];
  if (most > 0 && (most < 1e-2 || most >= 1e5)) {
    std::snprintf(text, sizeof(text), "%.3e", fitness);
    return text;
  }
  const int digits = most >= 1 ? static_cast<int>(std::floor(std::log10(most))) + 1 : 1;
  const int decimals = std::clamp(4 - digits, 0, 4);
  const int width = digits + (decimals > 0 ? 1 + decimals : 0) + (c.negative_fitness ? 1 : 0);
  std::snprintf(text, sizeof(text), "%*.*f", width, decimals, fitness);
  return text;
}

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
  std::vector<int> mobile_roots;              // top-level bodies with joints: the robots
  bool on_water = false;                      // the ground is a geom named "water"
  std::vector<BodyLook> looks;                // per body
  std::vector<ThrustArrowSize> thrust_sizes;  // per view.thrusts entry, this frame
  std::vector<int> mocap_body;                // per mocap index: its body
  std::vector<char> hidden;                   // per body: a hidden marker this frame
  std::vector<uint8_t> bottom_up;             // pixels as OpenGL reads them
  std::vector<uint8_t> rgba;                  // fast quality: the buffer as OSMesa holds it
  std::vector<uint8_t> plain, overlaid;  // nice quality: without shadows, without/with overlays
  Image image;
  VideoContents fixed_contents, frame_contents;  // FixContents()'s, or this frame's own
  bool contents_fixed = false;
  int band = 0;  // px: each annotation band's width (0 without text)
  AnnotationLayout layout;

  void PlaceState(const mjData* state, const SceneView& view);
  void EditModelGeoms(const SceneView& view);
  void AddBackground(const SceneView& view);
  void AddOverlays(const SceneView& view);
  void SizeThrustArrows(const SceneView& view);
  int RootOf(const Vec2& robot) const;
  std::vector<char> RobotRoots(const SceneView& view) const;  // per body: a robot's root
  void AddMinimumSizes(const SceneView& view, double line_px);
  const VideoContents& Contents() const { return contents_fixed ? fixed_contents : frame_contents; }
  std::vector<LegendEntry> Legend(const VideoContents& contents, const SceneView* view) const;
  std::vector<std::string> TextLines(const SceneView& view, int step) const;
  int BandWidth() const;
  void PaintBands();
  void DrawAnnotations(const SceneView& view, int step);
  void Draw(const SceneView& view, int step, std::vector<uint8_t>* pixels, bool shadows = false);
  void ReadImage();  // the fast quality's single-sampled buffer into `image`
  double HalfHeight(const SceneView& view) const;
  double CameraHeight(const SceneView& view) const;
  void SetCameraAndLight(const SceneView& view);
};

EpisodeRenderer::EpisodeRenderer(const std::string& scene_xml, int width, int height,
                                 const RenderStyle& style)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  if (!ParseFrameSize(std::to_string(width) + "x" + std::to_string(height)))
    throw InputError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                     ": must be " + FrameSizeRule());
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
  for (int b = 0; b < m->nbody; ++b) r.looks.push_back(MeasureLook(m, b));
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
  // fast: cylinders with fewer triangles (flat_cylinder.h); not on water, where thrust arrows
  // lie on their side, their bands shaded across the slices
  if (!style.nice && !r.on_water) FlattenCylinderList(m, r.context);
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

void EpisodeRenderer::FixContents(const VideoContents& contents) {
  impl_->fixed_contents = contents;
  impl_->contents_fixed = true;
}

const AnnotationLayout& EpisodeRenderer::layout() const { return impl_->layout; }

int EpisodeRenderer::width() const { return impl_->width; }
int EpisodeRenderer::height() const { return impl_->height; }

void EpisodeRenderer::Observe(const SceneView& view) { impl_->trails.Record(view); }

const Image& EpisodeRenderer::Render(const mjData* state, const SceneView& view, int step) {
  Impl& r = *impl_;
  r.gl->MakeCurrent();
  // what the legend and text box hold (the video's, else this frame's), and so the bands
  if (!r.contents_fixed) {
    r.frame_contents = VideoContents();
    NoteContents(view, std::max(step, 0), &r.frame_contents);
  }
  r.band = r.BandWidth();
  // the episode's state in the display model, then the abstract scene, camera and light
  r.PlaceState(state, view);
  mjv_updateScene(r.model.get(), r.data.get(), &r.option, &r.perturb, &r.camera, mjCAT_ALL,
                  &r.scene);
  r.EditModelGeoms(view);
  r.AddBackground(view);
  r.SetCameraAndLight(view);
  const int model_geoms = r.scene.ngeom;
  if (!r.style.nice) {
    // fast: one pass with the overlays and the text, read straight into the image (the fast
    // quality's buffer is never multisampled: mjr_makeContext got offsamples 0)
    r.AddOverlays(view);
    r.Draw(view, step, nullptr);
    r.ReadImage();
    return r.image;
  }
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
  // OpenGL rows run bottom-up
  const size_t row = static_cast<size_t>(r.width) * 3;
  for (int y = 0; y < r.height; ++y)
    std::memcpy(r.image.rgb.data() + row * y, r.bottom_up.data() + row * (r.height - 1 - y), row);
  return r.image;
}

void EpisodeRenderer::Impl::Draw(const SceneView& view, int step, std::vector<uint8_t>* pixels,
                                 bool shadows) {
  // render (shadows only when asked), the text on top unless step < 0, read back as RGB when
  // `pixels` is given
  const mjrRect viewport = {0, 0, width, height};
  scene.flags[mjRND_SHADOW] = shadows;
  scene.lights[0].castshadow = shadows;
  mjr_render(viewport, &scene, &context);
  PaintBands();
  if (style.text && step >= 0) DrawAnnotations(view, step);
  if (!pixels) return;
  pixels->resize(static_cast<size_t>(width) * height * 3);
  mjr_readPixels(pixels->data(), nullptr, viewport, &context);
}

void EpisodeRenderer::Impl::ReadImage() {
  // the off-screen buffer (single-sampled, bound for reading since mjr_setBuffer) as OSMesa
  // holds it, RGBA bottom row first, then each row's RGB into the image top row first: one
  // pass, where mjr_readPixels' RGB makes OSMesa convert every pixel and a flip copies again
  rgba.resize(static_cast<size_t>(width) * height * 4);
  gl->ReadRgba(width, height, rgba.data());
  for (int y = 0; y < height; ++y) {
    const uint8_t* from = rgba.data() + static_cast<size_t>(height - 1 - y) * width * 4;
    uint8_t* to = image.rgb.data() + static_cast<size_t>(y) * width * 3;
    for (int x = 0; x < width; ++x, from += 4, to += 3)
      to[0] = from[0], to[1] = from[1], to[2] = from[2];
  }
}

void EpisodeRenderer::Impl::AddBackground(const SceneView& view) {
  // the picture's ground beyond the scene's floor; in the fast quality over the world between
  // the annotation bands only (PaintBands covers the bands: shading the ground under them cost
  // 45 % of a 1280 x 720 frame's pixels for a square arena; the nice quality's tilted light
  // shades the plane's vertices apart, so its plane keeps its size)
  const double half_height = HalfHeight(view),
               half_width = half_height * (width - (style.nice ? 0 : 2 * band)) / height;
  swarmsense::AddBackground(view.frame_center, 1.2 * half_width, 1.2 * half_height, kBackgroundRgba,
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
  // robot i of the view is the mobile top-level body closest to its centre
  std::vector<char> black(m->nbody, 0);
  for (int i : view.carrying) {
    if (i < 0 || i >= static_cast<int>(view.robots.size())) continue;
    if (const int root = RootOf(view.robots[i]); root >= 0) black[root] = 1;
  }
  // drop hidden markers' geoms, paint carrying robots black
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    mjvGeom& geom = scene.geoms[i];
    if (geom.objtype == mjOBJ_GEOM) {
      const int body = m->geom_bodyid[geom.objid];
      if (hidden[body]) continue;
      if (black[m->body_rootid[body]]) std::copy(kCarryingRgb, kCarryingRgb + 3, geom.rgba);
    }
    scene.geoms[kept++] = geom;
  }
  scene.ngeom = kept;
}

int EpisodeRenderer::Impl::RootOf(const Vec2& robot) const {
  // the mobile top-level body whose origin is closest to the robot's centre
  const mjData* d = data.get();
  int best = -1;
  double best_d2 = INFINITY;
  for (int b : mobile_roots) {
    const double dx = d->xpos[3 * b] - robot.x(), dy = d->xpos[3 * b + 1] - robot.y();
    if (dx * dx + dy * dy < best_d2) best_d2 = dx * dx + dy * dy, best = b;
  }
  return best;
}

std::vector<char> EpisodeRenderer::Impl::RobotRoots(const SceneView& view) const {
  std::vector<char> is_robot(model->nbody, 0);
  for (const Vec2& robot : view.robots)
    if (const int root = RootOf(robot); root >= 0) is_robot[root] = 1;
  return is_robot;
}

void EpisodeRenderer::Impl::AddMinimumSizes(const SceneView& view, double line_px) {
  // bodies smaller on screen than the minimum get a disc of their colour under them (over the
  // floor overlays), such robots a dark heading mark over them
  const mjData* d = data.get();
  const double metres_per_px = HalfHeight(view) / (height / 2.0);
  const double rim_z = kRimLift * CameraHeight(view), disc_z = kDiscLift * CameraHeight(view);
  const std::vector<char> is_robot = RobotRoots(view);
  auto grow = [&](int body, double min_px, bool outline) {
    const BodyLook& look = looks[body];
    const double radius = std::max(look.radius, min_px * metres_per_px);
    if (look.radius >= min_px * metres_per_px) return radius;
    // a robot's disc has a dark rim, so that it reads over its own colour (B's blue robots
    // over their blue sensor sectors)
    const Vec2 centre(d->xpos[3 * body], d->xpos[3 * body + 1]);
    if (outline)
      AddDisc(centre, radius + std::max(1.0, line_px) * metres_per_px, rim_z, kHeading, &scene);
    AddDisc(centre, radius, disc_z, look.rgba, &scene);
    return radius;
  };
  for (int b : mobile_roots) {
    const bool small = looks[b].radius < MinRobotPx(height) * metres_per_px;
    const double radius =
        grow(b, is_robot[b] ? MinRobotPx(height) : MinTargetPx(height), is_robot[b]);
    if (!is_robot[b] || !small) continue;
    // a grown robot's heading: its x axis, from half its shown radius to kHeadingRadii x it
    const Vec2 centre(d->xpos[3 * b], d->xpos[3 * b + 1]);
    const Vec2 heading = Vec2(d->xmat[9 * b], d->xmat[9 * b + 3]).normalized();
    AddLine(centre + 0.5 * radius * heading, centre + kHeadingRadii * radius * heading,
            d->xpos[3 * b + 2] + looks[b].top + 0.005, std::max(1.0, line_px), kHeading, &scene);
  }
  // task objects; a detected one (highlight 1) ringed at 2.2 radii, the target (2) at 3 radii
  // with a line twice as wide
  for (const SceneView::Marker& marker : view.markers) {
    if (!marker.visible || marker.mocap < 0 || marker.mocap >= model->nmocap) continue;
    const double radius = grow(mocap_body[marker.mocap], MinTargetPx(height), false);
    if (marker.highlight > 0)
      AddRing(marker.position, (marker.highlight == 2 ? 3.0 : 2.2) * radius, kEstimateHeight,
              marker.highlight * std::max(1.0, line_px), kHeading, &scene);
  }
}

std::vector<LegendEntry> EpisodeRenderer::Impl::Legend(const VideoContents& c,
                                                       const SceneView* view) const {
  // the robots, the task objects, then each overlay the trial shows (sectors as they look over
  // the ground), each swatch in the shape of what it stands for, on water over a square of
  // water (its white trails would not show on the white band); the bodies' colours are the
  // display model's (the palette's, tests/core/palette_test.py), read from `view` when given
  std::vector<LegendEntry> entries;
  const Rgb ground = on_water ? kWater : kFloor;
  auto add = [&](const std::string& label, const float* rgba, Swatch shape) {
    LegendEntry e{label, {rgba[0], rgba[1], rgba[2], 1}, shape};
    const float under[3] = {ground.r, ground.g, ground.b};
    if (rgba[3] < 1)
      for (int k = 0; k < 3; ++k) e.rgba[k] = rgba[3] * rgba[k] + (1 - rgba[3]) * under[k];
    if (on_water) std::copy(under, under + 3, e.backdrop), e.backdrop[3] = 1;
    entries.push_back(e);
  };
  const float robot_rgba[4] = {kRobot.r, kRobot.g, kRobot.b, 1};
  const float* robot = robot_rgba;
  const float* target = c.target_name == "intruder" ? kIntruderRgba : kPreyRgba;
  if (view) {
    // the model's own colours of robot 0 and of the first task object
    const int root = view->robots.empty() ? -1 : RootOf(view->robots[0]);
    if (root >= 0) robot = looks[root].rgba;
    int body = -1;
    if (!view->markers.empty() && view->markers[0].mocap < model->nmocap)
      body = mocap_body[view->markers[0].mocap];
    const std::vector<char> is_robot = RobotRoots(*view);
    for (int b : mobile_roots)
      if (body < 0 && !is_robot[b]) body = b;
    if (body >= 0) target = looks[body].rgba;
  }
  if (c.robots) add("robot", robot, Swatch::kDisc);
  if (c.carrying) add("carrying", kCarryingRgba, Swatch::kDisc);
  if (!c.target_name.empty()) add(c.target_name, target, Swatch::kDisc);
  const OverlayPalette& palette = on_water ? WaterPalette() : FloorPalette();
  for (int kind = 0; kind < 3 && style.sectors; ++kind)
    if (c.sectors[kind] && (kind != 1 || style.wall_sectors))
      add(c.sector_names[kind], SectorColour(kind, palette), Swatch::kSector);
  if (c.detected) add("detected", kHeading, Swatch::kRing);
  if (c.target) add("target (closest)", kHeading, Swatch::kThickRing);
  if (style.links && c.links) add("message", palette.link, Swatch::kLine);
  if (style.estimates && c.estimates) add("estimate", palette.estimate, Swatch::kCross);
  if (style.trails && c.robots) add("trail", palette.trail, Swatch::kLine);
  if (style.thrusts && c.forward_thrust) add("thrust ahead", ThrustColour(1), Swatch::kLine);
  if (style.thrusts && c.reverse_thrust) add("thrust astern", ThrustColour(-1), Swatch::kLine);
  return entries;
}

std::vector<std::string> EpisodeRenderer::Impl::TextLines(const SceneView& view, int step) const {
  // step, time, fitness, then the caption's items (two spaces apart in SceneView::caption,
  // e.g. "preys 3  range 1.95 m  opening 45 deg"), one a line
  char head[3][64];
  std::snprintf(head[0], sizeof(head[0]), "T = %d", step);
  std::snprintf(head[1], sizeof(head[1]), "t = %.1f s", view.time);
  std::snprintf(head[2], sizeof(head[2]), "fitness %s",
                FitnessText(view.fitness, Contents()).c_str());
  std::vector<std::string> lines = {head[0], head[1], head[2]};
  for (const std::string& item : CaptionItems(view.caption)) lines.push_back(item);
  return lines;
}

int EpisodeRenderer::Impl::BandWidth() const {
  // the widest of the text box (at the trial's last step and time, its largest fitness and
  // longest caption items) and the legend, with margins; the world keeps at least 16 px
  if (!style.text) return 0;
  const VideoContents& c = Contents();
  SceneView widest;
  widest.time = c.last_time;
  widest.fitness = c.negative_fitness ? -c.fitness_magnitude : c.fitness_magnitude;
  std::string text;
  for (const std::string& line : TextLines(widest, c.last_step)) text += line + "\n";
  for (const std::string& item : c.caption_items) text += item + "\n";
  const int margin = AnnotationMargin(height);
  int needed = TextBoxSize(text, context).first + 2 * margin;
  if (height >= kMinLegendHeight)
    needed = std::max(needed, LegendWidth(Legend(c, nullptr), height, context) + margin);
  return std::clamp(needed, 0, std::max(0, (width - 16) / 2));
}

void EpisodeRenderer::Impl::PaintBands() {
  // the bands in the background's colour: nothing of the world shows under the annotations
  if (band <= 0) return;
  for (const mjrRect& r : {mjrRect{0, 0, band, height}, mjrRect{width - band, 0, band, height}})
    mjr_rectangle(r, kBackground.r, kBackground.g, kBackground.b, 1);
}

void EpisodeRenderer::Impl::DrawAnnotations(const SceneView& view, int step) {
  // each label beside its place in the world; the text box and the scale bar in the left band,
  // the legend in the right one
  const double px_per_m = (height / 2.0) / HalfHeight(view);
  const int margin = AnnotationMargin(height);
  // (within the world, between the bands; a label that would cover one already written goes
  // below it: C's cluster and the memory of it share a place)
  const mjrRect world = {band, 0, std::max(1, width - 2 * band), height};
  std::vector<mjrRect> written;
  for (const SceneView::Label& label : view.labels) {
    const int x =
        static_cast<int>(width / 2.0 + (label.position.x() - view.frame_center.x()) * px_per_m) -
        band;
    int y =
        static_cast<int>(height / 2.0 + (label.position.y() - view.frame_center.y()) * px_per_m);
    if (x < 0 || x >= world.width || y < 0 || y >= height) continue;
    const auto [w, h] = TextBoxSize(label.text, context);
    for (bool moved = true; moved;) {
      moved = false;
      for (const mjrRect& r : written)
        if (x + margin < r.left + r.width && r.left < x + margin + w && y - margin > r.bottom &&
            y - margin - h < r.bottom + r.height) {
          y = r.bottom + margin;  // its top just under the other's bottom
          moved = true;
        }
    }
    DrawTextAt(world, x + margin, y - margin, label.text, context);
    written.push_back({x + margin, y - margin - h, w, h});
  }
  // rectangles from the bottom-left corner, as the layout's boxes from the top-left
  auto box = [&](const mjrRect& r) {
    return AnnotationLayout::Box{r.left, height - r.bottom - r.height, r.width, r.height};
  };
  layout = AnnotationLayout();
  layout.band = band;
  const mjrRect left = {0, 0, band, height}, right = {width - band, 0, band, height};
  std::string text;
  for (const std::string& line : TextLines(view, step)) text += (text.empty() ? "" : "\n") + line;
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, left, text.c_str(), "", &context);
  const auto [text_width, text_height] = TextBoxSize(text, context);
  layout.text = {0, 0, text_width, text_height};
  layout.scale_bar = box(DrawScaleBar(left, px_per_m, context));
  if (height < kMinLegendHeight) return;
  const std::vector<LegendEntry> entries = Legend(Contents(), &view);
  for (const LegendEntry& e : entries) layout.labels.push_back(e.label);
  std::vector<mjrRect> swatches;
  layout.legend = box(DrawLegend(right, entries, context, &swatches));
  for (const mjrRect& r : swatches) layout.swatches.push_back(box(r));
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
    for (int b : mobile_roots) top = std::max(top, data->xpos[3 * b + 2] + looks[b].top);
    estimate_z = std::max(estimate_z, top + kThrustClearance + 0.01);
    link_z = std::max(link_z, estimate_z + 0.01);
  }
  if (style.links) AddLinks(view, line_px, link_z, palette, &scene);
  if (style.estimates) AddEstimates(view, 1.5 * marker_m, 2 * line_px, estimate_z, palette, &scene);
  if (style.trails) AddTrails(trails, view, line_px, camera_height, palette, &scene);
  AddMinimumSizes(view, line_px);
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
    const int root = RootOf(thrust.origin);
    const double length = root >= 0 ? looks[root].length : BodyLook().length;
    ThrustArrowSize& size = thrust_sizes[i];
    size.full_length = kThrustArrowLength * length;
    size.half_width = std::max(kThrustHalfWidth * length, kThrustMinHalfWidthPx * metres_per_px);
    size.z = (root >= 0 ? d->xpos[3 * root + 2] + looks[root].top : thrust.z) + kThrustClearance;
  }
}

double EpisodeRenderer::Impl::HalfHeight(const SceneView& view) const {
  // the frame, with a margin, fitted to the world's aspect (the image less the bands)
  const double aspect = static_cast<double>(width - 2 * band) / height;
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

}  // namespace swarmsense

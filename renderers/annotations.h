// Internal: what the renderer writes over a rendered frame in 2D (after mjr_render, before
// mjr_readPixels): the text box (step, time, fitness, the scenario's caption), a scale bar and
// a legend whose swatches have the shapes of what they stand for, in bands left and right of
// the world (episode_renderer.h), and labels of named places (SceneView::labels). Sizes follow
// the image's height, so a 320x240 frame and a 1920x1080 one read alike. Rectangles are
// MuJoCo's: pixels from the image's bottom-left corner.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <utility>
#include <vector>

#include "src/eval/scene_view.h"

namespace swarmsense {

// MuJoCo's font scale (mjtFontScale, 50..300 %) for an image `height` px tall: the step
// nearest to 100 % per 480 px (240 px: 50 %, 480: 100 %, 720: 150 %, 1080: 250 %).
int FontScale(int height);

// Pixels of an annotation's margin, bar thickness and swatch size for an image `height` px
// tall: at least 1, 1/60 of the height for the margin.
int AnnotationMargin(int height);

// The scale bar's length in metres: the longest of 1, 2 or 5 x 10^k m that is at most
// `max_px` pixels long at `px_per_m` (at least 1 mm).
double ScaleBarMetres(double px_per_m, double max_px);

// The shape of a legend swatch: what the thing looks like in the frame.
enum class Swatch {
  kDisc,       // a body (robot, prey, intruder)
  kRing,       // a thin ring (a detected prey)
  kThickRing,  // a ring twice as thick (the target)
  kLine,       // a line (a message, a trail, a thrust)
  kCross,      // an x (an estimate)
  kSector,     // a circular sector (a sensor's field of view)
};

// A legend line: a swatch of a colour and shape, and what it stands for.
struct LegendEntry {
  std::string label;
  float rgba[4];
  Swatch shape = Swatch::kDisc;
  float backdrop[4] = {0, 0, 0, 0};  // the ground it is drawn on, when alpha > 0 (water)
};

// Width in pixels of `text` in the normal font (its widest line).
int TextWidth(const std::string& text, const mjrContext& context);

// Draws `shape` in colour `rgba` (opaque) filling the square `box`.
void DrawSwatch(const mjrRect& box, Swatch shape, const float rgba[4]);

// Draws the scale bar (dark, AnnotationMargin() thick, ScaleBarMetres(px_per_m, the band's
// width less 4 margins) long) in the bottom-left corner of `band`, its length written above;
// returns the rectangle it covers.
mjrRect DrawScaleBar(const mjrRect& band, double px_per_m, const mjrContext& context);

// Width in pixels of the legend of `entries` (swatch, gap, label and their margins).
int LegendWidth(const std::vector<LegendEntry>& entries, int height, const mjrContext& context);

// Draws the legend's entries, one a line from the top-left corner of `band`: a swatch, then its
// label; returns the rectangle it covers, and each swatch's in `swatches` when given.
mjrRect DrawLegend(const mjrRect& band, const std::vector<LegendEntry>& entries,
                   const mjrContext& context, std::vector<mjrRect>* swatches = nullptr);

// Width and height in pixels of the box mjr_overlay draws around `text` (lines '\n' apart).
std::pair<int, int> TextBoxSize(const std::string& text, const mjrContext& context);

// Draws `text` (lines separated by '\n') in a box whose top-left corner is pixel (x, y) of
// the viewport (y counted from its bottom), as mjr_overlay draws its boxes; a box that would
// leave the viewport is drawn left of x (and above y) instead.
void DrawTextAt(const mjrRect& viewport, int x, int y, const std::string& text,
                const mjrContext& context);

}  // namespace swarmsense

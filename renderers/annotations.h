// Internal: what the renderer writes over a rendered frame in 2D (after mjr_render, before
// mjr_readPixels): the text box (step, time, fitness, the scenario's caption), a scale bar and
// a legend of the colours on screen, and labels of named places (SceneView::labels). Sizes
// follow the image's height, so a 320x240 frame and a 1920x1080 one read alike.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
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

// A legend line: a colour swatch and what it stands for.
struct LegendEntry {
  std::string label;
  float rgba[4];
};

// Draws the scale bar (dark, AnnotationMargin() thick, ScaleBarMetres(px_per_m, 1/5 of the
// viewport's width) long) in the viewport's bottom-left corner with its length written above.
void DrawScaleBar(const mjrRect& viewport, double px_per_m, const mjrContext& context);

// Draws the legend's entries, one a line, in the viewport's bottom-right corner: a swatch of
// each colour (opaque) and its label.
void DrawLegend(const mjrRect& viewport, const std::vector<LegendEntry>& entries,
                const mjrContext& context);

// `items` joined into lines ('\n' between), two spaces between items on a line, each line at
// most `max_px` wide in the normal font where its items allow (an item longer is a line).
std::string PackLines(const std::vector<std::string>& items, int max_px, const mjrContext& context);

// Draws `text` (lines separated by '\n') in a box whose top-left corner is pixel (x, y) of
// the viewport (y counted from its bottom), as mjr_overlay draws its boxes; a box that would
// leave the viewport is drawn left of x (and above y) instead.
void DrawTextAt(const mjrRect& viewport, int x, int y, const std::string& text,
                const mjrContext& context);

}  // namespace swarmsense

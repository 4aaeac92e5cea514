#include "renderers/annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "src/core/palette.h"

namespace swarmsense {

namespace {

constexpr float kBar[3] = {kInk.r, kInk.g, kInk.b};  // scale bar

// Whether pixel centre (x, y) of a swatch (centred coordinates, in units of its half side) is
// inside `shape`; `w` is a line's half width in the same units.
bool InSwatch(Swatch shape, double x, double y, double w) {
  const double d = std::hypot(x, y);
  switch (shape) {
    case Swatch::kDisc:
      return d <= 0.8;
    case Swatch::kRing:
      return d >= 0.75 - 2 * w && d <= 0.75;
    case Swatch::kThickRing:
      return d >= 0.85 - 4 * w && d <= 0.85;
    case Swatch::kLine:
      return std::abs(y) <= w && std::abs(x) <= 0.95;
    case Swatch::kCross:
      return std::max(std::abs(x), std::abs(y)) <= 0.8 &&
             (std::abs(x - y) <= 1.5 * w || std::abs(x + y) <= 1.5 * w);
    case Swatch::kSector: {
      // apex at the left edge's middle, 60 deg opening towards +x, radius 1.9
      const double ax = x + 0.95;
      return std::hypot(ax, y) <= 1.9 && std::abs(y) <= ax * std::tan(M_PI / 6);
    }
  }
  return false;
}

}  // namespace

int TextWidth(const std::string& text, const mjrContext& context) {
  int widest = 0, width = 0;
  for (const char c : text) {
    if (c == '\n') {
      widest = std::max(widest, width);
      width = 0;
    } else if (c > 0 && c < 127) {
      width += context.charWidth[static_cast<int>(c)];
    }
  }
  return std::max(widest, width);
}

void DrawSwatch(const mjrRect& box, Swatch shape, const float rgba[4]) {
  // row by row, each run of pixels inside the shape one rectangle
  const int n = box.width;
  const double half = n / 2.0, w = std::max(0.5, n / 16.0) / half;
  for (int row = 0; row < box.height; ++row) {
    const double y = (row + 0.5 - box.height / 2.0) / half;
    int run = -1;
    for (int col = 0; col <= n; ++col) {
      const bool in = col < n && InSwatch(shape, (col + 0.5 - half) / half, y, w);
      if (in && run < 0) run = col;
      if (!in && run >= 0) {
        mjr_rectangle({box.left + run, box.bottom + row, col - run, 1}, rgba[0], rgba[1], rgba[2],
                      1);
        run = -1;
      }
    }
  }
}

int FontScale(int height) {
  // the nearest of 50, 100, ..., 300 % to 100 % per 480 px (ties go up)
  const double want = 100.0 * height / 480;
  const int step = static_cast<int>(std::floor(want / 50 + 0.5)) * 50;
  return std::clamp(step, static_cast<int>(mjFONTSCALE_50), static_cast<int>(mjFONTSCALE_300));
}

int AnnotationMargin(int height) { return std::max(1, height / 60); }

double ScaleBarMetres(double px_per_m, double max_px) {
  // the longest 1, 2 or 5 x 10^k m, k = -3..6, that fits
  const double most = max_px / px_per_m;
  double best = 1e-3;
  for (int k = -3; k <= 6; ++k)
    for (const double mantissa : {1.0, 2.0, 5.0})
      if (mantissa * std::pow(10.0, k) <= most * (1 + 1e-12)) best = mantissa * std::pow(10.0, k);
  return best;
}

mjrRect DrawScaleBar(const mjrRect& band, double px_per_m, const mjrContext& context) {
  // the bar in the band's bottom-left corner, its length in metres written above it
  const int margin = AnnotationMargin(band.height);
  const double metres = ScaleBarMetres(px_per_m, std::max(1, band.width - 4 * margin));
  const int length = static_cast<int>(std::lround(metres * px_per_m));
  const mjrRect bar = {band.left + 2 * margin, band.bottom + 2 * margin, length, margin};
  mjr_rectangle(bar, kBar[0], kBar[1], kBar[2], 1);
  char label[32];
  if (metres >= 1)
    std::snprintf(label, sizeof(label), "%g m", metres);
  else
    std::snprintf(label, sizeof(label), "%g cm", metres * 100);
  const mjrRect above = {bar.left, bar.bottom + bar.height + margin / 2, band.width - 2 * margin,
                         band.height / 2};
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, above, label, nullptr, &context);
  const auto [text_width, text_height] = TextBoxSize(label, context);
  return {bar.left, bar.bottom, std::max(length, text_width),
          bar.height + margin / 2 + text_height};
}

int LegendWidth(const std::vector<LegendEntry>& entries, int height, const mjrContext& context) {
  // as DrawLegend lays a line out: 2 margins, swatch, margin, the label's box (mjr_overlay pads
  // a text by less than a character's height)
  const int margin = AnnotationMargin(height);
  const int swatch = std::max(5, context.charHeight);
  int widest = 0;
  for (const LegendEntry& entry : entries)
    widest = std::max(widest, TextWidth(entry.label, context));
  return entries.empty() ? 0 : 2 * margin + swatch + margin + widest + context.charHeight;
}

mjrRect DrawLegend(const mjrRect& band, const std::vector<LegendEntry>& entries,
                   const mjrContext& context, std::vector<mjrRect>* swatches) {
  // one line per entry from the top down: the swatch, then the label's box right of it
  const int margin = AnnotationMargin(band.height);
  const int line = context.charHeight + margin;
  const int swatch = std::max(5, context.charHeight);
  const int left = band.left + 2 * margin, top = band.bottom + band.height - 2 * margin;
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& entry = entries[i];
    const int bottom = top - static_cast<int>(i + 1) * line;
    const mjrRect square = {left, bottom + (line - swatch) / 2, swatch, swatch};
    if (entry.backdrop[3] > 0)
      mjr_rectangle(square, entry.backdrop[0], entry.backdrop[1], entry.backdrop[2], 1);
    DrawSwatch(square, entry.shape, entry.rgba);
    if (swatches) swatches->push_back(square);
    const mjrRect box = {left + swatch + margin, bottom,
                         TextWidth(entry.label, context) + 4 * margin, line};
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, box, entry.label.c_str(), nullptr, &context);
  }
  const int lines = static_cast<int>(entries.size());
  return {left, top - lines * line, LegendWidth(entries, band.height, context) - 2 * margin,
          lines * line};
}

std::pair<int, int> TextBoxSize(const std::string& text, const mjrContext& context) {
  // mjr_overlay's box: the text and about a character's padding
  const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  return {TextWidth(text, context) + context.charHeight,
          lines * context.charHeight + context.charHeight / 2};
}

void DrawTextAt(const mjrRect& viewport, int x, int y, const std::string& text,
                const mjrContext& context) {
  // mjr_overlay puts the box in the top-left corner of the rectangle below-right of (x, y);
  // a box that would leave the viewport goes left of x and, near the bottom, above y
  const auto [box_width, box_height] = TextBoxSize(text, context);
  if (x + box_width > viewport.width) x = std::max(0, x - box_width);
  if (y - box_height < 0) y = std::min(viewport.height, y + box_height);
  const mjrRect below = {viewport.left + x, viewport.bottom, std::max(1, viewport.width - x),
                         std::max(1, y)};
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, below, text.c_str(), nullptr, &context);
}

}  // namespace swarmsense

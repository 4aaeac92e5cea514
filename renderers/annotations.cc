#include "renderers/annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarmsense {

namespace {

constexpr float kBar[3] = {0.1f, 0.1f, 0.1f};  // scale bar: near black

// Width in pixels of `text` in the normal font (its widest line).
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

}  // namespace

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

void DrawScaleBar(const mjrRect& viewport, double px_per_m, const mjrContext& context) {
  // the bar in the bottom-left corner, its length in metres written above it
  const int margin = AnnotationMargin(viewport.height);
  const double metres = ScaleBarMetres(px_per_m, viewport.width / 5.0);
  const int length = static_cast<int>(std::lround(metres * px_per_m));
  const mjrRect bar = {viewport.left + 2 * margin, viewport.bottom + 2 * margin, length, margin};
  mjr_rectangle(bar, kBar[0], kBar[1], kBar[2], 1);
  char label[32];
  if (metres >= 1)
    std::snprintf(label, sizeof(label), "%g m", metres);
  else
    std::snprintf(label, sizeof(label), "%g cm", metres * 100);
  const mjrRect above = {bar.left, bar.bottom + bar.height + margin / 2, viewport.width / 2,
                         viewport.height / 2};
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, above, label, nullptr, &context);
}

void DrawLegend(const mjrRect& viewport, const std::vector<LegendEntry>& entries,
                const mjrContext& context) {
  // one line per entry from the bottom up: the label's box, then the swatch right of it
  const int margin = AnnotationMargin(viewport.height);
  const int line = context.charHeight + margin;
  const int swatch = std::max(3, context.charHeight * 2 / 3);
  const int right = viewport.left + viewport.width - 2 * margin;
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& entry = entries[entries.size() - 1 - i];
    const int bottom = viewport.bottom + 2 * margin + static_cast<int>(i) * line;
    const mjrRect box = {right - swatch - margin - TextWidth(entry.label, context) - 4 * margin,
                         bottom, TextWidth(entry.label, context) + 4 * margin, line};
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, box, entry.label.c_str(), nullptr, &context);
    const mjrRect colour = {right - swatch, bottom + (line - swatch) / 2 - margin / 2, swatch,
                            swatch};
    mjr_rectangle(colour, entry.rgba[0], entry.rgba[1], entry.rgba[2], 1);
  }
}

std::string PackLines(const std::vector<std::string>& items, int max_px, const mjrContext& context) {
  std::string text, line;
  for (const std::string& item : items) {
    // this item on the current line if it fits, else on a new one
    const std::string longer = line.empty() ? item : line + "  " + item;
    if (!line.empty() && TextWidth(longer, context) > max_px) {
      text += (text.empty() ? "" : "\n") + line;
      line = item;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) text += (text.empty() ? "" : "\n") + line;
  return text;
}

void DrawTextAt(const mjrRect& viewport, int x, int y, const std::string& text,
                const mjrContext& context) {
  // mjr_overlay puts the box in the top-left corner of the rectangle below-right of (x, y);
  // a box that would leave the viewport goes left of x (its width: the text's and about a
  // character's padding) and, near the bottom, above y
  const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  const int box_width = TextWidth(text, context) + context.charHeight;
  const int box_height = lines * context.charHeight + context.charHeight / 2;
  if (x + box_width > viewport.width) x = std::max(0, x - box_width);
  if (y - box_height < 0) y = std::min(viewport.height, y + box_height);
  const mjrRect below = {viewport.left + x, viewport.bottom,
                         std::max(1, viewport.width - x), std::max(1, y)};
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, below, text.c_str(), nullptr, &context);
}

}  // namespace swarmsense

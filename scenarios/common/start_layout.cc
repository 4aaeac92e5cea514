#include "scenarios/common/start_layout.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/core/input_error.h"

namespace swarmsense {

namespace {

constexpr double kOvershoot = 1e-3;  // pairs are pushed to (1 + this) * spacing

// `p` moved back into `area` (onto its edge when outside).
Vec2 Clamp(const StartArea& area, const Vec2& p) {
  if (area.shape == StartArea::kSquare) {
    const double h = 0.5 * area.size;
    return p.cwiseMax(Vec2(-h, -h)).cwiseMin(Vec2(h, h));
  }
  const double r = p.norm();
  return r <= area.size ? p : Vec2(p * (area.size / r));
}

// One sweep over every pair in index order; true if any pair had to be pushed apart.
bool PushApart(const StartArea& area, double spacing, std::vector<Vec2>& p) {
  bool pushed = false;
  const double target = (1 + kOvershoot) * spacing;
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = i + 1; j < p.size(); ++j) {
      const Vec2 gap = p[j] - p[i];
      const double distance = gap.norm();
      if (distance >= spacing) continue;
      // half the shortfall each, along the line between them (east if they coincide)
      const Vec2 along = distance > 0 ? Vec2(gap / distance) : Vec2(1, 0);
      const Vec2 half = 0.5 * (target - distance) * along;
      p[i] = Clamp(area, p[i] - half);
      p[j] = Clamp(area, p[j] + half);
      pushed = true;
    }
  }
  return pushed;
}

}  // namespace

double StartArea::DistanceTo(const Vec2& p) const {
  if (shape == kDisc) return std::max(0.0, p.norm() - size);
  return (p - Clamp(*this, p)).norm();
}

double StartArea::Density(int count, double spacing) const {
  // the area grown by half a spacing all round
  const double area =
      shape == kSquare ? std::pow(size + spacing, 2) : M_PI * std::pow(size + 0.5 * spacing, 2);
  return count * M_PI * 0.25 * spacing * spacing / area;
}

StartArea FitStartArea(const StartArea& configured, int count, double spacing) {
  if (configured.Density(count, spacing) <= kMaxStartDensity) return configured;
  // solve Density = kMaxStartDensity for the size: area = count pi spacing^2 / (4 density)
  const double needed = count * M_PI * 0.25 * spacing * spacing / kMaxStartDensity;
  StartArea grown = configured;
  grown.size = configured.shape == StartArea::kSquare ? std::sqrt(needed) - spacing
                                                      : std::sqrt(needed / M_PI) - 0.5 * spacing;
  return grown;
}

Vec2 UniformIn(const StartArea& area, Rng& rng) {
  if (area.shape == StartArea::kSquare) {
    const double h = 0.5 * area.size;
    const double x = rng.Uniform(-h, h);
    return Vec2(x, rng.Uniform(-h, h));
  }
  const double r = area.size * std::sqrt(rng.Uniform());
  const double angle = rng.Uniform(-M_PI, M_PI);
  return Vec2(r * std::cos(angle), r * std::sin(angle));
}

std::vector<Vec2> SpreadStarts(const StartArea& area, int count, double spacing, Rng& rng,
                               const std::string& where) {
  // uniform draws, then pushed apart until no pair is closer than the spacing
  std::vector<Vec2> p;
  for (int i = 0; i < count; ++i) p.push_back(UniformIn(area, rng));
  for (int sweep = 0; sweep < kMaxStartSweeps; ++sweep)
    if (!PushApart(area, spacing, p)) return p;
  std::ostringstream message;
  message << where << ": cannot place " << count << " robots " << spacing << " m apart in a "
          << (area.shape == StartArea::kSquare ? "square of side " : "disc of radius ") << area.size
          << " m (density " << area.Density(count, spacing) << ", at most " << kMaxStartDensity
          << ")";
  throw InputError(message.str());
}

}  // namespace swarmsense

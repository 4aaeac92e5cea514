// Where a swarm starts: its robots spread without overlap over a square or a disc at the origin.
//
// JBotEvolver drew robots uniformly in their start area and let its collision handler push
// them apart during the trial; in MuJoCo that push ejects them faster than their wheels go. So
// the push happens before the trial, geometrically: centres are drawn uniformly in the area,
// then every pair closer than `spacing` (two body radii and a small gap) is pushed apart along
// the line between them, half each, and back into the area, sweep after sweep, until no pair
// is closer. Where nothing overlaps, nothing moves: at low density the starts are uniform.
//
// Where the area is too small for the robots (more than kMaxStartDensity of it covered), it
// grows with sqrt(count) to that density: that is the start area for, e.g., 100 robots. The
// density counts a disc of diameter `spacing` around each centre, over the area grown by half
// a spacing all round. Uniform draws pushed apart reach about 0.6 in a few hundred sweeps
// (measured: 1000 of 1000 layouts of 100 e-pucks at 0.55, about 1 ms each); plain rejection
// sampling jams near 0.45 (20 e-pucks in the 0.5 m square with a 1 cm gap, density 0.51: 96 %
// of layouts fail), so the thesis' own 20-robot square would have had to grow.
#pragma once

#include <string>
#include <vector>

#include "src/core/pose2.h"
#include "src/core/rng.h"

namespace swarmsense {

// Largest fraction of a start area that the robots' spacing discs may cover.
inline constexpr double kMaxStartDensity = 0.55;
// Sweeps of pushing apart before SpreadStarts gives up.
inline constexpr int kMaxStartSweeps = 2000;

// The centres' area: a square of side `size`, or a disc of radius `size`, at the origin (m).
struct StartArea {
  enum Shape { kSquare, kDisc } shape = kSquare;
  double size = 0;

  // Distance from `p` to the area (0 inside).
  double DistanceTo(const Vec2& p) const;
  // Fraction of the area (grown by spacing / 2 all round) that `count` discs of diameter
  // `spacing` cover.
  double Density(int count, double spacing) const;
};

// `configured`, or the same shape grown until `count` robots at `spacing` cover
// kMaxStartDensity of it.
StartArea FitStartArea(const StartArea& configured, int count, double spacing);

// `count` centres in `area`, every two at least `spacing` apart (m): uniform draws from `rng`,
// pushed apart. Throws InputError "<where>: cannot place <count> robots <spacing> m apart in
// ..." when they do not come apart within kMaxStartSweeps sweeps; `where` names the config key
// of the start area ("file:line: predator.start_square").
std::vector<Vec2> SpreadStarts(const StartArea& area, int count, double spacing, Rng& rng,
                               const std::string& where);

// A uniform point in `area`, drawn from `rng` (two draws).
Vec2 UniformIn(const StartArea& area, Rng& rng);

}  // namespace swarmsense

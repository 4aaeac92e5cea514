#include "src/physics/water.h"

#include <cmath>

#include "src/core/files.h"

namespace swarmsense {

constexpr double kGravity = 9.81;

double WaterSurfaceHeight(const Water& water, double x, double y, double t) {
  if (water.wave_amplitude == 0) return 0;
  // deep-water dispersion: omega^2 = g k
  const double omega = 2 * M_PI / water.wave_period;
  const double k = omega * omega / kGravity;
  const double along = x * std::cos(water.wave_direction) + y * std::sin(water.wave_direction);
  return water.wave_amplitude * std::sin(k * along - omega * t);
}

std::string WaterOptionAttributes(const Water& water) {
  return "density=\"" + ExactDouble(water.density) + "\" viscosity=\"" +
         ExactDouble(water.viscosity) + "\" wind=\"" + ExactDouble(water.current_x) + " " +
         ExactDouble(water.current_y) + " 0\"";
}

}  // namespace swarmsense

// The water of the aquatic fidelity: the medium MuJoCo's fluid model drags hulls through, its
// current, and an optional long-crested wave.
//
// MuJoCo 2.2.2 has a fluid model (drag from `density` and `viscosity`, relative to the
// medium's velocity `wind`) but no buoyancy and no free surface: the still water level is
// z = 0, and HullHydrostatics (hull_hydrostatics.h) adds buoyancy against the wave's surface.
#pragma once

#include <string>

namespace swarmsense {

struct Water {
  double density = 1000;                // kg/m^3, fresh water
  double viscosity = 0.0009;            // Pa s, fresh water at 25 C
  double current_x = 0, current_y = 0;  // m/s, the medium's velocity (MuJoCo's `wind`)
  // A deep-water sine wave: elevation amplitude (0 = flat water), period, and the direction
  // it travels (rad from the x axis); its length follows from the period, L = g T^2 / (2 pi).
  double wave_amplitude = 0;  // m
  double wave_period = 3;     // s
  double wave_direction = 0;  // rad
};

// Height of the water surface at (x, y) at time t (m; 0 when flat).
double WaterSurfaceHeight(const Water& water, double x, double y, double t);

// The <option> attributes that make MuJoCo's fluid model this water:
// density="..." viscosity="..." wind="cx cy 0".
std::string WaterOptionAttributes(const Water& water);

}  // namespace swarmsense

// Test support: the fluid of the 1-D phase-change problems (Stefan, sucking interface): saturated
// water and steam at 1 atm periodic in x over a bottom wall held at wall_K, gravity and surface
// tension off (a flat interface), open at the top, phase change on; `rows` particle rows of room.
#pragma once

#include "boilcht/fluid/fluid.hpp"

namespace boilcht::fluid::testing {

inline FluidConfig planar_layer(double spacing, int columns, int rows, double wall_K) {
  FluidConfig c;
  c.spacing_m = spacing;
  c.periodic_x = true;
  c.gravity_y_m_s2 = 0.0;
  c.surface_tension_N_m = 0.0;
  c.liquid = water::kSaturation1atm.liquid;
  c.vapour = water::kSaturation1atm.vapour;
  c.phase_change.enabled = true;
  c.domain = {0.0, 0.0, columns * spacing, rows * spacing};
  c.bottom.present = true;
  c.bottom.thermal = WallThermal::temperature;
  c.bottom.temperature_K = wall_K;
  return c;
}

}  // namespace boilcht::fluid::testing

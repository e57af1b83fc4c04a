// Test support: a channel periodic in x between a bottom and a top wall, filled with liquid on the
// lattice, no gravity. Tests and benchmarks set the body force, wall motion and solver they need.
#pragma once

#include "boilcht/fluid/fluid.hpp"

namespace boilcht::fluid::testing {

inline FluidConfig periodic_channel(double dr, int nx, int ny) {
  FluidConfig c;
  c.domain = {0.0, 0.0, nx * dr, ny * dr};
  c.periodic_x = true;
  c.bottom.present = c.top.present = true;
  c.blocks.push_back({c.domain, 293.15, 0.0, 0.0});
  c.spacing_m = dr;
  c.gravity_x_m_s2 = 0.0;
  c.gravity_y_m_s2 = 0.0;
  return c;
}

}  // namespace boilcht::fluid::testing

// Test support: the blocks of a disc of one phase in a box of the other (a steam bubble in water,
// a drop in steam), both at temperature_K. The disc is listed first so that it claims its sites.
#pragma once

#include <vector>

#include "boilcht/fluid/fluid.hpp"

namespace boilcht::fluid::testing {

inline std::vector<FluidBlock> disc_in_box(Phase disc_phase, double centre_x_m, double centre_y_m,
                                           double radius_m, const Rect& box, double temperature_K) {
  FluidBlock disc;
  disc.shape = FluidBlock::Shape::circle;
  disc.centre_x_m = centre_x_m;
  disc.centre_y_m = centre_y_m;
  disc.radius_m = radius_m;
  disc.phase = disc_phase;
  disc.temperature_K = temperature_K;
  FluidBlock rest;
  rest.region = box;
  rest.phase = disc_phase == Phase::vapour ? Phase::liquid : Phase::vapour;
  rest.temperature_K = temperature_K;
  return {disc, rest};
}

}  // namespace boilcht::fluid::testing

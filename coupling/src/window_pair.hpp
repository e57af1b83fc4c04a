// Internal: the Dirichlet–Neumann pair that both schemes repeat: the fluid steps with a given
// wall temperature, then the heater advances with the heat the fluid took, as energy per cell.
#pragma once

#include <vector>

#include "boilcht/coupling/coupling_scheme.hpp"

namespace boilcht::coupling {

WindowReport fluid_then_heater(const std::vector<double>& wall_temperature_K, double t_end_s,
                               heater::HeaterSolver& heater, fluid::FluidSolver& fluid,
                               const WallExchanger& exchanger);

}  // namespace boilcht::coupling

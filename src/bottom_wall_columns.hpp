// The heater's columns of timeseries.csv, always present (interface.md), in a fluid-only scene:
// there the fluid's bottom wall stands where a coupled scene's wetted face is, so the wall
// columns describe it (cases/README.md, "Heater columns in a fluid-only scene").
#pragma once

#include <boilcht/fluid/fluid.hpp>

#include <span>
#include <vector>

namespace boilcht {

// Heat that entered the fluid through its bottom wall (every wall and dummy particle of that
// side, corners included) since the fluid's last reset_wall_heat(), J/m.
double bottom_wall_heat_J_m(const fluid::ParticleSet& p, std::span<const double> wall_heat_J_m);

// time_s … energy_balance_rel for a fluid alone. Bottom wall at a prescribed temperature: its
// wall layer's mean and largest temperature, the last step's mean flux into the fluid
// (last_step_heat_J_m over the domain width and last_dt_s; 0 before the first step), the heat it
// gave since t = 0 as energy_out_J_m and as the loss of the wall's stored energy (nothing is
// generated: power 0, balance 0). Adiabatic bottom: no flux, no heat, no wall temperature (nan:
// its particles take no part in conduction). No bottom wall: flux and temperatures nan. The
// heater's own temperatures are nan: no solid is simulated.
std::vector<double> bottom_wall_columns(double t_s, const fluid::FluidConfig& config, const fluid::ParticleSet& p,
                                        double last_step_heat_J_m, double last_dt_s, double heat_since_start_J_m);

}  // namespace boilcht

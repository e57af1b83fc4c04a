// Test support: conduction in stagnant liquid next to a suddenly heated wall (periodic channel,
// bottom wall stepped from T0 to T_w at t = 0, adiabatic top), against the erf solution
// T = T_w + (T0 − T_w) erf(y / 2 sqrt(αt)); the energy balance between the stored heat and the
// wall pair fluxes. Used by the verification test and by bench_fluid_tradeoff.
#pragma once

#include <algorithm>
#include <ctime>
#include <cmath>
#include <string>

#include "advance_to.hpp"
#include "boilcht/fluid/fluid.hpp"
#include "periodic_channel.hpp"

namespace boilcht::fluid::testing {

struct ConductionResult {
  double error = 0.0;     // max |T − T_erf|/(T_w − T0) over the fluid particles at t_end
  double stored_J_m = 0.0, wall_J_m = 0.0, balance = 0.0;  // |stored − wall|/|wall|
  double u_max = 0.0;     // stagnant: must stay ~0
  double t_end = 0.0;
  int steps = 0;
  double cpu_s = 0.0;  // process CPU time (one thread: robust on a shared machine)
};

// Δr = dr; the liquid layer is 60 mm deep and 8 particles wide; run to t_end = 64 (1 mm)²/α
// (diffusion length 2 sqrt(αt) = 16 mm, a quarter of the depth). diffusion_factor scales the
// thermal time-step limit (method.md §7).
inline ConductionResult conduction_erf(double dr, LaplacianNormalisation normalisation, double diffusion_factor = 0.5) {
  const double t_wall = 353.15, t0 = 293.15, depth = 0.06;
  FluidConfig c = periodic_channel(dr, 8, static_cast<int>(std::lround(depth / dr)));
  c.laplacian_normalisation = normalisation;
  c.bottom.thermal = WallThermal::temperature;
  c.bottom.temperature_K = t_wall;
  c.top.thermal = WallThermal::adiabatic;
  c.blocks[0].temperature_K = t0;
  c.time_step.max_s = 1.0e3;  // stagnant: the viscous and thermal limits of method.md §7 set Δt
  c.time_step.diffusion_factor = diffusion_factor;
  c.threads = 1;
  const std::clock_t cpu0 = std::clock();
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  const double alpha = c.liquid.conductivity_W_mK / (c.liquid.density_kg_m3 * c.liquid.specific_heat_J_kgK);
  const double e0 = s.thermal_energy_J_m();
  ConductionResult r;
  r.t_end = 64.0 * 1.0e-6 / alpha;
  r.steps = advance_to(s, r.t_end);
  const double t = s.time_s();
  for (std::size_t i = 0; i < p.size(); ++i) {
    r.u_max = std::max(r.u_max, std::hypot(p.u[i], p.v[i]));
    if (p.kind[i] != Kind::fluid) continue;
    const double y = p.y[i] - c.domain.y_min;  // wall surface at y_min
    const double ref = t_wall + (t0 - t_wall) * std::erf(y / (2.0 * std::sqrt(alpha * t)));
    r.error = std::max(r.error, std::abs(p.temperature[i] - ref) / (t_wall - t0));
  }
  r.stored_J_m = s.thermal_energy_J_m() - e0;
  r.wall_J_m = s.total_wall_heat_J_m();
  r.balance = std::abs(r.stored_J_m - r.wall_J_m) / std::abs(r.wall_J_m);
  r.cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return r;
}

}  // namespace boilcht::fluid::testing

#include "window_pair.hpp"

#include <boilcht/fluid/fluid.hpp>
#include <boilcht/heater/heater.hpp>

#include <fmt/format.h>

#include <cmath>
#include <numeric>

#include "boilcht/coupling/wall_exchanger.hpp"

namespace boilcht::coupling {

WindowReport fluid_then_heater(const std::vector<double>& wall_temperature_K, double t_end_s,
                               heater::HeaterSolver& heater, fluid::FluidSolver& fluid,
                               const WallExchanger& exchanger) {
  const double dt = t_end_s - heater.time();
  for (const double T : wall_temperature_K) {
    // A wall at or below 0 K (or not a number) is the signature of an unstable coupling.
    if (!(T > 0.0) || !std::isfinite(T)) {
      throw CouplingFailure(fmt::format("the wall temperature handed to the fluid is {} K at t = {:.9g} s: the "
                                        "coupling is unstable (serial-explicit with a heater of small heat capacity "
                                        "against the fluid's step: use scheme = \"serial-implicit\")",
                                        T, heater.time()),
                            heater.time());
    }
  }
  exchanger.send_wall_temperature(wall_temperature_K, fluid);
  fluid.reset_wall_heat();
  fluid.step(dt);
  // Energy, not a sampled flux: the heater receives exactly what the fluid took this window,
  // as a flux held constant over the window (flux · width · dt = energy).
  const std::vector<double> heat = exchanger.heat_to_heater(fluid);
  std::vector<double> flux(heat.size());
  for (std::size_t i = 0; i < heat.size(); ++i) flux[i] = heat[i] / (exchanger.cell_widths()[i] * dt);
  heater.set_top_heat_flux(flux);
  heater.advance_to(t_end_s);
  WindowReport r;
  r.iterations = 1;
  r.fluid_heat_J_m = exchanger.heat_from_particles(fluid);
  const std::vector<double> out = heater.top_energy_last_advance();
  r.heater_heat_J_m = std::accumulate(out.begin(), out.end(), 0.0);
  return r;
}

}  // namespace boilcht::coupling

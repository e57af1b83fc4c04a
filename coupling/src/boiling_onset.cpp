#include "boilcht/coupling/boiling_onset.hpp"

#include <cmath>
#include <limits>

namespace boilcht::coupling {

OnsetIndicators boiling_onset(double wall_temperature_K, double bulk_temperature_K, double heat_flux_W_m2,
                              double liquid_conductivity_W_mK, const fluid::water::Saturation& sat) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  OnsetIndicators o;
  const double t_sat = sat.temperature_K;
  o.wall_superheat_K = wall_temperature_K - t_sat;
  const double group = sat.surface_tension_N_m * t_sat / (sat.vapour.density_kg_m3 * sat.latent_heat_J_kg);
  const double theta_w = wall_temperature_K - bulk_temperature_K;
  if (heat_flux_W_m2 > 0.0 && theta_w > 0.0) {
    o.thermal_layer_m = liquid_conductivity_W_mK * theta_w / heat_flux_W_m2;
    const double a = 12.8 * group / o.thermal_layer_m;
    const double theta_s = std::max(0.0, t_sat - bulk_temperature_K);
    o.hsu_superheat_K = 0.5 * (a + std::sqrt(a * a + 4.0 * a * theta_s));
    o.davis_anderson_superheat_K = std::sqrt(8.0 * group * heat_flux_W_m2 / liquid_conductivity_W_mK);
  } else {
    o.thermal_layer_m = inf;
    o.hsu_superheat_K = inf;
    o.davis_anderson_superheat_K = inf;
  }
  o.hsu_met = o.wall_superheat_K >= o.hsu_superheat_K;
  o.davis_anderson_met = o.wall_superheat_K >= o.davis_anderson_superheat_K;
  return o;
}

}  // namespace boilcht::coupling

// Vapour properties that follow temperature (properties/vapour_properties.hpp).
#include "properties/vapour_properties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace boilcht::fluid {

std::ptrdiff_t follow_vapour_temperature(ParticleSet& ps, const VapourExpansion* expansion) {
  const double t_max = water::vapour_table_range().max_K;
  std::ptrdiff_t beyond = -1;
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static) reduction(max : beyond)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid || ps.phase[i] != Phase::vapour) continue;
    if (!(ps.temperature[i] <= t_max)) {
      beyond = std::max(beyond, static_cast<std::ptrdiff_t>(i));
      continue;
    }
    const PhaseProperties p = water::vapour_at(ps.temperature[i]);
    ps.conductivity[i] = p.conductivity_W_mK;
    ps.specific_heat[i] = p.specific_heat_J_kgK;
    ps.viscosity[i] = p.viscosity_Pa_s;
    if (!expansion) {
      ps.density[i] = p.density_kg_m3;
      ps.mass[i] = p.density_kg_m3 * ps.spacing[i] * ps.spacing[i];
      continue;
    }
    if (p.density_kg_m3 == ps.density[i]) continue;
    expansion->volume_source[i] += (ps.density[i] / p.density_kg_m3 - 1.0) / expansion->dt_s;
    expansion->changed[i] = 1;
    ps.density[i] = p.density_kg_m3;
    ps.spacing[i] = std::sqrt(ps.mass[i] / p.density_kg_m3);
    ps.effective_radius[i] = expansion->kernel_ratio * ps.spacing[i];
  }
  return beyond;
}

double vapour_temperature_after(double t, double e, double b, double t_s) {
  const water::TableRange range = water::vapour_table_range();
  if (!(t <= range.max_K)) return std::nan("");
  const double h_max = water::vapour_sensible_enthalpy(range.max_K);
  const double target = water::vapour_sensible_enthalpy(t) + e;  // H(T') + b T' = target + b T_s
  if (b == 0.0) return target <= h_max ? water::vapour_temperature_at_enthalpy(target) : std::nan("");
  if (h_max + b * range.max_K < target + b * t_s) return std::nan("");
  // Newton on the increasing g(T') = H(T') + b (T' − T_s) − target, from the step with c_p(T);
  // H is piecewise quadratic with a continuous c_p, so it converges in a few iterations.
  const double cp = water::vapour_at(t).specific_heat_J_kgK;
  double x = std::min((cp * t + e + b * t_s) / (cp + b), range.max_K);
  for (int k = 0; k < 50; ++k) {
    const double g = water::vapour_sensible_enthalpy(x) + b * (x - t_s) - target;
    const double step = g / (water::vapour_at(x).specific_heat_J_kgK + b);
    x = std::min(x - step, range.max_K);
    if (std::abs(step) <= 1e-13 * x) break;
  }
  return x;
}

}  // namespace boilcht::fluid

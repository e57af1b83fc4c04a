#include "bottom_wall_columns.hpp"

#include <algorithm>
#include <limits>

namespace boilcht {

double bottom_wall_heat_J_m(const fluid::ParticleSet& p, std::span<const double> wall_heat_J_m) {
  double heat = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.side[i] == fluid::Side::bottom) heat += wall_heat_J_m[i];
  return heat;
}

std::vector<double> bottom_wall_columns(double t_s, const fluid::FluidConfig& config, const fluid::ParticleSet& p,
                                        double last_step_heat_J_m, double last_dt_s, double heat_since_start_J_m) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const fluid::WallSide& bottom = config.bottom;
  if (!bottom.present) return {t_s, 0.0, nan, nan, nan, nan, nan, 0.0, 0.0, 0.0, 0.0};
  if (bottom.thermal == fluid::WallThermal::adiabatic) return {t_s, 0.0, nan, nan, nan, nan, 0.0, 0.0, 0.0, 0.0, 0.0};
  // The wall layer under the domain (corners excluded), each particle weighted by its length.
  double length = 0.0, weighted = 0.0, hottest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != fluid::Kind::wall || p.side[i] != fluid::Side::bottom) continue;
    if (p.x[i] < config.domain.x_min || p.x[i] > config.domain.x_max) continue;
    length += p.spacing[i];
    weighted += p.spacing[i] * p.temperature[i];
    hottest = std::max(hottest, p.temperature[i]);
  }
  const double width = config.domain.x_max - config.domain.x_min;
  const double flux = last_dt_s > 0.0 ? last_step_heat_J_m / (width * last_dt_s) : 0.0;
  if (length == 0.0) weighted = hottest = nan, length = 1.0;
  return {t_s, 0.0, nan, nan, weighted / length, hottest, flux, 0.0, 0.0 - heat_since_start_J_m, heat_since_start_J_m, 0.0};
}

}  // namespace boilcht

#include "wall_water_properties.hpp"

#include <algorithm>

namespace boilcht::coupling {
namespace {

using fluid::PhaseProperties;

// Central differences of the module's piecewise (log-)linear tables: their slope inside a row
// interval (the average of the two at a row).
constexpr double kSlopeStep_K = 1e-4;

PhaseProperties difference(const PhaseProperties& a, const PhaseProperties& b, double dT) {
  return {(b.density_kg_m3 - a.density_kg_m3) / dT, (b.viscosity_Pa_s - a.viscosity_Pa_s) / dT,
          (b.conductivity_W_mK - a.conductivity_W_mK) / dT, (b.specific_heat_J_kgK - a.specific_heat_J_kgK) / dT,
          (b.sound_speed_m_s - a.sound_speed_m_s) / dT};
}

double held_liquid_T(double T) {
  const fluid::water::TableRange r = fluid::water::liquid_table_range();
  return std::clamp(T, r.min_K, r.max_K);
}

double expansion(double T) { return fluid::water::liquid_expansion_at(held_liquid_T(T)); }

PhaseProperties liquid_held(double T) { return fluid::water::liquid_at(held_liquid_T(T)); }

PhaseProperties steam_extended(double T) {
  const fluid::water::TableRange r = fluid::water::steam_table_range();
  if (T <= r.max_K) return fluid::water::steam_at(std::max(T, r.min_K));
  const double step = 10.0;  // the table's last interval
  const PhaseProperties b = fluid::water::steam_at(r.max_K);
  const PhaseProperties slope = difference(fluid::water::steam_at(r.max_K - step), b, step);
  const double x = T - r.max_K;
  return {b.density_kg_m3 * r.max_K / T, b.viscosity_Pa_s + slope.viscosity_Pa_s * x,
          b.conductivity_W_mK + slope.conductivity_W_mK * x, b.specific_heat_J_kgK + slope.specific_heat_J_kgK * x,
          b.sound_speed_m_s};
}

template <class F>
PhaseProperties with_slope(F f, double T, PhaseProperties* slope) {
  if (slope) *slope = difference(f(T - kSlopeStep_K), f(T + kSlopeStep_K), 2.0 * kSlopeStep_K);
  return f(T);
}

}  // namespace

PhaseProperties liquid_water(double T_K, PhaseProperties* slope_per_K) { return with_slope(liquid_held, T_K, slope_per_K); }

double liquid_expansion_1_K(double T_K, double* slope_per_K) {
  if (slope_per_K) *slope_per_K = (expansion(T_K + kSlopeStep_K) - expansion(T_K - kSlopeStep_K)) / (2.0 * kSlopeStep_K);
  return expansion(T_K);
}

PhaseProperties steam(double T_K, PhaseProperties* slope_per_K) { return with_slope(steam_extended, T_K, slope_per_K); }

}  // namespace boilcht::coupling

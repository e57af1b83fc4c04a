#include "boilcht/coupling/film_boiling_reference.hpp"

#include <cmath>
#include <stdexcept>

#include "berenson.hpp"

namespace boilcht::coupling {

double FilmBoilingReference::nusselt(double flux_W_m2) const {
  return flux_W_m2 * berenson_length_m / (vapour_conductivity_W_mK * wall_superheat_K);
}

FilmBoilingReference film_boiling_reference(double wall_superheat_K, double gravity_m_s2) {
  if (!(std::isfinite(wall_superheat_K) && wall_superheat_K > 0.0 && std::isfinite(gravity_m_s2) && gravity_m_s2 > 0.0))
    throw std::invalid_argument("film_boiling_reference: needs a wall superheat > 0 and a gravity > 0");
  const fluid::water::Saturation& sat = fluid::water::kSaturation1atm;
  FilmBoilingReference r;
  r.wall_superheat_K = wall_superheat_K;
  r.film_temperature_K = sat.temperature_K + 0.5 * wall_superheat_K;
  const fluid::PhaseProperties v = fluid::water::vapour_at(r.film_temperature_K);
  const double dT = wall_superheat_K, g = gravity_m_s2;
  r.vapour_conductivity_W_mK = v.conductivity_W_mK;
  r.berenson_length_m = berenson_length_m(sat, g);
  r.berenson_W_m2 = berenson_htc(v.conductivity_W_mK, v.density_kg_m3, v.specific_heat_J_kgK, v.viscosity_Pa_s, dT,
                                 sat, g) * dT;
  // Klimenko (1981) as verification.md §1.3 writes it on l₀: laminar below Gr₀ = 4.03e5.
  const double l0 = r.berenson_length_m;
  const double nu = v.viscosity_Pa_s / v.density_kg_m3;
  r.klimenko_grashof = g / (nu * nu) * (sat.liquid.density_kg_m3 / v.density_kg_m3 - 1.0) * l0 * l0 * l0;
  r.jakob = v.specific_heat_J_kgK * dT / sat.latent_heat_J_kg;
  const double prandtl = v.viscosity_Pa_s * v.specific_heat_J_kgK / v.conductivity_W_mK;
  const double nu0 =
      r.klimenko_grashof <= 4.03e5
          ? 0.19 * std::cbrt(r.klimenko_grashof * prandtl) * (r.jakob <= 0.71 ? 1.0 : 0.89 / std::cbrt(r.jakob))
          : 0.0216 * std::sqrt(r.klimenko_grashof) * std::cbrt(prandtl) *
                (r.jakob <= 0.5 ? 1.0 : 0.71 / std::sqrt(r.jakob));
  r.klimenko_W_m2 = nu0 * v.conductivity_W_mK / l0 * dT;
  return r;
}

}  // namespace boilcht::coupling

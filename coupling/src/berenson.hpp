// Berenson (1961), film boiling on a horizontal surface (verification.md §1.1), written once for
// the boiling curve (a Dual scalar for dq/dT_w) and the film-boiling reference (double):
//   h = 0.425 [k_v³ ρ_v (ρ_l − ρ_v) g h'_fg / (μ_v ΔT l₀)]^{1/4},  h'_fg = h_fg + 0.5 c_p,v ΔT,
// l₀ = √(σ/(g(ρ_l − ρ_sat,v))), vapour properties at the film temperature, ρ_l, σ, h_fg at T_sat.
#pragma once

#include <cmath>

#include <boilcht/fluid/water_properties.hpp>

namespace boilcht::coupling {

inline double berenson_length_m(const fluid::water::Saturation& sat, double gravity_m_s2) {
  return std::sqrt(sat.surface_tension_N_m / (gravity_m_s2 * (sat.liquid.density_kg_m3 - sat.vapour.density_kg_m3)));
}

// The heat-transfer coefficient, W/(m² K).
template <class S>
S berenson_htc(const S& k_v, const S& rho_v, const S& cp_v, const S& mu_v, const S& dT,
               const fluid::water::Saturation& sat, double gravity_m_s2) {
  using std::pow;
  const double rho_l = sat.liquid.density_kg_m3;
  const S h_fg_modified = sat.latent_heat_J_kg + 0.5 * cp_v * dT;
  return 0.425 * pow(k_v * k_v * k_v * rho_v * (rho_l - rho_v) * gravity_m_s2 * h_fg_modified /
                         (mu_v * dT * berenson_length_m(sat, gravity_m_s2)),
                     0.25);
}

}  // namespace boilcht::coupling

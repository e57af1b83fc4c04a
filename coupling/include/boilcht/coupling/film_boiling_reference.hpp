// Film boiling of saturated water at 1 atm on a horizontal wall at T_sat + ΔT: the correlations a
// simulated film is compared with (verification.md §1), from the one property source
// (boilcht/fluid/water_properties.hpp: ρ_l, σ, h_fg at saturation, the steam table at the film
// temperature T_f = T_sat + ΔT/2), and the Nusselt number Nu = q l₀/(k_v ΔT), l₀ = √(σ/(gΔρ)).
#pragma once

namespace boilcht::coupling {

struct FilmBoilingReference {
  double wall_superheat_K = 0.0;
  double film_temperature_K = 0.0;
  double vapour_conductivity_W_mK = 0.0;  // k_v at T_f
  double berenson_length_m = 0.0;         // l₀ = √(σ/(g(ρ_l − ρ_v))), saturated densities
  double berenson_W_m2 = 0.0;             // Berenson (1961), h'_fg = h_fg + 0.5 c_p,v ΔT
  double klimenko_W_m2 = 0.0;             // Klimenko (1981) on l₀ (Gr₀ threshold 4.03e5)
  double klimenko_grashof = 0.0;          // Gr₀ = (g/ν_v²)(ρ_l/ρ_v − 1) l₀³
  double jakob = 0.0;                     // Ja_v = c_p,v ΔT/h_fg
  // Nu of a wall flux q, W/m²: q l₀/(k_v ΔT).
  double nusselt(double flux_W_m2) const;
};

// Throws std::invalid_argument unless ΔT > 0 and g > 0 (finite); std::out_of_range when T_f lies
// beyond the steam table (above 800 K, ΔT > 854 K).
FilmBoilingReference film_boiling_reference(double wall_superheat_K, double gravity_m_s2);

}  // namespace boilcht::coupling

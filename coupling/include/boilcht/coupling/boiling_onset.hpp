// Boiling-onset indicators for nucleate-boiling-onset analysis (verification.md §6), from the
// wall temperature and the heat flux the liquid takes through the wall:
//   thermal layer   δ_t = k_l (T_w − T_∞) / q                     (linear near-wall profile)
//   Hsu (1962)      onset when (θ_w − θ_s)² ≥ A θ_w,  A = 12.8 σ T_sat / (ρ_v h_fg δ_t),
//                   θ = T − T_∞, θ_s = T_sat − T_∞; the onset wall superheat is
//                   ΔT_Hsu = [A + sqrt(A² + 4 A θ_s)] / 2   (= A for saturated liquid)
//   Davis & Anderson (1966) tangency  q = k_l ρ_v h_fg ΔT² / (8 σ T_sat)
//                   ⇒ ΔT_DA = sqrt(8 σ T_sat q / (k_l ρ_v h_fg))
// These are lower bounds on the incipient superheat (they assume every cavity size is there).
#pragma once

#include "boilcht/fluid/water_properties.hpp"

namespace boilcht::coupling {

struct OnsetIndicators {
  double wall_superheat_K = 0.0;           // T_w − T_sat
  double thermal_layer_m = 0.0;            // δ_t; +inf while no heat flows into the liquid
  double hsu_superheat_K = 0.0;            // onset superheat by Hsu; +inf when δ_t is infinite
  double davis_anderson_superheat_K = 0.0; // onset superheat by Davis–Anderson
  bool hsu_met = false;
  bool davis_anderson_met = false;
};

OnsetIndicators boiling_onset(double wall_temperature_K, double bulk_temperature_K, double heat_flux_W_m2,
                              double liquid_conductivity_W_mK, const fluid::water::Saturation& sat);

}  // namespace boilcht::coupling

// Test support: the sucking-interface problem (verification.md §3.2, Welch & Wilson 2000): a wall at
// y = 0 and a vapour layer 0 < y < δ(t) both at T_sat, at rest; liquid above, T → T_∞, moving
// with u_l = ε dδ/dt, ε = 1 − ρ_v/ρ_l. With r = ρ_v/ρ_l and η = (y − y_s)/(2√(α_l t)):
//   T = T_∞ − (T_∞ − T_sat) erfc(η − εβ)/erfc(βr),   δ = y_s + 2β√(α_l t),
//   β exp(β²r²) erfc(βr) = Ja/√π,   Ja = ρ_l c_p,l (T_∞ − T_sat)/(ρ_v h_fg).
// The vapour conducts nothing and the liquid sees only the interface, so the problem is the same
// for any shift y_s (§3.2 has y_s = 0). Derived here from that invariance: with T_∞ < T_sat
// (Ja < 0, β < 0) the same formulas describe a vapour layer condensing under subcooled liquid,
// y_s chosen so that δ(t₀) is the layer the run starts from.
// The fluid: planar_layer.hpp over the bottom wall at T_sat; started at t₀ from the analytic
// profile, one liquid block per row.
#pragma once

#include <cmath>
#include <numbers>

#include "boilcht/fluid/fluid.hpp"
#include "planar_layer.hpp"

namespace boilcht::fluid::testing {

// β of §3.2 for a Jakob number Ja (< 0: condensing) and density ratio r = ρ_v/ρ_l, by bisection:
// β exp(β²r²) erfc(βr) rises monotonically in β for r < 1.
inline double sucking_interface_beta(double ja, double r) {
  const auto f = [r](double b) { return b * std::exp(b * b * r * r) * std::erfc(b * r); };
  double lo = std::min(0.0, 2.0 * ja), hi = std::max(0.0, 2.0 * ja);  // |β| < |Ja| for r ≪ 1
  for (int k = 0; k < 200; ++k) {
    const double b = 0.5 * (lo + hi);
    (f(b) < ja / std::sqrt(std::numbers::pi) ? lo : hi) = b;
  }
  return 0.5 * (lo + hi);
}

struct SuckingInterface {
  double superheat_K, t_sat_K, alpha_l, ratio, epsilon, beta;
  double shift_m = 0.0;  // y_s
  // superheat = T_∞ − T_sat, negative for subcooled liquid.
  explicit SuckingInterface(double superheat)
      : superheat_K(superheat), t_sat_K(water::kSaturation1atm.temperature_K) {
    const PhaseProperties& l = water::kSaturation1atm.liquid;
    const PhaseProperties& v = water::kSaturation1atm.vapour;
    alpha_l = l.conductivity_W_mK / (l.density_kg_m3 * l.specific_heat_J_kgK);
    ratio = v.density_kg_m3 / l.density_kg_m3;
    epsilon = 1.0 - ratio;
    const double ja = l.density_kg_m3 * l.specific_heat_J_kgK * superheat /
                      (v.density_kg_m3 * water::kSaturation1atm.latent_heat_J_kg);
    beta = sucking_interface_beta(ja, ratio);
  }
  double thickness_m(double t) const { return shift_m + 2.0 * beta * std::sqrt(alpha_l * t); }
  double liquid_velocity_m_s(double t) const { return epsilon * beta * std::sqrt(alpha_l / t); }
  double temperature_K(double y, double t) const {
    if (y <= thickness_m(t)) return t_sat_K;
    const double eta = (y - shift_m) / (2.0 * std::sqrt(alpha_l * t));
    return t_sat_K + superheat_K - superheat_K * std::erfc(eta - epsilon * beta) / std::erfc(beta * ratio);
  }

  // `columns` particles wide, the vapour layer `vapour_rows` thick at t₀, `liquid_rows` of liquid
  // over it at the analytic profile and velocity, room above for the liquid to rise by `growth_rows`. Growing
  // (superheat > 0) the layer starts at δ(t₀) = 2β√(α_l t₀); condensing, y_s = δ₀ − 2β√(α_l t₀).
  FluidConfig config(double spacing, int columns, int vapour_rows, int liquid_rows, int growth_rows, double t0) {
    const double width = columns * spacing, delta0 = vapour_rows * spacing;
    shift_m = delta0 - 2.0 * beta * std::sqrt(alpha_l * t0);
    FluidConfig c = planar_layer(spacing, columns, vapour_rows + liquid_rows + growth_rows, t_sat_K);
    // The resting layer is unstable at the default γ = 0.2, with or without phase change
    // (cases/README.md, [fluid.phase_change]; issue [rest-stability]); under 20–30 liquid rows also
    // at the Stefan set-up's 0.05 (the top of the liquid leaves the domain after 1.3–2.2 ms), not
    // at 0.02 or 0 (measured without phase change): the seed's eq. 12, no density correction.
    c.pressure.source_relaxation = 0.0;
    FluidBlock vapour;
    vapour.region = {0.0, 0.0, width, delta0};
    vapour.phase = Phase::vapour;
    vapour.temperature_K = t_sat_K;
    c.blocks.push_back(vapour);
    for (int k = 0; k < liquid_rows; ++k) {
      FluidBlock b;
      b.region = {0.0, delta0 + k * spacing, width, delta0 + (k + 1) * spacing};
      b.temperature_K = temperature_K(delta0 + (k + 0.5) * spacing, t0);
      b.velocity_y_m_s = liquid_velocity_m_s(t0);
      c.blocks.push_back(b);
    }
    return c;
  }
};

}  // namespace boilcht::fluid::testing

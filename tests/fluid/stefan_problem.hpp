// Test support: the 1-D Stefan problem of a vapour layer on a superheated wall (verification.md
// §3.1, Welch & Wilson 2000): wall at y = 0 held at T_w, vapour 0 < y < δ(t) at rest, liquid above
// at T_sat. T = T_w − ΔT erf(y/(2√(α_v t)))/erf β, δ = 2β√(α_v t), β e^{β²} erf β = Ja_v/√π.
// The fluid: planar_layer.hpp over the heated bottom wall; started at t₀ from the analytic
// profile, one block per row.
#pragma once

#include <cmath>
#include <numbers>

#include "boilcht/fluid/fluid.hpp"
#include "planar_layer.hpp"

namespace boilcht::fluid::testing {

struct StefanVapourLayer {
  double superheat_K, t_sat_K, h_fg, alpha_v, beta;
  explicit StefanVapourLayer(double superheat, const PhaseProperties& v = water::kSaturation1atm.vapour)
      : superheat_K(superheat), t_sat_K(water::kSaturation1atm.temperature_K),
        h_fg(water::kSaturation1atm.latent_heat_J_kg),
        alpha_v(v.conductivity_W_mK / (v.density_kg_m3 * v.specific_heat_J_kgK)) {
    const double ja = v.specific_heat_J_kgK * superheat / h_fg;
    double lo = 0.0, hi = 2.0;  // β e^{β²} erf β rises monotonically
    for (int k = 0; k < 200; ++k) {
      const double b = 0.5 * (lo + hi);
      (b * std::exp(b * b) * std::erf(b) < ja / std::sqrt(std::numbers::pi) ? lo : hi) = b;
    }
    beta = 0.5 * (lo + hi);
  }
  double thickness_m(double t) const { return 2.0 * beta * std::sqrt(alpha_v * t); }
  double time_of_thickness_s(double delta) const { return std::pow(delta / (2.0 * beta), 2) / alpha_v; }
  double temperature_K(double y, double t) const {
    const double x = std::min(y, thickness_m(t));
    return t_sat_K + superheat_K - superheat_K * std::erf(x / (2.0 * std::sqrt(alpha_v * t))) / std::erf(beta);
  }
  double wall_flux_W_m2(double k_v, double t) const {
    return k_v * superheat_K / (std::sqrt(std::numbers::pi * alpha_v * t) * std::erf(beta));
  }

  // `columns` particles wide, the vapour layer `vapour_rows` thick at t₀ = the time of that
  // thickness, `liquid_rows` of saturated liquid over it, room above for the layer to grow by
  // `growth_rows`.
  FluidConfig config(double spacing, int columns, int vapour_rows, int liquid_rows, int growth_rows) const {
    FluidConfig c = planar_layer(spacing, columns, vapour_rows + liquid_rows + growth_rows, t_sat_K + superheat_K);
    // γ = 0.2 (the default) with phase change: the wall flux +4.2 % at 1.1 δ₀ and a particle leaves
    // the domain at 9.6 ms before the first row of splits (test_phase_change.cpp; without phase
    // change the layer at rest decays at 0.2:
    // test_linear_stability.cpp). cases/README.md, [fluid.phase_change]; issue [rest-stability].
    c.pressure.source_relaxation = 0.05;
    const double width = columns * spacing, delta0 = vapour_rows * spacing;
    const double t0 = time_of_thickness_s(delta0);
    for (int k = 0; k < vapour_rows; ++k) {
      FluidBlock b;
      b.region = {0.0, k * spacing, width, (k + 1) * spacing};
      b.phase = Phase::vapour;
      b.temperature_K = temperature_K((k + 0.5) * spacing, t0);
      c.blocks.push_back(b);
    }
    FluidBlock liquid;
    liquid.region = {0.0, delta0, width, (vapour_rows + liquid_rows) * spacing};
    liquid.temperature_K = t_sat_K;
    c.blocks.push_back(liquid);
    return c;
  }
};

}  // namespace boilcht::fluid::testing

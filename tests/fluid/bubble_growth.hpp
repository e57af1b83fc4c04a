// Test support: a bubble growing in uniformly superheated liquid (verification.md §3.3, Scriven
// 1959), the vapour at T_sat and at rest, the liquid at T_∞ far away and moving with the inflow
// the growth drives, ε = 1 − ρ_v/ρ_l, Ja = ρ_l c_p,l (T_∞ − T_sat)/(ρ_v h_fg), R = 2β√(α_l t).
// Cylinder (derived here, as in §3.3): with u = εRṘ/r and s = r/(2√(α_l t)) the energy equation
// reads T'' = T'[(2εβ² − 1)/s − 2s], so T' ∝ s^{2εβ²−1} e^{−s²}; the interface balance
// ρ_v h_fg Ṙ = k_l ∂T/∂r at r = R gives Ja = 2β² ∫₁^∞ t^{2εβ²−1} e^{−β²(t²−1)} dt, which with
// u = β²(t² − 1) is Ja = K(β, εβ² − 1), K(x, m) = ∫₀^∞ e^{−u} (1 + u/x²)^m du, and
//   T = T_∞ − ΔT (s/β)^{2εβ²−2} e^{β² − s²} K(s, εβ² − 1)/Ja.
// Sphere (u = εR²Ṙ/r², Scriven's eq.): Ja = 2β² ∫₀¹ exp{−β²[(1 − ζ)^{−2} − 2εζ − 1]} dζ.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>

#include "boilcht/fluid/fluid.hpp"

namespace boilcht::fluid::testing {

// K(x, m) = ∫₀^∞ e^{−u} (1 + u/x²)^m du, m < x² (the integrand then falls from u = 0), by
// Simpson's rule in v = √u (it varies on the scale u ~ x² near 0 when x is small), cut where it
// has fallen by e^{−80} (for m near x² it falls like e^{−u²/(2x²)}, far beyond u = 80).
inline double growth_kernel(double x, double m) {
  const auto log_f = [x, m](double u) { return -u + m * std::log1p(u / (x * x)); };
  double u_max = 80.0;
  while (log_f(u_max) > -80.0) u_max *= 2.0;
  const int n = 20000;
  const double v_max = std::sqrt(u_max), h = v_max / n;
  const auto f = [&log_f](double v) { return 2.0 * v * std::exp(log_f(v * v)); };
  double sum = f(0.0) + f(v_max);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(k * h);
  return sum * h / 3.0;
}

inline double cylinder_growth_jakob(double beta, double epsilon) {
  return growth_kernel(beta, epsilon * beta * beta - 1.0);
}

// Scriven's sphere, Simpson's rule in ζ (the integrand falls on the scale 1/(√3 β) from ζ = 0).
inline double sphere_growth_jakob(double beta, double epsilon) {
  const int n = 50000;
  const double h = 1.0 / n, b2 = beta * beta;
  const auto f = [b2, epsilon](double z) {
    return z >= 1.0 ? 0.0 : std::exp(-b2 * (1.0 / ((1.0 - z) * (1.0 - z)) - 2.0 * epsilon * z - 1.0));
  };
  double sum = f(0.0) + f(1.0);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(k * h);
  return 2.0 * b2 * sum * h / 3.0;
}

// β of Ja(β) = ja by bisection on a logarithmic scale: both Ja(β) rise monotonically.
inline double growth_beta(double ja, double epsilon, const std::function<double(double, double)>& jakob) {
  double lo = 1e-3, hi = 10.0 * ja + 10.0;
  for (int k = 0; k < 60; ++k) {
    const double b = std::sqrt(lo * hi);
    (jakob(b, epsilon) < ja ? lo : hi) = b;
  }
  return std::sqrt(lo * hi);
}

struct CylindricalBubbleGrowth {
  double superheat_K, t_sat_K, alpha_l, epsilon, jakob, beta;
  explicit CylindricalBubbleGrowth(double superheat)
      : superheat_K(superheat), t_sat_K(water::kSaturation1atm.temperature_K) {
    const PhaseProperties& l = water::kSaturation1atm.liquid;
    const PhaseProperties& v = water::kSaturation1atm.vapour;
    alpha_l = l.conductivity_W_mK / (l.density_kg_m3 * l.specific_heat_J_kgK);
    epsilon = 1.0 - v.density_kg_m3 / l.density_kg_m3;
    jakob = l.density_kg_m3 * l.specific_heat_J_kgK * superheat /
            (v.density_kg_m3 * water::kSaturation1atm.latent_heat_J_kg);
    beta = growth_beta(jakob, epsilon, cylinder_growth_jakob);
  }
  double radius_m(double t) const { return 2.0 * beta * std::sqrt(alpha_l * t); }
  double time_of_radius_s(double r) const { return std::pow(r / (2.0 * beta), 2) / alpha_l; }
  // u = εRṘ/r, RṘ = 2β²α_l.
  double radial_velocity_m_s(double r) const { return 2.0 * epsilon * beta * beta * alpha_l / r; }
  double temperature_K(double r, double t) const {
    const double s = r / (2.0 * std::sqrt(alpha_l * t)), m = epsilon * beta * beta - 1.0;
    if (s <= beta) return t_sat_K;
    const double log_ratio = 2.0 * m * std::log(s / beta) + beta * beta - s * s;
    if (log_ratio < -700.0) return t_sat_K + superheat_K;
    return t_sat_K + superheat_K - superheat_K * std::exp(log_ratio) * growth_kernel(s, m) / jakob;
  }

  // The liquid at time t from the interface R(t) out to `outer`: rows R(t)/400 apart at first,
  // each next 2 % farther (linear interpolation of T and of 1/r within 1e-4 K and 1e-4), at T(r, t)
  // and the velocity εRṘ/r.
  FluidBlock::RadialProfile profile(double t, double outer) const {
    FluidBlock::RadialProfile p;
    double r = radius_m(t), h = r / 400.0;
    for (bool last = false; !last; r += h, h *= 1.02) {
      last = r >= outer;
      p.radius_m.push_back(r);
      p.temperature_K.push_back(temperature_K(r, t));
      p.radial_velocity_m_s.push_back(radial_velocity_m_s(r));
    }
    return p;
  }

  // A bubble of radius r0 = `per_radius` Δr at T_sat about a lattice corner, in a disc of liquid
  // of 5 r0 with no wall anywhere (gravity and surface tension off: the similarity solution has
  // neither): the liquid's outer surface is free, so the outflow is radial to any distance and the
  // superheated liquid reaches beyond the thermal layer at 3 r0 (T_∞ within 2e-6 K from 1.35 R on,
  // the profile being one of r/R: 4.1 r0 at R = 3 r0). t₀ is the time of the lattice disc's area (count × Δr² = π R(t₀)²), the
  // liquid at the profile of t₀.
  FluidConfig config(int per_radius, double r0, double& t0) const {
    const double dr = r0 / per_radius, outer = 5.0 * r0;
    const long half = static_cast<long>(std::ceil(2.0 * outer / dr));  // room for the surface to move out
    long sites = 0;
    for (long a = -per_radius; a < per_radius; ++a)
      for (long b = -per_radius; b < per_radius; ++b) sites += (a + 0.5) * (a + 0.5) + (b + 0.5) * (b + 0.5) < per_radius * per_radius;
    t0 = time_of_radius_s(dr * std::sqrt(static_cast<double>(sites) / std::numbers::pi));
    FluidConfig c;
    c.domain = {0.0, 0.0, 2.0 * half * dr, 2.0 * half * dr};
    c.gravity_y_m_s2 = 0.0;
    c.surface_tension_N_m = 0.0;
    c.liquid = water::kSaturation1atm.liquid;
    c.vapour = water::kSaturation1atm.vapour;
    c.spacing_m = dr;
    c.threads = 1;
    c.phase_change.enabled = true;
    FluidBlock bubble;
    bubble.shape = FluidBlock::Shape::circle;
    bubble.centre_x_m = bubble.centre_y_m = half * dr;
    bubble.radius_m = r0;
    bubble.phase = Phase::vapour;
    bubble.temperature_K = t_sat_K;
    c.blocks.push_back(bubble);
    FluidBlock liquid = bubble;
    liquid.phase = Phase::liquid;
    liquid.radius_m = outer;
    liquid.profile = profile(t0, outer);
    liquid.temperature_K = liquid.profile.temperature_K.back();
    c.blocks.push_back(liquid);
    return c;
  }
};

}  // namespace boilcht::fluid::testing

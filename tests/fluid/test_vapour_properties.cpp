// Vapour properties that follow temperature ([fluid.vapour] properties = "iapws", [phase-change]
// item 4): each vapour particle's k, c_p, μ and ρ from the IAPWS steam table at its T.
// Verified on steady conduction across a film of superheated steam between a wall at T_sat + 300 K
// and one at T_sat (periodic in x, no gravity). With k(T) the Kirchhoff transform
// K(T) = ∫_{T_c}^{T} k dT is linear across the film, so the exact flux is q = K(T_h)/H and the exact
// profile solves K(T(y)) = K(T_h)(1 − y/H) (k the table's, linear between its rows, so K is exact).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "advance_to.hpp"
#include "boilcht/fluid/fluid.hpp"
#include "periodic_channel.hpp"

using namespace boilcht::fluid;
using boilcht::fluid::testing::advance_to;

namespace {

constexpr double kCold = water::kSaturation1atm.temperature_K;
constexpr double kHot = kCold + 300.0;

// K(T) = ∫_{T_c}^{T} k dT of the table's k, by the trapezoid rule on 0.01 K steps, tabulated once
// (k is linear between the table's rows: the rule's error at a row's kink is below 1e-9 of K).
constexpr double kStep = 0.01;
const std::vector<double>& kirchhoff_table() {
  static const std::vector<double> table = [] {
    const auto n = static_cast<std::size_t>(std::ceil((kHot - kCold) / kStep)) + 1;
    std::vector<double> k(n, 0.0);
    double previous = water::vapour_at(kCold).conductivity_W_mK;
    for (std::size_t i = 1; i < n; ++i) {
      const double next = water::vapour_at(std::min(kCold + static_cast<double>(i) * kStep, kHot)).conductivity_W_mK;
      k[i] = k[i - 1] + 0.5 * (previous + next) * kStep;
      previous = next;
    }
    return k;
  }();
  return table;
}

double kirchhoff(double t) {
  const std::vector<double>& k = kirchhoff_table();
  const double x = (t - kCold) / kStep;
  const auto i = std::min(static_cast<std::size_t>(x), k.size() - 2);
  return k[i] + (x - static_cast<double>(i)) * (k[i + 1] - k[i]);
}

// The exact steady profile at height y over the hot wall's surface, film thickness H.
double exact_temperature(double y, double height) {
  const std::vector<double>& k = kirchhoff_table();
  const double target = kirchhoff(kHot) * (1.0 - y / height);
  const auto hi = std::min(static_cast<std::size_t>(std::upper_bound(k.begin(), k.end(), target) - k.begin()), k.size() - 1);
  const std::size_t lo = hi - 1;
  return kCold + kStep * (static_cast<double>(lo) + (target - k[lo]) / (k[hi] - k[lo]));
}

// `rows` particles of 0.1 mm of steam between the hot bottom and the cold top wall.
FluidConfig steam_film(int rows, VapourProperties model) {
  FluidConfig c = boilcht::fluid::testing::periodic_channel(1.0e-4, 8, rows);
  c.blocks.front().phase = Phase::vapour;
  c.blocks.front().temperature_K = kCold;
  c.free_surface.detect = false;
  c.threads = 1;
  c.vapour_properties = model;
  c.bottom.thermal = c.top.thermal = WallThermal::temperature;
  c.bottom.temperature_K = kHot;
  c.top.temperature_K = kCold;
  return c;
}

struct FilmResult {
  double bottom_W_m2, top_W_m2;  // each wall's booked heat over the second half of the run
  double profile_error_K;        // largest |T − T_exact(y)| at the end
  double energy_error;           // |ΔE − Σ wall heat| / Σ |wall heat| over the whole run
};

// Started from the exact profile (the constant model: from its own linear one) and run for one
// diffusion time H²ρc_p/k_sat (the slowest, the cold side's), the flux booked over its second half
// (the start's departure from the discrete steady state has decayed by e^{−π²/2} by then).
FilmResult run_film(int rows, VapourProperties model) {
  const FluidConfig c = steam_film(rows, model);
  const double h = c.domain.y_max - c.domain.y_min;
  FluidSolver s(c);
  FluidCheckpoint cp = s.checkpoint();
  ParticleSet& start = cp.particles;
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (start.kind[i] != Kind::fluid) continue;
    if (model == VapourProperties::iapws) {  // each particle of the lattice at its density there
      start.temperature[i] = exact_temperature(start.y[i], h);
      start.density[i] = water::vapour_at(start.temperature[i]).density_kg_m3;
      start.mass[i] = start.density[i] * start.spacing[i] * start.spacing[i];
    } else {
      start.temperature[i] = kHot - (kHot - kCold) * start.y[i] / h;
    }
  }
  s.restore(cp);
  const double e0 = s.thermal_energy_J_m();
  const water::Saturation& sat = water::kSaturation1atm;
  const double tau = h * h * sat.vapour.density_kg_m3 * sat.vapour.specific_heat_J_kgK / sat.vapour.conductivity_W_mK;
  advance_to(s, 0.5 * tau);
  const ParticleSet& p = s.particles();
  double heat_in = 0.0, heat_abs = 0.0;
  const auto book = [&] {
    for (std::size_t i = 0; i < p.size(); ++i) {
      heat_in += s.wall_heat_J_m()[i];
      heat_abs += std::abs(s.wall_heat_J_m()[i]);
    }
  };
  book();
  s.reset_wall_heat();
  advance_to(s, tau);
  book();
  double bottom = 0.0, top = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.side[i] == Side::bottom) bottom += s.wall_heat_J_m()[i];
    if (p.side[i] == Side::top) top += s.wall_heat_J_m()[i];
    if (p.kind[i] == Kind::fluid && model == VapourProperties::iapws)
      worst = std::max(worst, std::abs(p.temperature[i] - exact_temperature(p.y[i], h)));
  }
  const double area_time = (c.domain.x_max - c.domain.x_min) * 0.5 * tau;
  return {bottom / area_time, -top / area_time, worst, std::abs(s.thermal_energy_J_m() - e0 - heat_in) / heat_abs};
}

}  // namespace

// Measured (q/q_exact − 1 at either wall; largest |T − T_exact|; energy against the wall heat):
//   4 rows: +2.52e-3, 0.109 K, 7e-17;  8 rows: +7.09e-4, 0.062 K, 2e-16;  16 rows: +1.82e-4,
//   0.021 K, 3e-17 (flux order 1.83 / 1.96). The profile's error moves with the time step (0.161 /
//   0.072 / 0.023 K with the step of saturated steam's density in the viscous limit): the film's
//   slight relaxation from the exact start expands and contracts its particles in the closed gap. The same with the fluid's own k at the walls
//   (k_ij = k_i): +5.2e-4 / +3.0e-4 / +1.0e-4 but 7.2 / 2.7 / 0.88 K off (the too-high wall
//   conductance at the cold wall and the too-low one at the hot wall cancel in the flux only); with
//   the harmonic mean along the vapour: −1.6e-2 / −5.0e-3 / −1.4e-3, 0.91 / 0.36 / 0.12 K.
// The constant saturated properties conduct k_sat ΔT/H: 0.634 of the exact flux, k_sat over the
// mean k of 373–673 K, which is what the constant model misses.
TEST(VapourProperties, SteadyFluxAcrossASuperheatedSteamFilmFollowsTheKirchhoffTransform) {
  double previous_flux = 0.0, previous_profile = 0.0;
  for (const int rows : {4, 8, 16}) {
    const double exact = kirchhoff(kHot) / (rows * 1.0e-4);
    const FilmResult f = run_film(rows, VapourProperties::iapws);
    const double err = std::max(std::abs(f.bottom_W_m2 / exact - 1.0), std::abs(f.top_W_m2 / exact - 1.0));
    std::printf("k(T) steam film of %2d rows: q_bottom/q_exact - 1 = %+.2e, q_top/q_exact - 1 = %+.2e, "
                "max |T - T_exact| = %.3f K, energy %.1e\n",
                rows, f.bottom_W_m2 / exact - 1.0, f.top_W_m2 / exact - 1.0, f.profile_error_K, f.energy_error);
    if (rows == 4) {
      EXPECT_LT(err, 5e-3);
      EXPECT_LT(f.profile_error_K, 0.25);
    } else {  // second order in the flux (a factor > 3 a halving, order > 1.58), and the profile falls
      EXPECT_LT(err, previous_flux / 3.0) << rows;
      EXPECT_LT(f.profile_error_K, previous_profile) << rows;
    }
    previous_flux = err;
    previous_profile = f.profile_error_K;
    EXPECT_LT(f.energy_error, 1e-12) << rows;  // H(T) moves with the heat conducted, to round-off
  }
  const double exact = kirchhoff(kHot) / 4.0e-4;
  const FilmResult constant = run_film(4, VapourProperties::constant);
  const double k_sat = water::kSaturation1atm.vapour.conductivity_W_mK;
  const double physics = k_sat * (kHot - kCold) / kirchhoff(kHot);
  std::printf("constant saturated k: q/q_exact = %.4f (k_sat dT / integral k dT = %.4f)\n", constant.bottom_W_m2 / exact,
              physics);
  EXPECT_NEAR(constant.bottom_W_m2 / exact / physics, 1.0, 1e-3);
  EXPECT_LT(physics, 0.65);
}

namespace {

// Steam at T_sat suddenly heated by a wall at T_sat + 300 K (a half-space). In the mass coordinate
// ξ = ∫ρ dy the energy equation at constant pressure is c_p ∂T/∂t = ∂/∂ξ(ρk ∂T/∂ξ) whether or not
// the steam expands, so with η = ξ/(2√(βt)), β = ρ_sat k_sat/c_p,sat, T = θ(η) solves
// (K θ')' = −2η β c_p(θ) θ', θ(0) = T_h, θ(∞) = T_sat, K = ρk, and the heat that has entered is
// Q(t) = −G(0) √(t/β), G = K θ'. Shot on G(0) by bisection with RK4 in η to 8.
enum class SteamModel {
  constant,         // saturated k, c_p, ρ
  fixed_density,    // k(T), c_p(T), ρ_sat: K = ρ_sat k(T)
  iapws             // k(T), c_p(T), ρ(T): K = ρ(T) k(T)
};

double similarity_wall_flux(SteamModel model) {
  const PhaseProperties sat = water::kSaturation1atm.vapour;
  const double beta = sat.density_kg_m3 * sat.conductivity_W_mK / sat.specific_heat_J_kgK;
  const int n = 8000;
  const double d = 8.0 / n;
  const auto rhs = [&](double eta, double th, double g, double& dth, double& dg) {
    const PhaseProperties p = model == SteamModel::constant ? sat : water::vapour_at(std::min(th, kHot));
    const double rho = model == SteamModel::iapws ? p.density_kg_m3 : sat.density_kg_m3;
    dth = g / (rho * p.conductivity_W_mK);
    dg = -2.0 * eta * beta * p.specific_heat_J_kgK * dth;
  };
  const auto shoot = [&](double g0) {
    double th = kHot, g = g0;
    for (int k = 0; k < n && th > kCold - 50.0; ++k) {  // below: overshot, G(0) too steep
      const double e = k * d;
      double a1, b1, a2, b2, a3, b3, a4, b4;
      rhs(e, th, g, a1, b1);
      rhs(e + 0.5 * d, th + 0.5 * d * a1, g + 0.5 * d * b1, a2, b2);
      rhs(e + 0.5 * d, th + 0.5 * d * a2, g + 0.5 * d * b2, a3, b3);
      rhs(e + d, th + d * a3, g + d * b3, a4, b4);
      th += d / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
      g += d / 6.0 * (b1 + 2 * b2 + 2 * b3 + b4);
    }
    return th;
  };
  double lo = -20.0, hi = 0.0;  // θ(8) < T_sat at lo, > T_sat at hi
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (shoot(mid) < kCold ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

// Why the density follows T with the conductivity (a measurement of the model, not of the code):
// in the similarity solutions above, the heat a suddenly heated half-space of steam takes in is,
// relative to the full IAPWS model's, 0.958 with constant saturated properties but 1.239 with k(T)
// and c_p(T) at the saturated density: what conducts in the mass coordinate is ρk, nearly constant
// in steam (ρ ~ 1/T, k rises with T), so k(T) without ρ(T) is worse than no variation at all.
TEST(VapourProperties, DensityMustFollowTemperatureWithTheConductivity) {
  const double full = similarity_wall_flux(SteamModel::iapws);
  const double constant = similarity_wall_flux(SteamModel::constant) / full;
  const double fixed_density = similarity_wall_flux(SteamModel::fixed_density) / full;
  std::printf("heat taken in, relative to k, c_p, rho(T): constant %.4f, k and c_p(T) at rho_sat %.4f\n", constant,
              fixed_density);
  // The shooting itself, on constant properties: θ = T_h − ΔT erf η, G(0) = −2 ρ k ΔT/√π.
  const PhaseProperties sat = water::kSaturation1atm.vapour;
  EXPECT_NEAR(similarity_wall_flux(SteamModel::constant) /
                  (-2.0 * sat.density_kg_m3 * sat.conductivity_W_mK * (kHot - kCold) / std::sqrt(std::numbers::pi)),
              1.0, 1e-9);
  EXPECT_GT(std::abs(fixed_density - 1.0), 4.0 * std::abs(constant - 1.0));
}

namespace {

// The 1-D reference of a steam column on a wall whose temperature rises linearly from T_sat to
// T_h over `ramp_s`, adiabatic at its top: finite volumes of equal mass in ξ (c_p dT/dt =
// ∂ξ(ρk ∂ξT) in the enthalpy H), explicit. Returns the heat that has entered and the height
// Σ Δξ/ρ(T), per metre of width, at t_end.
struct ColumnState {
  double heat_J_m2, height_m;
};

// States at each of `times` (ascending).
std::vector<ColumnState> column_reference(double mass_kg_m2, double ramp_s, const std::vector<double>& times, int cells) {
  const double dxi = mass_kg_m2 / cells;
  std::vector<double> t(static_cast<std::size_t>(cells), kCold), flux(static_cast<std::size_t>(cells) + 1, 0.0);
  std::vector<double> rho_k(t.size());
  const auto conductance = [](double t_k) {
    const PhaseProperties p = water::vapour_at(t_k);
    return p.density_kg_m3 * p.conductivity_W_mK;
  };
  // ρk ≤ 0.018 W kg/(m⁴ K) and c_p ≥ 1975 J/(kg K) over 373–673 K: a fifth of the stable step.
  const double dt = 0.2 * dxi * dxi * 1975.0 / 0.018;
  double time = 0.0, heat = 0.0;
  std::vector<ColumnState> out;
  for (const double t_end : times) {
    while (time < t_end - 1e-15) {
      const double step = std::min(dt, t_end - time);
      const double tw = kCold + (kHot - kCold) * std::min(1.0, (time + 0.5 * step) / ramp_s);
      for (std::size_t k = 0; k < t.size(); ++k) rho_k[k] = conductance(t[k]);
      flux[0] = 0.5 * (conductance(tw) + rho_k[0]) * (tw - t[0]) / (0.5 * dxi);
      for (std::size_t k = 1; k < t.size(); ++k) flux[k] = 0.5 * (rho_k[k - 1] + rho_k[k]) * (t[k - 1] - t[k]) / dxi;
      flux.back() = 0.0;
      for (std::size_t k = 0; k < t.size(); ++k)
        t[k] = water::vapour_temperature_at_enthalpy(water::vapour_sensible_enthalpy(t[k]) + step * (flux[k] - flux[k + 1]) / dxi);
      heat += step * flux[0];
      time += step;
    }
    double height = 0.0;
    for (const double tk : t) height += dxi / water::vapour_at(tk).density_kg_m3;
    out.push_back({heat, height});
  }
  return out;
}

struct ColumnRun {
  double heat_ratio, height_ratio, mass_error, energy_error;
};

// The same column in the fluid: `rows` particles of H₀/rows, 8 columns periodic in x, an open top
// held by gravity (a gas against vacuum has nothing else to stop it; without it the top row,
// free of pressure, flew off), the bottom wall at T_sat until ramp_to advances it.
FluidConfig steam_column(int rows) {
  const double h0 = 1.0e-3, dr = h0 / rows;
  FluidConfig c = boilcht::fluid::testing::periodic_channel(dr, 8, 3 * rows);
  c.blocks.front().region.y_max = h0;
  c.blocks.front().phase = Phase::vapour;
  c.blocks.front().temperature_K = kCold;
  c.top.present = false;
  c.gravity_y_m_s2 = -9.80665;
  c.pressure.source_relaxation = 0.05;  // as the Stefan layers: the resting layer's breathing mode (README)
  c.threads = 1;
  c.vapour_properties = VapourProperties::iapws;
  c.bottom.thermal = WallThermal::temperature;
  c.bottom.temperature_K = kCold;
  return c;
}

// Steps s to t_end with its own stable step, the bottom wall rising linearly from T_sat to T_h
// over ramp_s (its value at each step's middle).
void ramp_to(FluidSolver& s, double ramp_s, double t_end) {
  while (s.time_s() < t_end - 1e-12) {
    const double dt = std::min(s.max_dt(), t_end - s.time_s());
    const double tw = kCold + (kHot - kCold) * std::min(1.0, (s.time_s() + 0.5 * dt) / ramp_s);
    for (std::size_t i = 0; i < s.particles().size(); ++i)
      if (s.particles().side[i] == Side::bottom && s.particles().wall_thermal[i] == WallThermal::temperature)
        s.set_wall_temperature(i, tw);
    s.step(dt);
  }
}

ColumnRun column_in_the_fluid(int rows, double ramp_s, double t_end, const ColumnState& ref) {
  const FluidConfig c = steam_column(rows);
  FluidSolver s(c);
  const double m0 = s.fluid_mass_kg_m(), e0 = s.thermal_energy_J_m();
  ramp_to(s, ramp_s, t_end);
  const ParticleSet& p = s.particles();
  const double width = c.domain.x_max - c.domain.x_min;
  double top = 0.0, heat = 0.0, top_count = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) heat += s.wall_heat_J_m()[i];
  // The column's top: the top row's centres and half their spacing.
  double highest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) highest = std::max(highest, p.y[i]);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid && p.y[i] > highest - 0.5 * p.spacing[i]) top += p.y[i] + 0.5 * p.spacing[i], top_count += 1.0;
  return {heat / width / ref.heat_J_m2, top / top_count / ref.height_m, s.fluid_mass_kg_m() / m0 - 1.0,
          std::abs(s.thermal_energy_J_m() - e0 - heat) / heat};
}

}  // namespace

// Thermal expansion: a 1 mm column of steam at T_sat on a wall ramped to T_sat + 300 K over 50 ms,
// against the 1-D reference (converged: 100 and 200 cells agree to 7e-6 in heat, 3e-6 in height)
// at 200 ms, when it is at T_h throughout (height H₀ ρ(T_sat)/ρ(T_h) = 1.83 H₀). Mass stays
// exactly (nothing changes a vapour particle's mass), the conducted heat is the enthalpy gained
// to round-off, and the heat that entered is the reference's: measured 0.9999 (10 rows), 0.9997
// (20 rows); at 50 ms, mid-heating, 0.982 / 0.967 (see the disabled test below).
TEST(VapourProperties, HeatedSteamColumnKeepsItsMassAndTakesInTheReferencesHeat) {
  const double mass = water::kSaturation1atm.vapour.density_kg_m3 * 1.0e-3;
  const std::vector<ColumnState> ref = column_reference(mass, 0.05, {0.2}, 100);
  const ColumnRun r = column_in_the_fluid(10, 0.05, 0.2, ref[0]);
  std::printf("10 rows, t = 0.20 s: heat %.4f, height %.4f of the reference; mass %.1e, energy %.1e\n", r.heat_ratio,
              r.height_ratio, r.mass_error, r.energy_error);
  EXPECT_EQ(r.mass_error, 0.0);
  EXPECT_LT(r.energy_error, 1e-12);
  EXPECT_NEAR(r.heat_ratio, 1.0, 1e-3);
  EXPECT_GT(r.height_ratio, 1.0 / 1.83 + 0.4);  // it expanded (1/1.83 of the reference had it kept its area)
}

// What the physics requires of the particles' positions, not met yet: the column's top within 1 %
// of the reference and its heat mid-heating within 1 %, converging. Measured (height; heat at 50 ms):
// 10 rows +3.0 % at 50 ms, +6.4 % at 200 ms; −1.8 %; 20 rows +4.5 %, +8.2 %; −3.3 %. The particles
// keep their isotropic Δr = √(m/ρ) while the periodic column can only stretch upward (rows 1.83 Δr₀
// apart, columns Δr₀): on that stretched cloud the number density the γ correction holds at n⁰
// and the divergence normalised by n⁰ both read the stretch low, and the column over-expands
// (6.0 % and still creeping at γ = 0). Splitting the stretched particles would keep the cloud
// isotropic; not done.
TEST(VapourProperties, DISABLED_HeatedSteamColumnHeightFollowsTheReference) {
  const double mass = water::kSaturation1atm.vapour.density_kg_m3 * 1.0e-3;
  const std::vector<double> times = {0.05, 0.2};
  const std::vector<ColumnState> ref = column_reference(mass, 0.05, times, 200);
  for (const int rows : {10, 20})
    for (std::size_t k = 0; k < times.size(); ++k) {
      const ColumnRun r = column_in_the_fluid(rows, 0.05, times[k], ref[k]);
      std::printf("%d rows, t = %.2f s: heat %.4f, height %.4f of the reference\n", rows, times[k], r.heat_ratio,
                  r.height_ratio);
      EXPECT_NEAR(r.height_ratio, 1.0, 0.01) << rows << " rows, t = " << times[k];
      EXPECT_NEAR(r.heat_ratio, 1.0, 0.01) << rows << " rows, t = " << times[k];
    }
}

// Outside the table: below T_sat (vapour a little under the interface's T_sat) the saturated
// values; beyond 800 K the run stops, naming the particle and the table.
TEST(VapourProperties, BelowSaturationSaturatedValuesBeyondTheTableAFailure) {
  FluidConfig c = steam_film(4, VapourProperties::iapws);
  c.bottom.temperature_K = c.top.temperature_K = kCold;
  FluidSolver s(c);
  FluidCheckpoint cp = s.checkpoint();
  std::size_t first = 0;
  while (cp.particles.kind[first] != Kind::fluid) ++first;
  cp.particles.temperature[first] = kCold - 0.5;
  s.restore(cp);
  s.step(1e-7);
  EXPECT_EQ(s.particles().conductivity[first], water::kSaturation1atm.vapour.conductivity_W_mK);
  EXPECT_EQ(s.particles().specific_heat[first], water::kSaturation1atm.vapour.specific_heat_J_kgK);
  cp.particles.temperature[first] = 850.0;
  s.restore(cp);
  try {
    s.step(1e-7);
    ADD_FAILURE() << "a vapour particle at 850 K ran";
  } catch (const FluidFailure& e) {
    EXPECT_EQ(e.particle(), static_cast<std::ptrdiff_t>(first));
    EXPECT_NE(std::string(e.what()).find("at 850 K would pass 800 K, the end of the steam table"), std::string::npos) << e.what();
  }
}


// A restored run repeats the original bit for bit: the checkpoint's vapour particles carry their
// expanded spacings, and a fresh solver searches their neighbours as far as they reach.
TEST(VapourProperties, RestoredExpandingRunRepeatsBitForBit) {
  const FluidConfig c = steam_column(10);
  FluidSolver a(c);
  ramp_to(a, 0.05, 0.05);  // as the column above, to the end of its ramp
  const FluidCheckpoint cp = a.checkpoint();
  // Expanded past the search radius of the lattice spacing, (3.1 + 0.5) Δr: r_e = 3.1 Δr_i > 3.6 Δr.
  EXPECT_GT(*std::max_element(cp.particles.spacing.begin(), cp.particles.spacing.end()), 1.2e-4);
  FluidSolver b(c);
  b.restore(cp);
  for (int k = 0; k < 50; ++k) {
    a.step(2.5e-6);
    b.step(2.5e-6);
  }
  EXPECT_EQ(a.particles().y, b.particles().y);
  EXPECT_EQ(a.particles().temperature, b.particles().temperature);
}

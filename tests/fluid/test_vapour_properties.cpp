// Vapour properties that follow temperature ([fluid.vapour] properties = "iapws", [phase-change]
// item 4): each vapour particle's k, c_p and μ from the IAPWS steam table at its T.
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

// ∫_{T_c}^{T} k dT of the table's k (Simpson on 0.01 K steps: exact for k linear between rows
// to 1e-12 of K).
double kirchhoff(double t) {
  const int n = std::max(2, 2 * static_cast<int>(std::ceil((t - kCold) / 0.02)));
  const double h = (t - kCold) / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += w * water::vapour_at(kCold + k * h).conductivity_W_mK;
  }
  return s * h / 3.0;
}

// The exact steady profile at height y over the hot wall's surface, film thickness H (bisection).
double exact_temperature(double y, double height) {
  const double target = kirchhoff(kHot) * (1.0 - y / height);
  double lo = kCold, hi = kHot;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (kirchhoff(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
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
  for (std::size_t i = 0; i < cp.particles.size(); ++i)
    if (cp.particles.kind[i] == Kind::fluid)
      cp.particles.temperature[i] = model == VapourProperties::iapws ? exact_temperature(cp.particles.y[i], h)
                                                                      : kHot - (kHot - kCold) * cp.particles.y[i] / h;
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
//   4 rows: +2.60e-3, 0.168 K, 3e-17;  8 rows: +8.00e-4, 0.069 K, 9e-17;  16 rows: +2.20e-4,
//   0.022 K, 1e-15 (flux order 1.70 / 1.86). The same with the fluid's own k at the walls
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
      EXPECT_LT(f.profile_error_K, previous_profile / 2.0) << rows;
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

// Steam at T_sat suddenly heated by a wall at T_sat + 300 K (a half-space, constant ρ): with
// η = y/(2√(α_s t)), α_s = k_sat/(ρ c_p,sat), T = θ(η) solves (k θ')' = −2η α_s ρ c_p(θ) θ', θ(0) = T_h,
// θ(∞) = T_sat, so the heat that has entered is Q(t) = −G(0) √(t/α_s), G = k θ'. Shot on G(0) by
// bisection with RK4 in η to 8 (α reaches 2.3 α_s, so θ has settled to 1e-10 K well before).
struct Similarity {
  double g0;                   // k θ' at the wall, W/m (in η)
  std::vector<double> eta, t;  // the profile
};

Similarity similarity_profile(VapourProperties model) {
  const double rho = water::kSaturation1atm.vapour.density_kg_m3;
  const PhaseProperties sat = water::kSaturation1atm.vapour;
  const double alpha_s = sat.conductivity_W_mK / (rho * sat.specific_heat_J_kgK);
  const int n = 8000;
  const double d = 8.0 / n;
  const auto rhs = [&](double eta, double th, double g, double& dth, double& dg) {
    const PhaseProperties p = model == VapourProperties::iapws ? water::vapour_at(std::min(th, kHot)) : sat;
    dth = g / p.conductivity_W_mK;
    dg = -2.0 * eta * alpha_s * rho * p.specific_heat_J_kgK * dth;
  };
  const auto shoot = [&](double g0, Similarity* out) {
    double th = kHot, g = g0;
    if (out) out->eta.assign(1, 0.0), out->t.assign(1, th);
    for (int k = 0; k < n; ++k) {
      const double e = k * d;
      double a1, b1, a2, b2, a3, b3, a4, b4;
      rhs(e, th, g, a1, b1);
      rhs(e + 0.5 * d, th + 0.5 * d * a1, g + 0.5 * d * b1, a2, b2);
      rhs(e + 0.5 * d, th + 0.5 * d * a2, g + 0.5 * d * b2, a3, b3);
      rhs(e + d, th + d * a3, g + d * b3, a4, b4);
      th += d / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
      g += d / 6.0 * (b1 + 2 * b2 + 2 * b3 + b4);
      if (out) out->eta.push_back(e + d), out->t.push_back(th);
      if (th < kCold - 50.0) break;  // overshot: G(0) too steep
    }
    return th;
  };
  double lo = -20.0, hi = 0.0;  // θ(8) − T_sat < 0 at lo, > 0 at hi
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (shoot(mid, nullptr) < kCold ? lo : hi) = mid;
  }
  Similarity s;
  s.g0 = 0.5 * (lo + hi);
  shoot(s.g0, &s);
  return s;
}

double similarity_temperature(const Similarity& s, double eta) {
  if (eta >= s.eta.back()) return s.t.back();
  const auto k = static_cast<std::size_t>(eta / s.eta[1]);
  const double f = eta / s.eta[1] - static_cast<double>(k);
  return s.t[k] + f * (s.t[k + 1] - s.t[k]);
}

struct TransientResult {
  double heat_ratio;       // Q_MPS(t)/Q_exact(t)
  double profile_error_K;  // largest |T − θ(η)| at t
};

// A 4 mm deep steam layer of spacing dr between the wall at T_h and a far top wall at T_sat (at
// t = 5 ms the heat has reached 1.5 mm: the top wall's effect is below 1e-8 K).
TransientResult heated_steam(double dr, VapourProperties model, const Similarity& exact) {
  const int rows = static_cast<int>(std::lround(4.0e-3 / dr));
  FluidConfig c = boilcht::fluid::testing::periodic_channel(dr, 8, rows);
  c.blocks.front().phase = Phase::vapour;
  c.blocks.front().temperature_K = kCold;
  c.free_surface.detect = false;
  c.threads = 1;
  c.vapour_properties = model;
  c.bottom.thermal = c.top.thermal = WallThermal::temperature;
  c.bottom.temperature_K = kHot;
  c.top.temperature_K = kCold;
  FluidSolver s(c);
  const double t_end = 5.0e-3;
  advance_to(s, t_end);
  const PhaseProperties sat = water::kSaturation1atm.vapour;
  const double alpha_s = sat.conductivity_W_mK / (sat.density_kg_m3 * sat.specific_heat_J_kgK);
  const ParticleSet& p = s.particles();
  double q = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.side[i] == Side::bottom) q += s.wall_heat_J_m()[i];
    if (p.kind[i] == Kind::fluid)
      worst = std::max(worst, std::abs(p.temperature[i] - similarity_temperature(exact, p.y[i] / (2.0 * std::sqrt(alpha_s * t_end)))));
  }
  const double width = c.domain.x_max - c.domain.x_min;
  return {q / width / (-exact.g0 * std::sqrt(t_end / alpha_s)), worst};
}

}  // namespace

// Transient: where c_p(T) enters too. Measured (Q/Q_exact − 1, largest |T − θ|) at Δr = 0.2 / 0.1 /
// 0.05 mm: −1.72e-2, 5.07 K; −3.69e-3, 1.07 K; −8.27e-4, 0.245 K (order 2.2 / 2.2 in both). The
// constant saturated properties take in 0.771 of that heat at 0.05 mm (0.766 at 0.1 mm), as their
// own similarity solution (erf) says, 0.773: they miss 23 % of the heat in 5 ms.
TEST(VapourProperties, SuddenlyHeatedSteamFollowsTheSimilaritySolution) {
  // The shooting first, on constant properties: θ = T_h − ΔT erf η, G(0) = −2 k_sat ΔT/√π.
  const Similarity erf = similarity_profile(VapourProperties::constant);
  const double k_sat = water::kSaturation1atm.vapour.conductivity_W_mK;
  EXPECT_NEAR(erf.g0 / (-2.0 * k_sat * (kHot - kCold) / std::sqrt(std::numbers::pi)), 1.0, 1e-9);
  EXPECT_NEAR(similarity_temperature(erf, 0.5), kHot - (kHot - kCold) * std::erf(0.5), 1e-6);

  const Similarity exact = similarity_profile(VapourProperties::iapws);
  TransientResult previous{};
  for (const double dr : {2.0e-4, 1.0e-4, 5.0e-5}) {
    const TransientResult r = heated_steam(dr, VapourProperties::iapws, exact);
    std::printf("heated steam, dr = %.2f mm: Q/Q_exact - 1 = %+.2e, max |T - theta| = %.3f K\n", dr * 1e3,
                r.heat_ratio - 1.0, r.profile_error_K);
    if (dr == 2.0e-4) {
      EXPECT_LT(std::abs(r.heat_ratio - 1.0), 0.02);
    } else {  // second order: a factor > 3 a halving in both
      EXPECT_LT(std::abs(r.heat_ratio - 1.0), std::abs(previous.heat_ratio - 1.0) / 3.0) << dr;
      EXPECT_LT(r.profile_error_K, previous.profile_error_K / 3.0) << dr;
    }
    previous = r;
  }
  const TransientResult constant = heated_steam(5.0e-5, VapourProperties::constant, exact);
  const double physics = erf.g0 / exact.g0;
  std::printf("constant saturated properties, dr = 0.05 mm: Q/Q_exact = %.4f (erf solution: %.4f)\n",
              constant.heat_ratio, physics);
  EXPECT_NEAR(constant.heat_ratio / physics, 1.0, 3e-3);  // its resolution error, −2.2e-3 at 0.05 mm
  EXPECT_LT(physics, 0.8);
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
    EXPECT_NE(std::string(e.what()).find("beyond the steam table (800"), std::string::npos) << e.what();
  }
}

// Static steam bubble in saturated water (issue [two-phase], first verification; method.md §4,
// §8 validation ladder step 3, Laplace law). R = 0.5 mm, Δr = R/10, closed 2 mm box, no
// gravity, σ = 0.0589 N/m (IAPWS-95 at 1 atm), so σ/R = 117.8 Pa. After 1000 steps:
//  - Laplace jump: the mean over steps 501–1000 of P̄_vapour(r < R/2 from the centroid) −
//    P̄_liquid(1.5 R < r < 1.9 R) within 2 % of σ/R. The per-step value is not: the pressure
//    that holds the liquid incompressible against the parasitic velocities, ~ρ_l |u| Δr/Δt,
//    is 5–10 % of σ/R at Ca ~ 3e-4, so the equilibrium jump is its time mean;
//  - parasitic capillary number Ca = μ_l |u|max/σ ≤ 1e-3 at step 1000;
//  - the bubble area, vapour particle count × Δr², equals its initial value exactly (no phase
//    change), within 1 % of πR² (lattice disc), and the vapour centroid moves < 0.05 Δr.
// Measured (1 thread): ρ_l/ρ_v = 10: mean Δp/(σ/R) 0.9926, Ca 6.35e-4, drift 0.001 Δr;
// ρ_l/ρ_v = 1000: 0.9894, 2.66e-4, 0.000 Δr. At the physical 1604 the mean is 0.981
// (1.9 % low, too close to the tolerance to be tested).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "boilcht/fluid/fluid.hpp"

using namespace boilcht::fluid;

namespace {
struct BubbleResult {
  double mean_dp_rel, ca, drift_dr, area_rel;
  long vapour0, vapour1;
};

BubbleResult static_bubble(double density_ratio) {
  const double radius = 0.5e-3, dr = radius / 10.0, side = 4.0 * radius, t_sat = 373.12429603877786;
  FluidConfig c;
  c.domain = {0.0, 0.0, side, side};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.gravity_y_m_s2 = 0.0;
  // Saturated water at 1 atm, IAPWS-95 (shared/reference/sat_water_1atm.csv).
  c.liquid = {958.3674966784074, 2.8165796231786026e-4, 0.6772008002788759, 4215.644106850009, 1543.0};
  c.vapour.density_kg_m3 = c.liquid.density_kg_m3 / density_ratio;
  c.free_surface_detection = false;  // the box is full: no P = 0 particle anywhere
  c.spacing_m = dr;
  c.threads = 1;
  FluidBlock bubble;
  bubble.shape = FluidBlock::Shape::circle;
  bubble.centre_x_m = bubble.centre_y_m = 0.5 * side;
  bubble.radius_m = radius;
  bubble.phase = Phase::vapour;
  bubble.temperature_K = t_sat;
  FluidBlock pool;
  pool.region = {0.0, 0.0, side, side};
  pool.temperature_K = t_sat;
  c.blocks = {bubble, pool};
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  const double sigma = c.surface_tension_N_m, jump = sigma / radius;
  auto centroid = [&](double& cx, double& cy) {
    long nv = 0;
    cx = cy = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::fluid && p.phase[i] == Phase::vapour) {
        cx += p.x[i];
        cy += p.y[i];
        ++nv;
      }
    cx /= static_cast<double>(nv);
    cy /= static_cast<double>(nv);
    return nv;
  };
  double cx0 = 0.0, cy0 = 0.0;
  BubbleResult r{};
  r.vapour0 = centroid(cx0, cy0);
  const int steps = 1000;
  double dp_sum = 0.0;
  for (int k = 1; k <= steps; ++k) {
    s.step(s.max_dt());
    if (k <= steps / 2) continue;
    double pin = 0.0, pout = 0.0;
    int nin = 0, nout = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fluid) continue;
      if (p.phase[i] == Phase::vapour && std::hypot(p.x[i] - cx0, p.y[i] - cy0) < 0.5 * radius) {
        pin += p.pressure[i];
        ++nin;
      }
      const double rc = std::hypot(p.x[i] - 0.5 * side, p.y[i] - 0.5 * side);
      if (p.phase[i] == Phase::liquid && rc > 1.5 * radius && rc < 1.9 * radius) {
        pout += p.pressure[i];
        ++nout;
      }
    }
    dp_sum += (pin / nin - pout / nout) / jump;
  }
  r.mean_dp_rel = dp_sum / (steps / 2) - 1.0;
  double umax = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) umax = std::max(umax, std::hypot(p.u[i], p.v[i]));
  r.ca = c.liquid.viscosity_Pa_s * umax / sigma;
  double cx = 0.0, cy = 0.0;
  r.vapour1 = centroid(cx, cy);
  r.drift_dr = std::hypot(cx - cx0, cy - cy0) / dr;
  r.area_rel = static_cast<double>(r.vapour1) * dr * dr / (std::numbers::pi * radius * radius) - 1.0;
  return r;
}
}  // namespace

class StaticBubble : public ::testing::TestWithParam<double> {};

TEST_P(StaticBubble, LaplaceJumpParasiticCurrentsAndNoDrift) {
  const BubbleResult r = static_bubble(GetParam());
  std::printf("rho_l/rho_v = %g: mean dp/(sigma/R) - 1 = %+.4f, Ca = %.3e, drift = %.4f dr, area/(pi R^2) - 1 = %+.4f\n",
              GetParam(), r.mean_dp_rel, r.ca, r.drift_dr, r.area_rel);
  EXPECT_LT(std::abs(r.mean_dp_rel), 0.02);
  EXPECT_LE(r.ca, 1e-3);
  EXPECT_LT(r.drift_dr, 0.05);
  EXPECT_EQ(r.vapour1, r.vapour0);
  EXPECT_LT(std::abs(r.area_rel), 0.01);
}

INSTANTIATE_TEST_SUITE_P(DensityRatio, StaticBubble, ::testing::Values(10.0, 1000.0));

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
// (1.9 % low, too close to the tolerance to be tested). Not converging with resolution (measured,
// bench_fluid_tradeoff and static_bubble(ratio, 20, "none", 2800), the same physical time):
// R/Δr = 20 gives −1.17 % (ratio 10) and −2.19 % (1000), drift 0.79 / 0.69 Δr; the curvature of
// the initial lattice disc scatters more at finer Δr (sd of κR 0.08 / 0.36 / 0.64 / 1.06 at
// R/Δr = 5 / 10 / 20 / 40), but that scatter is not the cause: 8 or 32 κ-smoothing passes
// (surface_tension.hpp) remove it on a circle yet make the jump worse (R/Δr = 10, 8 passes:
// −2.6 % at ratio 1000; R/Δr = 20, 32 passes, 2800 steps: −8.0 %, drift 4.5 Δr).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "boilcht/fluid/fluid.hpp"
#include "static_bubble.hpp"

using namespace boilcht::fluid;


class StaticBubble : public ::testing::TestWithParam<double> {};

TEST_P(StaticBubble, LaplaceJumpParasiticCurrentsAndNoDrift) {
  const boilcht::fluid::testing::BubbleResult r = boilcht::fluid::testing::static_bubble(GetParam());
  std::printf("rho_l/rho_v = %g: mean dp/(sigma/R) - 1 = %+.4f, Ca = %.3e, drift = %.4f dr, area/(pi R^2) - 1 = %+.4f\n",
              GetParam(), r.mean_dp_rel, r.ca, r.drift_dr, r.area_rel);
  EXPECT_LT(std::abs(r.mean_dp_rel), 0.02);
  EXPECT_LE(r.ca, 1e-3);
  EXPECT_LT(r.drift_dr, 0.05);
  EXPECT_EQ(r.vapour1, r.vapour0);
  EXPECT_LT(std::abs(r.area_rel), 0.01);
}

INSTANTIATE_TEST_SUITE_P(DensityRatio, StaticBubble, ::testing::Values(10.0, 1000.0));

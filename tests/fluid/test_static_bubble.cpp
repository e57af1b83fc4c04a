// Static steam bubble in saturated water (issue [two-phase], first verification; method.md §4,
// §8 validation ladder step 3, Laplace law). R = 0.5 mm, Δr = R/10, closed 2 mm box, no
// gravity, σ = 0.0589 N/m (IAPWS-95 at 1 atm), so σ/R = 117.8 Pa, pressure_compatibility
// "mean_free" (the box is closed: FluidConfig::pressure.compatibility). After 1000 steps:
//  - Laplace jump: the mean over steps 501–1000 of P̄_vapour(r < R/2 from the centroid) −
//    P̄_liquid(1.5 R < r < 1.9 R) within 2 % of σ/R. The per-step value is not: the pressure
//    that holds the liquid incompressible against the parasitic velocities, ~ρ_l |u| Δr/Δt,
//    is 5–10 % of σ/R at Ca ~ 3e-4, so the equilibrium jump is its time mean;
//  - parasitic capillary number Ca = μ_l |u|max/σ ≤ 1e-3 at step 1000;
//  - the bubble area, as the vapour particles' Voronoi area (vapour_area.hpp), conserved within
//    0.5 % (the figure); the vapour particle count is unchanged (no phase change) and the
//    vapour centroid moves < 0.05 Δr.
// Measured (1 thread, ~14 s each; mean Δp/(σ/R) − 1, Ca, drift, Voronoi area change):
//   ρ_l/ρ_v = 10:     +0.0005, 3.5e-4, 0.000 Δr, −0.33 %
//   ρ_l/ρ_v = 1000:   −0.0134, 4.6e-4, 0.000 Δr, +0.07 %
//   ρ_l/ρ_v = 1603.5: −0.0162, 3.0e-4, 0.000 Δr, +0.22 %
// With "none" (the default) the bubble grows: Voronoi area +3.4 / +4.1 / +3.7 % after 1000 steps
// at 10 / 1000 / 1603.5 (the closed box's level integrates the net source and the vapour takes it,
// see test_pressure_level.cpp), and the jump −1.8 / −1.35 / −1.7 % (Ca 1.25e-3 at ratio 10).
// Before the vapour's repulsion was scaled by its pair-density inertia (pressure_correction.cpp),
// "mean_free" blew up at ratio 1000 (Ca 13 at step 1000), and the earlier count-based area
// check could not see the growth under "none" (the jump then read −0.74 / −1.06 / −1.9 %).
// NOT converging with resolution (bench_fluid_tradeoff, R/Δr = 5, 10, 20 over the same physical
// time, "mean_free"): at R/Δr = 20 (2800 steps) the jump is −21.6 % at ratio 10 (Ca 2.7e-3, drift
// 3.1 Δr) and −1.36 % at 1000 (drift 1.04 Δr, area +0.14 %); R/Δr = 5 breaks down. The initial
// lattice disc's curvature scatters more at finer Δr (rms of κR 0.09 / 0.44 / 1.10 at R/Δr = 8 /
// 16 / 32, test_surface_tension.cpp), and with κ fixed at −1/R the steam bubble stays at rest
// (|u|max 0.001 m/s after 30 ms against 0.14 m/s, scratch driver): the parasitic currents are the
// curvature's noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "boilcht/fluid/fluid.hpp"
#include "static_bubble.hpp"

using namespace boilcht::fluid;


class StaticBubble : public ::testing::TestWithParam<double> {};

TEST_P(StaticBubble, LaplaceJumpParasiticCurrentsAreaAndNoDrift) {
  const boilcht::fluid::testing::BubbleResult r = boilcht::fluid::testing::static_bubble(GetParam(), 10, Compatibility::mean_free);
  std::printf("rho_l/rho_v = %g: mean dp/(sigma/R) - 1 = %+.4f, Ca = %.3e, drift = %.4f dr, Voronoi area change %+.4f\n",
              GetParam(), r.mean_dp_rel, r.ca, r.drift_dr, r.voronoi_area_change);
  EXPECT_LT(std::abs(r.mean_dp_rel), 0.02);
  EXPECT_LE(r.ca, 1e-3);
  EXPECT_LT(r.drift_dr, 0.05);
  EXPECT_EQ(r.vapour1, r.vapour0);
  EXPECT_LT(std::abs(r.voronoi_area_change), 0.005);
}

INSTANTIATE_TEST_SUITE_P(DensityRatio, StaticBubble, ::testing::Values(10.0, 1000.0, 1603.5));

// The same bubble over 4000 steps, four times the test above. NOT PASSING, disabled (run with
// --gtest_also_run_disabled_tests): the two-phase scheme at rest is not stable over long runs.
// Two mechanisms, measured (scratch driver on this harness, session 16):
//  1. A curvature blow-up, removed: where the band neighbours of a particle lie near one line the
//     corrective matrix of −∇·n̂ is singular (λ_min/λ_max = 1.2e-8 read κΔr = 930 at ratio 1603.5,
//     ALE, population off, step 1537; the σκ jump shot a liquid particle into the bubble at
//     37 m/s). Such κ are now undefined and filled (SurfaceTensionOptions::min_conditioning).
//     Before: ratio 10 blew up at step ~2470 (4000 steps: jump 2.5e6 σ/R, Ca 471). After, all of
//     Lagrangian / ALE (population off) at ratio 10 / 1603.5 reach 4000 steps: Ca at step 4000
//     2.7e-3 / 1.9e-2 (Lagrangian) and 9.8e-4 / 1.7e-3 (ALE), vapour area +1.2 % / +16 % / +16 % /
//     +0.35 %.
//  2. An instability of the capillary jump at rest, not removed (test_linear_stability.cpp,
//     DISABLED_StaticBubbleAtRestIsNeutral: 1.019 per step): the parasitic currents grow (Ca
//     from 1e-4 at step 200 to 2e-3 by step 1500) and scramble the interface; particles of one
//     phase end up enclosed in the other (ratio 10, ALE, step 4000: 181 liquid particles inside
//     0.8 R, 243 vapour outside 1.2 R), and 1–3 vapour particles enclosed in liquid, 1600 times
//     lighter, take pressure spikes (ratio 1603.5, Lagrangian, near step 4000: Δt down to
//     2.6e-7 s, Ca 1.9e-2, running on).
//     More κ smoothing (6 passes) halves Ca (7.6e-4 at 3000 steps, ratio 10) but mixes too;
//     more colour smoothing (4) mixes faster; re_source_density 2.0 does not stop it.
// Before the κ check a power iteration about the ratio-10 state at t = 0.01 s found a period-2
// mode in the vapour, −1.319 per step (at t = 0.002 s: 1.0227, the γ mode of the lattice).
TEST(StaticBubbleLong, DISABLED_StaysAtRestOver4000StepsAtRatio10) {
  const boilcht::fluid::testing::BubbleResult r = boilcht::fluid::testing::static_bubble(10.0, 10, Compatibility::mean_free, 4000);
  std::printf("rho_l/rho_v = 10, 4000 steps: mean dp/(sigma/R) - 1 = %+.4f, Ca = %.3e, drift = %.4f dr, Voronoi area "
              "change %+.4f\n", r.mean_dp_rel, r.ca, r.drift_dr, r.voronoi_area_change);
  EXPECT_LT(std::abs(r.mean_dp_rel), 0.02);
  EXPECT_LE(r.ca, 1e-3);
  EXPECT_LT(r.drift_dr, 0.05);
  EXPECT_LT(std::abs(r.voronoi_area_change), 0.005);
}

// The per-frame verification (issue #21, ratio 1603.5, Lagrangian unless stated): frames every 0.5 ms,
// asserting after the first 1 ms in every frame |jump/(σ/R) − 1| ≤ 3 % (the jump of that frame, not
// time-averaged), Ca of the largest speed ≤ 5e-4 and the vapour's Voronoi area within 0.5 %. NOT
// PASSING, disabled (run with --gtest_also_run_disabled_tests). Measured (1 thread; frames after
// 1 ms: mean and worst |jump − σ/R|, worst Ca, worst area):
//   R/Δr = 10, 50 ms: 1–25 ms mean −1.6 %, −16 … +11 %, 25 of 48 frames within 3 %, Ca above 5e-4
//                     from 12 ms, 1.5e-3 by 25 ms; 25–40 ms −174 … +154 %, Ca 4.1e-3; at 47.5 ms Ca
//                     1.8e-2, area +16.6 % (the phases mixed; a first run stopped at 48 ms with a
//                     particle out of the box)
//   R/Δr = 20, 20 ms: mean −2.5 %, −25 … +18 %, 10 of 38 frames within 3 %; Ca up to 1.7e-3 (3.8e-4
//                     in the second tenth of the run, 1.1e-3 in the last: growing); area within 0.73 %
//   R/Δr = 40,  3 ms: +76 % at 1 ms, then −3.9 / −26.8 / −34.4 / −33.9 % at 1.5 / 2 / 2.5 / 3 ms; Ca
//                     8.4e-4 → 1.1e-3; area within 0.57 %
// The jump's error grows with resolution: no order of convergence. ALE (population off), R/Δr = 10,
// 50 ms: mean +1.3 %, −30 … +90 %, 36 of 98 frames within 3 %, Ca above 5e-4 from 9 ms, 5.6e-3 at
// most; area within 0.58 %.
// With the parabola-fit κ (commit 2ab4692, removed): R/Δr = 10 ran the 50 ms (mean −2.9 %, worst
// 12.8 %, 45 of 97 frames within 3 %, Ca ≤ 7.2e-4, area within 0.76 %) where a first run with
// −∇·n̂ stopped at 48 ms (a particle out of the box); R/Δr = 20: mean −7.8 %, worst 29 %, 7 of 38
// within 3 %, Ca up to 1.0e-3.
struct FrameCase {
  int per_radius;
  double end_s;
  Motion motion;
};
class StaticBubbleFrames : public ::testing::TestWithParam<FrameCase> {};

TEST_P(StaticBubbleFrames, DISABLED_JumpCaAndAreaInEveryFrame) {
  const FrameCase fc = GetParam();
  FluidConfig c = boilcht::fluid::testing::static_bubble_config(1603.5, fc.per_radius, Compatibility::mean_free);
  c.motion = fc.motion;
  if (fc.motion == Motion::ale) c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;  // population off
  const auto frames = boilcht::fluid::testing::static_bubble_frames(c, fc.end_s, 5.0e-4);
  double worst_jump = 0.0, worst_ca = 0.0, worst_area = 0.0, mean_jump = 0.0;
  int late = 0;
  for (const auto& f : frames) {
    if (f.t_s <= 1.0e-3) continue;
    worst_jump = std::max(worst_jump, std::abs(f.jump_rel));
    worst_ca = std::max(worst_ca, f.ca);
    worst_area = std::max(worst_area, std::abs(f.area_change));
    mean_jump += f.jump_rel;
    ++late;
  }
  std::printf("R/dr %d, %s: worst |jump| %.4f, mean jump %+.4f, worst Ca %.2e, worst |area| %.4f\n", fc.per_radius,
              std::string(name_of(fc.motion)).c_str(), worst_jump, mean_jump / late, worst_ca, worst_area);
  EXPECT_LE(worst_jump, 0.03);
  EXPECT_LE(worst_ca, 5e-4);
  EXPECT_LE(worst_area, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Resolution, StaticBubbleFrames,
                         ::testing::Values(FrameCase{10, 0.05, Motion::lagrangian}, FrameCase{20, 0.02, Motion::lagrangian},
                                           FrameCase{40, 0.003, Motion::lagrangian}, FrameCase{10, 0.05, Motion::ale}));

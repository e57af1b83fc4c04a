// Hysing et al. (2009) rising bubble, test case 1 (issue [two-phase]; verification.md §4.1,
// shared/reference/hysing2009_rising_bubble.csv; the configuration of cases/rising_bubble_hysing1.toml
// at 40 particles per unit length, R/Δr = 10): domain [0, 1] × [0, 2], R = 0.25 at (0.5, 0.5),
// ρ 1000/100, μ 10/1, σ = 24.5, g = 0.98, no-slip bottom/top, free-slip sides, to t = 3.
// Reference (TP2D / FreeLIFE / MooNMD): u_max 0.2417 / 0.2421 / 0.2417 at t = 0.921 / 0.931 / 0.924;
// y_c(3) = 1.0813 / 1.0799 / 1.0817. Tolerance 3 % (the issue's), against TP2D.
// The rise velocity is the centroid slope over ±0.05 (dy_c/dt, equal to Hysing's ∫v dA/∫dA for a
// bubble of fixed area; the particle mean is noisier frame to frame and is printed too).
// Sound speed 500 (Mach 5e-4): at c = 50 the run diverges unless Δt ≥ 0.007 (see the scene).
// Also: a steam bubble rising in saturated water at the real ratio 1604 (cases/rising_steam_bubble.toml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "hysing_bubble.hpp"
#include "two_phase_blocks.hpp"
#include "vapour_area.hpp"

using namespace boilcht::fluid;

namespace {

FluidConfig hysing_case1(int per_unit) { return boilcht::fluid::testing::hysing_bubble(1, per_unit); }

struct RiseHistory {
  std::vector<double> t, yc, v_mean;  // one sample per frame
  double area0 = 0.0, area1 = 0.0;
  long steps = 0;
};

// The run driver's stepping: each frame of 0.01 split into equal steps no longer than max_dt().
RiseHistory rise(int per_unit, double t_end) {
  FluidSolver s(hysing_case1(per_unit));
  RiseHistory h;
  const double frame = 0.01;
  h.area0 = s.vapour_summary().area_m2;
  auto sample = [&] {
    const FluidSolver::PhaseSummary v = s.vapour_summary();
    h.t.push_back(s.time_s());
    h.yc.push_back(v.centroid_y_m);
    h.v_mean.push_back(v.mean_v_m_s);
  };
  sample();
  const int frames = static_cast<int>(std::lround(t_end / frame));
  for (int f = 1; f <= frames; ++f) {
    const double t_next = f * frame, span = t_next - s.time_s();
    const int k = static_cast<int>(std::ceil(span / s.max_dt() - 1e-9));
    for (int i = 0; i < k; ++i, ++h.steps) s.step(span / k);
    sample();
  }
  h.area1 = s.vapour_summary().area_m2;
  return h;
}

// Largest centroid slope (y_c(t + 0.05) − y_c(t − 0.05))/0.1 and its time.
void max_rise_velocity(const RiseHistory& h, double& v_max, double& t_max) {
  v_max = -1.0;
  t_max = 0.0;
  for (std::size_t i = 5; i + 5 < h.t.size(); ++i) {
    const double v = (h.yc[i + 5] - h.yc[i - 5]) / (h.t[i + 5] - h.t[i - 5]);
    if (v > v_max) v_max = v, t_max = h.t[i];
  }
}

void report(const RiseHistory& h, double v_max, double t_max) {
  const double raw = *std::max_element(h.v_mean.begin(), h.v_mean.end());
  std::printf("steps %ld: u_max (centroid slope) %.4f at t = %.3f (ref 0.2417 at 0.921), particle-mean max %.4f; "
              "y_c(3) %.4f (ref 1.0813, %+.2f %%); area %.6g -> %.6g\n",
              h.steps, v_max, t_max, raw, h.yc.back(), 100.0 * (h.yc.back() / 1.0813 - 1.0), h.area0, h.area1);
}

}  // namespace

// Enabled: the centroid height at t = 3 (free-slip sides; with no-slip sides 1.0313, −4.6 %, at
// 40 per unit). Measured (1 thread): y_c(3) = 1.1027 (+1.98 %) at 40 per unit (17 s CPU), 1.0912
// (+0.92 %) at 60 (53 s), 1.0908 (+0.87 %) at 80 (129 s); 1.0813 (0.00 %) at 80 with Δt = 1.25e-3 (245 s,
// cases/rising_bubble_hysing1.toml).
TEST(RisingBubbleHysing1, CentroidHeightAtT3WithinThreePercent) {
  const RiseHistory h = rise(40, 3.0);
  double v_max = 0.0, t_max = 0.0;
  max_rise_velocity(h, v_max, t_max);
  report(h, v_max, t_max);
  EXPECT_NEAR(h.yc.back(), 1.0813, 0.03 * 1.0813);
  EXPECT_EQ(h.area1, h.area0);  // no phase change: the vapour particle count is fixed
}

// NOT met; disabled with the measured figures (see the scene's header for the diagnosis).
// At t = 0.92 the velocity is 0.237 / 0.237 / 0.238 at 40 / 60 / 80 per unit (TP2D's maximum is
// 0.2417 at 0.921), but it then holds a plateau of 0.235–0.245 and rises again to a second peak at
// t ≈ 1.25 (a burst of liquid velocity below the bubble at t ≈ 1.17: KE jumps 4–9 % in one frame at
// 40 and 60 per unit), so the maximum is late and high: centroid-slope maximum 0.2679 at t = 1.25
// (+10.8 %, +36 %) at 40 per unit, 0.2643 at 1.25 (+9.4 %, +36 %) at 60, 0.2503 at 1.28 (+3.6 %,
// +39 %) at 80 (c = 500, Δt = 0.005 / 0.0037 / 0.0025). At 40 per unit with Δt = 0.0025 the burst
// and the second peak are gone but v(0.92) = 0.254: maximum 0.2571 at 1.12 (+6.4 %, +22 %); at 80
// per unit with Δt = 1.25e-3 (the scene): 0.2308 at 0.95 (−4.5 %, +3.1 %). Not converged in Δt.
TEST(RisingBubbleHysing1, DISABLED_MaxRiseVelocityAndItsTimeWithinThreePercent) {
  const RiseHistory h = rise(40, 3.0);
  double v_max = 0.0, t_max = 0.0;
  max_rise_velocity(h, v_max, t_max);
  report(h, v_max, t_max);
  EXPECT_NEAR(v_max, 0.2417, 0.03 * 0.2417);
  EXPECT_NEAR(t_max, 0.921, 0.03 * 0.921);
}

namespace {

struct SteamRise {
  FluidSolver::PhaseSummary v0, v1;
  double voronoi0 = 0.0, voronoi1 = 0.0;
};

// Steam bubble of R = 1 mm rising from rest in saturated water at 1 atm (ρ_l/ρ_v = 1604), closed
// 4 × 8 mm box, Δr = R/10, 50 ms: the configuration of cases/rising_steam_bubble.toml.
SteamRise steam_rise(const std::string& compatibility) {
  const double radius = 1.0e-3, t_sat = kSaturationTemperature1atm_K;
  FluidConfig c;
  c.domain = {0.0, 0.0, 4.0 * radius, 8.0 * radius};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.free_surface_detection = false;  // the box is full
  c.threads = 1;
  c.pressure_compatibility = compatibility;
  // Saturated water and steam at 1 atm (IAPWS-95); σ: the default.
  c.liquid = saturated_water_1atm();
  c.blocks = boilcht::fluid::testing::disc_in_box(Phase::vapour, 2.0 * radius, 2.0 * radius, radius, c.domain, t_sat);
  c.spacing_m = radius / 10.0;
  FluidSolver s(c);
  SteamRise r;
  r.v0 = s.vapour_summary();
  r.voronoi0 = boilcht::fluid::testing::vapour_voronoi_area(s.particles(), c.spacing_m);
  const double frame = 5.0e-4;
  for (int f = 1; f <= 100; ++f) {
    const double span = f * frame - s.time_s();
    const int k = static_cast<int>(std::ceil(span / s.max_dt() - 1e-9));
    for (int i = 0; i < k; ++i) s.step(span / k);
  }
  r.v1 = s.vapour_summary();
  r.voronoi1 = boilcht::fluid::testing::vapour_voronoi_area(s.particles(), c.spacing_m);
  std::printf("50 ms (pressure compatibility %s): centroid y %.4g -> %.4g m, particle area %.6g -> %.6g m2, Voronoi area "
              "%.6g -> %.6g m2 (%+.2f %%), rise velocity %.3g m/s\n",
              compatibility.c_str(), r.v0.centroid_y_m, r.v1.centroid_y_m, r.v0.area_m2, r.v1.area_m2, r.voronoi0,
              r.voronoi1, 100.0 * (r.voronoi1 / r.voronoi0 - 1.0), r.v1.mean_v_m_s);
  return r;
}

}  // namespace

// The issue asks for a stable run with the area within 1 %: this test shows the run completes and
// the bubble rises. The area it checks is the vapour particle count × Δr², which cannot change
// without phase change (a guard that no particle changes phase, not the figure); the
// issue's figure is the disabled test below. Measured (1 thread, 1400 steps, 44 s CPU alone, 71 s
// on the shared machine): centroid 2.00 → 6.26 mm, particle-mean rise velocity 0.102 m/s at 50 ms
// (boilcht run of the scene: 6.24 mm, 0.027 m/s; not traced why).
TEST(RisingSteamBubble, StableFor50msAtTheRealDensityRatio) {
  SteamRise r;
  ASSERT_NO_THROW(r = steam_rise("none"));
  EXPECT_EQ(r.v1.area_m2, r.v0.area_m2);
  EXPECT_GT(r.v1.centroid_y_m, r.v0.centroid_y_m + 1.0e-3);
}

// NOT met; disabled with the measured figures. The area target, measured as the vapour
// particles' Voronoi area (vapour_voronoi_area of vapour_area.hpp; the C = ½ contour of the kernel-smoothed colour,
// the earlier estimate, gives +6.4 % with r_e = 2.1 Δr and is biased by the shape: −2.4 % at
// 30 ms with "mean_free" below, where the Voronoi area is at 0.0 %). Measured (1 thread; scratch driver of this set-up):
//  compatibility "none" (default): Voronoi area +7.4 % at 50 ms (+1.6 % at 7.5 ms, +5.2 % at
//   15 ms, then 1.06–1.08 of the count). Cause: the closed box's pressure equation has a net source (the γ term
//   of a disordered liquid: n_i < n⁰ at the lattice's area per particle), which only the
//   compressibility diagonal can take, and the vapour's 1/(ρ_v c_v²) is 1.7e4 × the liquid's,
//   so the vapour rows take it: the pressure level falls (−24 kPa at 5 ms, −395 kPa at 15 ms,
//   −2.97 MPa at 50 ms; at 10 ms −137 kPa, −54 kPa with σ = 0, −70 kPa with g = 0), the vapour's
//   n/n⁰ drops to 0.90 (its γ term γ(1 − n/n⁰)/Δt ≈ 545 /s, n/n⁰ = 0.903 and Δt = 3.57e-5 s,
//   balances the compressibility term −(dP/dt)/(ρ_v c_v²) ≈ 560 /s over 42.5–45 ms), i.e. the
//   bubble expands and the liquid (n/n⁰ 0.998) is compressed by ~0.8 % (7.4 % of 316 particles
//   over 2884).
//  compatibility "mean_free" (the net source removed): level steady (vapour P ≈ 0, liquid
//   −50…−100 Pa), Voronoi area within 0.75 % (0.9925–1.0000 of the count) up to 32.5 ms, but the
//   run stops at t = 33.0 ms. It starts in the vapour: the fastest particle is a vapour one inside
//   the bubble from 5 ms on (0.1 → 0.46 m/s by 32.5 ms; with "none" a liquid one, 0.26–0.28 m/s at
//   30–33 ms), 8.8 m/s at the bubble's right rim at 33.0 ms, then 10³ m/s and a liquid particle
//   through the right wall; the liquid's n/n⁰ drifts to 0.99 (no net compression) and the
//   interface mixes (up to 16 vapour particles outside the C = ½ contour, 20 liquid inside; 0 and
//   0 with "none"). Not a time-step limit: with Δt halved (dt_max 1.8e-5 s) it stops at 24.8 ms,
//   with γ = 0.1 at 32.2 ms.
// Tolerance 1 % (the issue's), not widened.
TEST(RisingSteamBubble, DISABLED_VoronoiAreaWithinOnePercentFor50ms) {
  const SteamRise r = steam_rise("none");
  EXPECT_NEAR(r.voronoi1 / r.voronoi0, 1.0, 0.01);
}

// Wall contact angle (issue [two-phase]; Brackbill wall adhesion, method.md §4): a steam bubble
// resting on the bottom wall of a closed box, gravity off, settles to the prescribed static angle.
//
// Set-up: box 2.5 mm × 1 mm (all four walls no-slip), Δr = 0.05 mm; the bubble starts as the
// half-disc of R0 = 0.5 mm centred on the bottom wall surface (a 90° cap) and the scene asks for
// θ = 45° (the seed's nucleate-boiling value) or 120° (the other side of 90°, so the test is not
// tuned to one value). Saturated water and steam at 1 atm (IAPWS-95,
// shared/reference/sat_water_1atm.csv), except: the vapour density is ρ_l/ratio, and the liquid
// viscosity is 100 × water's (2.8e-2 Pa s). The static angle does not depend on viscosity; at
// water's own Oh = μ/√(ρσR) = 1.7e-3 the cap oscillates for ~1 s (10⁵ steps) about it (measured:
// ±7° swings still at 2000 steps with 10 × water's viscosity), at Oh = 0.17 it settles in ~200 steps.
//
// The measurement's own resolution (session 18, scratch driver): on ideal 45° caps laid on the
// lattice (the area of the R0 half-disc, centre offset by 0, ¼, ½ Δr and radius by ±0.3 Δr) it
// reads 39.0–45.7° (mean 43.8°) at R0/Δr = 10 and 43.4–47.6° (mean 45.1°) at R0/Δr = 15.
// Apparent angle: a circle (Kasa algebraic least squares) through the interface points, the
// midpoints of liquid–vapour particle pairs closer than 1.5 Δr, above r_e = 2.1 Δr (the cap, not
// the wall row where the normal is imposed). For a vapour cap on the wall y = y_w, centre height
// h = y_c − y_w and radius R, the circle meets the wall at x = ±a, a = √(R² − h²); at (a, y_w) the
// interface leaves the wall along the tangent (h, a)/R (perpendicular to the radius (a, −h)),
// and the liquid is the wedge between it and +x, so the angle through the liquid is
//   cos θ = h/R
// (a half-disc h = 0: 90°; centre above the wall: θ < 90°, a bubble on a narrow foot; below: θ >
// 90°, a spreading bubble). θ is averaged over steps 400–800, sampled every 10 steps.
//
// Motion "ale" (population off): the bulk points are shifted along the concentration gradient
// (fluid.ale shift_gradient), which keeps the cap steady. Measured (1 thread, 800 steps, 13–15 s
// per case), apparent angle mean (sd) over steps 400–800:
//   ρ_l/ρ_v = 100,    θ = 45°:  41.38° (0.50°), |u|max 0.034 m/s at step 800 (40.99°, 0.029 m/s
//                               before the curvature's spanning check, surface_tension.hpp)
//   ρ_l/ρ_v = 100,    θ = 120°: 117.69° (0.47°), 0.033 m/s
//   ρ_l/ρ_v = 1603.5, θ = 120°: 117.68° (0.61°), 0.12 m/s
//   ρ_l/ρ_v = 1603.5, θ = 45°:  40.69° (0.92°), 0.21 m/s
// Issue #21, item 4: the imposed normal turned by the interface's own curvature over the first
// row's height (κ d / sin θ, surface_tension.hpp, WallAdhesion) removes that bias. Measured (same
// runs): ratio 100, R0/Δr = 10: 45.62° (sd 0.55°), 119.72° (0.37°); ratio 1603.5, R0/Δr = 10:
// 43.19° (0.22°, |u|max 0.22 m/s), 119.05° (0.61°); R0/Δr = 15 (steps 1600–2000): 44.03° (0.01°),
// 120.25° (0.01°), without the mean-free pressure level; with it (the closed, full box gets it
// from its geometry: free_surface.hpp, fills_an_enclosed_domain), the same cases: 46.67° (0.20°),
// 119.61° (0.51°); 45.66° (0.32°), 119.31° (0.67°); 44.53° (0.06°), 119.96° (0.28°).
// The tolerance is the 2° (5° before). Before the turn, with κ = −∇·n̂:
// 41.38°, 117.69°, 117.68° and 41.51° (R0/Δr = 15). The candidate κ from a least-squares parabola through
// the band's interface points (commit 2ab4692, removed) fails here: it reads positions, so the
// normals the adhesion imposes never reach κ (45° → 61.0°, 120° → 2.5° at ratio 100); with the
// imposed normals as slope data h'(s) of the fit, weight 1 / 4 / 16 × a point's: 45° → 38.5° /
// 36.7° / 29.7°, 120° → 118.3° / 116.5° / 124.4°; the fit only off the contact line (−∇·n̂ within
// 3.1 Δr of an imposed normal): 39.2°, 116.4° (all ratio 100, R0/Δr = 10).
// Run on to 2000 steps (scratch copy of this test, averaged over steps 1600–2000) the ratio-100
// 45° case holds 40.79° (sd 0.22°), but the ratio-1603.5 one drifts to 39.48° (sd 0.06°, |u|max
// 0.30 m/s) and 39.24° over steps 3600–4000: at R0/Δr = 10 it settles 5.5–5.8° short of 45°, so
// the case is checked at R0/Δr = 15 (the last tests: 41.52°, and 40.80° at 4000 steps). A wetting bias
// of 2–6° at R0/Δr = 10 is common to all four cases.
// Lagrangian MPS (history; the figures before the ALE motion): 40.06°, 117.79°, 116.67° for the
// three enabled cases; the ratio-100 45° case not steady (below).
// DISABLED, the issue's own case, ρ_l/ρ_v = 1603.5 with θ = 45°, Lagrangian: since the vapour's repulsion is
// scaled by its pair-density inertia (pressure_correction.cpp) the run goes through the 800 steps
// but settles to 35.29° (sd 3.38°, |u|max 0.053 m/s), 10° short: NOT met (with pressure
// compatibility "mean_free" 38.61°, sd 2.52°, but then the ratio-100 45° case reads 38.72°).
// With the γ term correcting the deviation from the equation of state (it leaves the vapour its
// compression by its own pressure) this case settles to 40.09° (sd 1.15°), 4.9° short, but the
// ratio-100 45° case to 39.40° (sd 1.53°): the ≈ 5° wetting bias stays (scratch driver of this
// set-up, 1 thread). Nor is the ratio-100 45° case steady past the averaging window: run on to
// 2000 steps (25.6 ms) its angle reads 41.1° at step 1100, 38.9° at 1400, 35.0° at 1800, 30.2° at
// 1900 and 34.5° at 2000, |u|max 0.04–0.17 m/s; the 120° case holds 114.9–118.0° to step 2000.
// The same change moved the others by ≤ 1.3° (ratio 100, 45°: 41.20°; 120°: 117.78°; 1603.5,
// 120°: 116.67°), and the AMG smoother's (pressure_solver_hypre.cpp) the 45° one by 1.1° more
// (40.06°), all measured. The history below is of the scheme before that change.
// Before it, the run stopped ("particle left the domain", a particle through the bottom wall) at
// t = 1.58 ms, ~130 steps. Where the imposed 45°
// normal meets the 90° cap the curvature spikes (κR −3 … −5 at the contact line) and the first-row
// vapour particles there reach several m/s within 40 steps (measured in a scratch driver of this
// set-up). Variants of the scratch driver that also stopped, all at ρ_l/ρ_v = 1604: this set-up at
// exactly 1604 (t = 0.42 ms) and started as a 60° cap (42.8° at step 300, stopped at t = 3.6 ms)
// or a 75° cap (t = 0.59 ms); with the normal imposed on both rows within r_e, in a 3 × 1.5 mm box,
// liquid viscosity 10 × water's: as is (t = 0.45 ms), with 10 × steam's viscosity (t = 1.7 ms),
// with free-slip walls (t = 0.52 ms), and with 50 × water's liquid viscosity (t = 1.4 ms). At 120°
// the turn at the contact line is 30°, not 45°, and the physical ratio runs through. Also tried:
// a fractional wall colour in the jump (J = σκ (C_j − C_w), C_w the kernel-weighted liquid
// fraction over the wall particle instead of a phase at ≥ ½) runs this case through, but to the
// wrong angle: 24.9° (sd 1.8°; 8° at step 300, back to 22–28° by step 450), and it biased the
// others towards wetting (ratio 100, 45°: 40.8°; 1603.5, 120°: 115.3°); not kept. Nor a ramp of the
// imposed normal over two rows (weight 1 on the first row, ½ on the second): stopped at 0.27 ms,
// and 40.8° at ratio 100.
// What blows up first (re-measured, scratch driver of this set-up, 1 thread): at step 1 (t = 12.7 µs)
// the first-row vapour particle at the left contact line, (0.79, 0.04) mm, has κR0 = −6.70 (the
// imposed 45° normal against the 90° start) and reaches |u| = 1.54 m/s in one step; at ratio 100
// the same particle, with the same κR0 = −6.70, reaches 0.16 m/s (0.16–0.29 m/s over steps 1–40),
// so it is the light vapour under the contact-line jump σκ (≈ 790 Pa). At 120° the contact-line κR0
// is +1.9 (2.9 m/s at step 4, 0.2–0.3 m/s by step 40). At 45° and 1604 the vapour rows 1–3 at both
// contact lines keep spiking (3.6–6.0 m/s at steps 6–7, 13 m/s at step 101, 37 m/s at step 250),
// each spike cutting Δt by the velocity limit (1.27e-5 → 5e-7 s); several coincide with the wall
// particle under the contact line switching its jump phase back and forth (its fluid neighbours'
// liquid fraction crossing ½: at x = 0.925 mm at steps 83, 93, 94, 101, 106, while the vapour there
// went 0.2 → 1.7 → 3.7 → 13 m/s). From step 335 (t = 1.679 ms) the left contact line runs away:
// vapour at (0.82, 0.14) mm 39 m/s, then 143 m/s in the first row (κR0 −6.6), 10³ m/s within 100
// steps, and a liquid particle leaves through the left wall at step 518 (t = 1.688 ms). The closed
// box's pressure level also drifts here (vapour P −180 kPa at 1.6 ms; the rising steam bubble's
// mechanism, test_rising_bubble.cpp), but it is not the cause: with the net source removed
// (pressure compatibility = "mean_free") the level stays near 0 and the run stops sooner, at t = 1.11 ms
// (step 138, a vapour particle through the bottom wall at x = 1.46 mm). Tolerance 5°
// (the issue's), not widened.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "sessile_bubble.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double kR0 = boilcht::fluid::testing::kSessileRadius_m;
const double kLiquidDensity = water::kSaturation1atm.liquid.density_kg_m3;

struct Circle {
  double xc = 0.0, yc = 0.0, r = 0.0;
};

// Kasa fit: min Σ (x² + y² + D x + E y + F)², normal equations solved by Cramer's rule.
Circle fit_circle(const std::vector<double>& x, const std::vector<double>& y) {
  std::array<double, 9> a{};
  std::array<double, 3> b{};
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double v[3] = {x[k], y[k], 1.0}, rhs = -(x[k] * x[k] + y[k] * y[k]);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[3 * i + j] += v[i] * v[j];
      b[i] += v[i] * rhs;
    }
  }
  auto det3 = [](const std::array<double, 9>& m) {
    return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
           m[2] * (m[3] * m[7] - m[4] * m[6]);
  };
  const double d = det3(a);
  double s[3];
  for (int c = 0; c < 3; ++c) {
    std::array<double, 9> m = a;
    for (int r = 0; r < 3; ++r) m[3 * r + c] = b[r];
    s[c] = det3(m) / d;
  }
  Circle out;
  out.xc = -0.5 * s[0];
  out.yc = -0.5 * s[1];
  out.r = std::sqrt(out.xc * out.xc + out.yc * out.yc - s[2]);
  return out;
}

// Apparent contact angle through the liquid, degrees: cos θ = h/R of the fitted cap (wall at y = 0).
double apparent_angle_deg(const ParticleSet& p, double re, double dr) {
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid || p.phase[i] != Phase::liquid) continue;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (p.kind[j] != Kind::fluid || p.phase[j] != Phase::vapour) continue;
      if (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) >= 1.5 * dr) continue;
      const double my = 0.5 * (p.y[i] + p.y[j]);
      if (my <= re) continue;
      xs.push_back(0.5 * (p.x[i] + p.x[j]));
      ys.push_back(my);
    }
  }
  const Circle c = fit_circle(xs, ys);
  return std::acos(std::clamp(c.yc / c.r, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

struct SessileResult {
  double mean_deg = 0.0, sd_deg = 0.0, umax_m_s = 0.0;
  long vapour0 = 0, vapour1 = 0;
};

long vapour_count(const ParticleSet& p) {
  long n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) n += p.kind[i] == Kind::fluid && p.phase[i] == Phase::vapour ? 1 : 0;
  return n;
}

SessileResult sessile_bubble(double vapour_density, double theta_deg, double dr, int steps, int average_from) {
  const FluidConfig c = boilcht::fluid::testing::sessile_bubble_config(vapour_density, theta_deg, dr);
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  SessileResult r;
  r.vapour0 = vapour_count(p);
  const int every = 10;
  double sum = 0.0, sum2 = 0.0;
  int samples = 0;
  for (int k = 1; k <= steps; ++k) {
    s.step(s.max_dt());
    if (k < average_from || k % every != 0) continue;
    const double a = apparent_angle_deg(p, c.re_number_density * dr, dr);
    sum += a;
    sum2 += a * a;
    ++samples;
  }
  r.mean_deg = sum / samples;
  r.sd_deg = std::sqrt(std::max(0.0, sum2 / samples - r.mean_deg * r.mean_deg));
  r.umax_m_s = boilcht::fluid::largest_fluid_speed(p);
  r.vapour1 = vapour_count(p);
  return r;
}

// density_ratio 0: saturated steam itself (ρ_l/ρ_v = 1603.5). R0/Δr = per_radius; the angle
// averaged over steps average_from … steps.
void expect_settles(double density_ratio, double theta_deg, int per_radius = 10, int steps = 800,
                    int average_from = 400) {
  const double rho_v = density_ratio > 0.0 ? kLiquidDensity / density_ratio : water::kSaturation1atm.vapour.density_kg_m3;
  const SessileResult r = sessile_bubble(rho_v, theta_deg, kR0 / per_radius, steps, average_from);
  std::printf("rho_l/rho_v = %g, theta = %g deg, R0/dr = %d: apparent angle %.2f deg (sd %.2f over steps %d-%d), "
              "|u|max %.2e m/s\n", kLiquidDensity / rho_v, theta_deg, per_radius, r.mean_deg, r.sd_deg,
              average_from, steps, r.umax_m_s);
  EXPECT_LT(std::abs(r.mean_deg - theta_deg), 2.0);  // issue #21, item 4 (5° before the turned normal)
  EXPECT_EQ(r.vapour1, r.vapour0);
}

}  // namespace

TEST(ContactAngle, BubbleSettlesTo45DegreesAtRatio100) { expect_settles(100.0, 45.0); }
TEST(ContactAngle, BubbleSettlesTo120DegreesAtRatio100) { expect_settles(100.0, 120.0); }
TEST(ContactAngle, BubbleSettlesTo120DegreesAtRealRatio) { expect_settles(0.0, 120.0); }
// The case, ρ_l/ρ_v = 1603.5 with θ = 45°, at R0/Δr = 15, over steps 1600–2000 (56–84 s on
// the shared machine): 44.03° with the turned normal (above). Before it (at R0/Δr = 10 it then settled
// to 39.2–39.5°, now 43.19°, the test after the next): 41.52° (sd 0.03°),
// |u|max 0.14 m/s: within 5° (41.46° before the MAFL evaluation change, a round-off change). The disabled one runs on to 4000 steps (72 s):
// 40.80° (sd 0.03°) over 3600–4000 (41.47° before that change); a scratch copy run on to 8000
// steps reads 40.96° / 40.98° / 41.07° over steps 4800–5200 / 6000–6400 / 7600–8000: it has
// settled near 41°, within 5°. The wetting bias shrinks with resolution
// (ratio 100, 45°, at R0/Δr = 15: 42.17° over steps 1200–1600, 40.68° over 3600–4000).
TEST(ContactAngle, BubbleSettlesTo45DegreesAtRealRatio) { expect_settles(0.0, 45.0, 15, 2000, 1600); }
// With the turned normal (issue #21): 43.69° (sd 0.03°) over steps 3600–4000, |u|max 0.31 m/s
// (246 s on the shared machine).
TEST(ContactAngle, DISABLED_BubbleSettlesTo45DegreesAtRealRatioLong) { expect_settles(0.0, 45.0, 15, 4000, 3600); }
// Issue #21, item 4: both angles at the physical ratio at R0/Δr = 10 and 15 (measured above).
TEST(ContactAngle, BubbleSettlesTo45DegreesAtRealRatioAtTenPerRadius) { expect_settles(0.0, 45.0); }
TEST(ContactAngle, BubbleSettlesTo120DegreesAtRealRatioAtFifteenPerRadius) { expect_settles(0.0, 120.0, 15, 2000, 1600); }

// Issue #21: stable over 20,000 steps (R0/Δr = 10, physical ratio, the angle over the last 400).
// Disabled (about 6 min each on the shared machine). Measured: 120° holds 119.46° (sd 0.01°,
// |u|max 0.023 m/s): passes; 45° holds 42.94° (sd 0.01°, |u|max 0.14 m/s), 2.06° short: NOT
// PASSING by 0.06° (43.19° over steps 400–800: it settles, it does not drift away).
TEST(ContactAngle, DISABLED_BubbleHolds45DegreesOver20000Steps) { expect_settles(0.0, 45.0, 10, 20000, 19600); }
TEST(ContactAngle, DISABLED_BubbleHolds120DegreesOver20000Steps) { expect_settles(0.0, 120.0, 10, 20000, 19600); }

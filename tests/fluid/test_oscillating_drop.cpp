// Oscillating water drop in steam (issue [two-phase]): mode n = 2 of a drop of radius R = 0.5 mm
// in saturated steam at the real density ratio 1604, closed 2 mm box, gravity off, Δr = R/10.
// Started round with the mode-2 potential flow of surface speed 0.1 R ω (inside φ = A r² cos 2θ,
// outside φ = A R⁴ r⁻² cos 2θ). Reference: the 2-D inviscid period 2π/ω with
// ω² = (n³ − n) σ / ((ρ_l + ρ_v) R³) (verification.md §4.2; 1717.27 rad/s in
// shared/reference/laplace_and_drop_oscillation_water_1atm.csv), 3.659 ms. The period is taken
// from the zero crossings of the second moment ⟨x² − y²⟩ of the liquid over 2.6 periods.
// Measured (1 thread, about 9 s): period/reference 1.0185 at R/Δr = 10 (748 steps; 1.0257 before the
// vapour's repulsion carried its pair-density inertia, pressure_correction.cpp); a scratch
// driver with the same set-up gave 0.984 at R/Δr = 14. Tolerance 5 % (the issue's).
// Issue #21: re-measured 1.0185; with the parabola-fit κ (commit 2ab4692, removed for the contact
// angle, test_contact_angle.cpp) 1.0368.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "two_phase_blocks.hpp"

using namespace boilcht::fluid;

TEST(OscillatingDrop, Mode2PeriodMatches2DFormula) {
  const double radius = 0.5e-3, dr = radius / 10.0, side = 4.0 * radius, t_sat = water::kSaturation1atm.temperature_K;
  FluidConfig c;
  c.domain = {0.0, 0.0, side, side};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.gravity_y_m_s2 = 0.0;
  c.threads = 1;
  // Saturated water at 1 atm, IAPWS-95 (shared/reference/sat_water_1atm.csv); vapour: the
  // saturated-steam defaults.
  c.liquid = water::kSaturation1atm.liquid;
  c.blocks = boilcht::fluid::testing::disc_in_box(Phase::liquid, 0.5 * side, 0.5 * side, radius, {0.0, 0.0, side, side}, t_sat);
  c.spacing_m = dr;
  FluidSolver s(c);

  const double rho = c.liquid.density_kg_m3 + c.vapour.density_kg_m3;
  const double omega = std::sqrt(6.0 * c.surface_tension_N_m / (rho * radius * radius * radius));
  const double period = 2.0 * std::numbers::pi / omega;
  const double a = 0.1 * omega / 2.0;  // |u| = 2 A R = 0.1 R ω at the surface
  FluidCheckpoint cp = s.checkpoint();
  ParticleSet& q = cp.particles;
  const double r4 = radius * radius * radius * radius;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.kind[i] != Kind::fluid) continue;
    const double x = q.x[i] - 0.5 * side, y = q.y[i] - 0.5 * side, r2 = x * x + y * y;
    if (q.phase[i] == Phase::liquid) {
      q.u[i] = 2.0 * a * x;
      q.v[i] = -2.0 * a * y;
    } else {
      const double m = (x * x - y * y) / (r2 * r2 * r2);
      q.u[i] = a * r4 * (2.0 * x / (r2 * r2) - 4.0 * x * m);
      q.v[i] = a * r4 * (-2.0 * y / (r2 * r2) - 4.0 * y * m);
    }
  }
  s.restore(cp);

  const ParticleSet& p = s.particles();
  auto moment = [&] {
    double cx = 0.0, cy = 0.0, n = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::fluid && p.phase[i] == Phase::liquid) {
        cx += p.x[i];
        cy += p.y[i];
        n += 1.0;
      }
    cx /= n;
    cy /= n;
    double d = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::fluid && p.phase[i] == Phase::liquid)
        d += (p.x[i] - cx) * (p.x[i] - cx) - (p.y[i] - cy) * (p.y[i] - cy);
    return d / n;
  };
  std::vector<double> crossings;
  double t = 0.0, d_prev = 0.0;
  long steps = 0;
  while (t < 2.6 * period) {
    const double dt = s.max_dt();
    s.step(dt);
    const double d = moment();
    if (steps > 0 && (d_prev < 0.0) != (d < 0.0)) crossings.push_back(t + dt * d_prev / (d_prev - d));
    d_prev = d;
    t += dt;
    ++steps;
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / (0.5 * static_cast<double>(crossings.size() - 1));
  std::printf("oscillating drop, rho_l/rho_v = %.0f, R/dr = 10, %ld steps: period %.4e s, 2-D formula %.4e s, "
              "ratio %.4f\n", c.liquid.density_kg_m3 / c.vapour.density_kg_m3, steps, measured, period,
              measured / period);
  EXPECT_NEAR(measured / period, 1.0, 0.05);
}

// A steam bubble condensing in subcooled water (issue [phase-change], Verification: "the subcooled
// bubble shrinks monotonically with mass conserved"): R = 0.5 mm, water 10 K below T_sat, no
// gravity, surface tension on, Δr = R/10, a box of 2 mm open at the top (the liquid follows the
// bubble in). The liquid starts with a thermal layer erfc((r − R)/(2√(α_l t₀))), √(α_l t₀) = Δr,
// one ring of particles per Δr (a step from T_sat to T_sat − 10 K condenses the first rows at an
// unbounded rate); the same set-up as cases/bubble_condensation_subcooled.toml.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "boilcht/fluid/fluid.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double kRadius = 0.5e-3, kSpacing = 0.05e-3, kSubcooling = 10.0;

FluidConfig condensing_bubble() {
  const water::Saturation& sat = water::kSaturation1atm;
  const double side = 4.0 * kRadius, t_sat = sat.temperature_K, t_inf = t_sat - kSubcooling;
  FluidConfig c;
  c.domain = {0.0, 0.0, side, side + 10.0 * kSpacing};
  c.bottom.present = c.left.present = c.right.present = true;
  c.top.present = false;
  c.gravity_y_m_s2 = 0.0;
  c.liquid = sat.liquid;
  c.vapour = sat.vapour;
  c.spacing_m = kSpacing;
  c.threads = 1;
  c.phase_change.enabled = true;
  FluidBlock disc;
  disc.shape = FluidBlock::Shape::circle;
  disc.centre_x_m = disc.centre_y_m = 0.5 * side;
  disc.radius_m = kRadius;
  disc.phase = Phase::vapour;
  disc.temperature_K = t_sat;
  c.blocks.push_back(disc);
  for (int k = 0; k < 6; ++k) {  // erfc(5.5/2) = 1e-4 of the subcooling beyond the last ring
    FluidBlock ring = disc;
    ring.phase = Phase::liquid;
    ring.radius_m = kRadius + (k + 1) * kSpacing;
    ring.temperature_K = t_inf + kSubcooling * std::erfc(0.5 * (k + 0.5));
    c.blocks.push_back(ring);
  }
  FluidBlock rest;
  rest.region = {0.0, 0.0, side, side};
  rest.temperature_K = t_inf;
  c.blocks.push_back(rest);
  return c;
}

}  // namespace

// 1e-4 s (about 12 steps at the capillary limit): the vapour mass falls at every step, the total
// mass stays to round-off and the energy to 1e-6 of the latent heat released. The run goes on to
// stop at 0.18 ms (cases/README.md, "Condensing bubble"), so the test ends before.
TEST(CondensingBubble, ShrinksAtEveryStepWithMassConserved) {
  const FluidConfig c = condensing_bubble();
  FluidSolver f(c);
  const double m0 = f.fluid_mass_kg_m(), e0 = f.enthalpy_J_m(), mv0 = f.vapour_mass_kg_m();
  double wall = 0.0, mv = mv0;
  int steps = 0, growing_steps = 0;
  std::size_t merged = 0;
  while (f.time_s() < 1e-4 * (1.0 - 1e-12)) {
    f.step(std::min(f.max_dt(), 1e-4 - f.time_s()));
    ++steps;
    wall += f.total_wall_heat_J_m();
    f.reset_wall_heat();
    merged += f.last_step().particles_merged;
    growing_steps += f.vapour_mass_kg_m() >= mv;
    mv = f.vapour_mass_kg_m();
  }
  const double latent = c.phase_change.latent_heat_J_kg * (mv0 - mv);
  const double mass = (f.fluid_mass_kg_m() - m0) / m0, energy = (f.enthalpy_J_m() - e0 - wall) / latent;
  std::printf("condensing bubble: %d steps to %.3g s, vapour mass %.4e -> %.4e kg/m (%+.2f %%), %zu merged, "
              "mass %.2e, energy %.2e of the latent heat %.3e J/m, kinetic energy %.3e J/m\n",
              steps, f.time_s(), mv0, mv, 100 * (mv / mv0 - 1), merged, mass, energy, latent, f.kinetic_energy_J_m());
  EXPECT_EQ(growing_steps, 0);
  EXPECT_LT(mv, mv0);
  EXPECT_LT(std::abs(mass), 1e-12);
  EXPECT_LT(std::abs(energy), 1e-6);
}

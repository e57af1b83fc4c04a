// The pressure level of a closed domain (FluidConfig::pressure.compatibility): a bubble rising in
// a full, closed box (Hysing et al. 2009 case 2: ratio 1000, no P = 0 particle) at 40 particles
// per unit (R/Δr = 10, the scene's resolution) to t = 0.5 (20 s). Measured each run: the level L = Σ P_i/(ρ_i c_i²) / Σ 1/(ρ_i c_i²)
// over the unknowns, and the bubble's area (the vapour particles' Voronoi area, vapour_area.hpp).
//  - "mean_free": L stays at its initial value (to the solver tolerance: the row sum of the
//    pressure equation is then exactly Σ comp_i (P^{n+1} − P^n) = 0), and the bubble area stays
//    within 1 % (the area tolerance);
//  - "none" (default): printed only, the drift this option removes.
// Measured (1 thread): "none" level −5.8e5 Pa at t = 0.5 (−296 ρ_l g H), bubble area +4.20 %;
// "mean_free" level change −3.7e-7 Pa, bubble area −0.80 % (+4.27 % and −0.85 % before the vapour's
// repulsion carried its pair-density inertia, pressure_correction.cpp). At 20 per unit (R/Δr = 5, 78 vapour
// particles) the area changes were +2.3 % and −1.1 %: too few particles for the 1 % measure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "boilcht/fluid/fluid.hpp"
#include "hysing_bubble.hpp"
#include "vapour_area.hpp"

using namespace boilcht::fluid;

namespace {

FluidConfig closed_box_bubble(Compatibility compatibility) {
  FluidConfig c = boilcht::fluid::testing::hysing_bubble(2, 40);
  c.pressure.compatibility = compatibility;
  return c;
}

double level(const ParticleSet& p) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::dummy) continue;
    const double w = 1.0 / (p.density[i] * p.sound_speed[i] * p.sound_speed[i]);
    num += w * p.pressure[i];
    den += w;
  }
  return num / den;
}

struct LevelRun {
  double level0, level1, area_change, hydrostatic;
};

LevelRun run(Compatibility compatibility) {
  const FluidConfig c = closed_box_bubble(compatibility);
  FluidSolver s(c);
  const double area0 = boilcht::fluid::testing::vapour_voronoi_area(s.particles(), c.spacing_m);
  // The level after the first step: the initial pressure field is not the solution.
  s.step(s.max_dt());
  LevelRun r{level(s.particles()), 0.0, 0.0, c.liquid.density_kg_m3 * 0.98 * 2.0};
  while (s.time_s() < 0.5) s.step(std::min(s.max_dt(), 0.5 - s.time_s() + 1e-12));
  r.level1 = level(s.particles());
  r.area_change = boilcht::fluid::testing::vapour_voronoi_area(s.particles(), c.spacing_m) / area0 - 1.0;
  std::printf("compatibility %s: level after step 1 %.6g Pa, at t = 0.5 %.6g Pa (change %.3g of rho_l g H); "
              "vapour area change %+.4f\n", std::string(name_of(compatibility)).c_str(), r.level0, r.level1,
              (r.level1 - r.level0) / r.hydrostatic, r.area_change);
  return r;
}

}  // namespace

TEST(PressureLevel, MeanFreeSourcesHoldTheLevelOfAClosedBox) {
  const LevelRun free_level = run(Compatibility::none);
  const LevelRun fixed = run(Compatibility::mean_free);
  EXPECT_LT(std::abs(fixed.level1 - fixed.level0), 1e-6 * fixed.hydrostatic);
  EXPECT_LT(std::abs(fixed.area_change), 0.01);
  EXPECT_GT(std::abs(free_level.level1 - free_level.level0), std::abs(fixed.level1 - fixed.level0));
}

namespace {

// Water-like liquid at rest in the same full, closed 1 × 2 box (no bubble), Δt = 4.2e-4 (the
// Hysing case 2 set-up at 40 per unit would take 9.1e-4): (πcΔt/L)² = 0.109 < γ = 0.2, so the
// box's acoustic modes are resolved. Largest speed after 120 steps (0.05 s).
double speed_after_resolved_acoustics() {
  FluidConfig c = boilcht::fluid::testing::hysing_bubble(2, 40);
  c.blocks.clear();
  c.blocks.push_back({{0.0, 0.0, 1.0, 2.0}, 293.15, 0.0, 0.0});
  c.pressure.compatibility = Compatibility::mean_free;
  FluidSolver s(c);
  for (int k = 0; k < 120; ++k) s.step(4.2e-4);
  return boilcht::fluid::largest_fluid_speed(s.particles());
}

}  // namespace

// The γ term corrects the number density's deviation from the equation of state, so a box whose
// Δt resolves its acoustics stays at rest (measured: KE 2.5e-7 J/m; correcting (n* − n⁰)/n⁰
// instead, the retired "reference" form, its vertical acoustic mode grew ×1.7 every 10 steps).
// Tolerance: 1e-3 m/s, 0.4 % of the case's rise velocity (0.25).
TEST(PressureLevel, ClosedBoxStaysAtRestWhereDtResolvesItsAcoustics) {
  const double speed = speed_after_resolved_acoustics();
  std::printf("closed box at rest, (pi c dt/L)^2 = 0.109, gamma = 0.2, 120 steps: |u|max %.2e m/s\n", speed);
  EXPECT_LT(speed, 1e-3);
}

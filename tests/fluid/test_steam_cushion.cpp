// A steam layer at rest under saturated water (the film-boiling configuration; issue
// [rest-stability]): 5 rows of steam (Δr = 20 µm) on the bottom wall, 8 rows of water over it, open
// at the top, periodic in x, no gravity, no surface tension, phase change off, all at T_sat: the
// fluid of stefan_problem.hpp at rest. With the γ source correcting (n* − n⁰)/n⁰
// (density_error "reference") the water column bounces on the vapour cushion at the vapour's
// acoustic period and the bounce grows; correcting the deviation from the equation of state
// (n* − n⁰)/n⁰ − P^n/(ρc²), the default, it decays (FluidConfig::pressure.density_error).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "boilcht/fluid/fluid.hpp"
#include "stefan_problem.hpp"

using namespace boilcht::fluid;

namespace {

struct CushionRun {
  double first = 0.0, last = 0.0;  // largest fluid speed after the first and the last step, m/s
  std::string failure;             // empty when all the steps ran
};

// The default scheme but for the γ source's form, `steps` steps at the solver's own Δt.
CushionRun steam_cushion(DensityError form, int steps) {
  const boilcht::fluid::testing::StefanVapourLayer layer(10.0);
  FluidConfig c = layer.config(20.0e-6, 8, 5, 8, 4);
  c.pressure = FluidConfig{}.pressure;  // the defaults (the Stefan helper lowers γ)
  c.pressure.density_error = form;
  c.phase_change.enabled = false;
  c.bottom.temperature_K = layer.t_sat_K;
  for (FluidBlock& b : c.blocks) b.temperature_K = layer.t_sat_K;
  c.threads = 1;
  FluidSolver s(c);
  CushionRun r;
  try {
    for (int k = 1; k <= steps; ++k) {
      s.step(s.max_dt());
      if (k == 1) r.first = largest_fluid_speed(s.particles());
    }
    r.last = largest_fluid_speed(s.particles());
  } catch (const FluidFailure& e) {
    r.failure = e.what();
  }
  return r;
}

}  // namespace

// Measured (600 steps of 3.04e-6 s, 1.8 ms, γ = 0.2): "equation_of_state" 2.8e-3 → 2.3e-10 m/s;
// "reference" 2.8e-3 m/s, 1.4e-2 at step 100, 1.1 m/s at step 200, and a particle leaves the
// domain at t = 0.63 ms (step 208). With the Stefan helper's γ = 0.05 both decay, to 5.9e-7
// ("reference") and 3.6e-9 m/s. Asserted: the default's largest speed falls at least 1e4-fold.
TEST(SteamCushion, WaterOnASteamLayerStaysAtRestWithTheDefaults) {
  ASSERT_EQ(FluidConfig{}.pressure.density_error, DensityError::equation_of_state);
  const CushionRun eos = steam_cushion(DensityError::equation_of_state, 600);
  const CushionRun reference = steam_cushion(DensityError::reference, 600);
  std::printf("steam cushion, 600 steps: equation_of_state |u|max %.2e -> %.2e m/s%s; reference %.2e -> %.2e m/s%s\n",
              eos.first, eos.last, eos.failure.empty() ? "" : (" (" + eos.failure + ")").c_str(), reference.first,
              reference.last, reference.failure.empty() ? "" : (" (" + reference.failure + ")").c_str());
  EXPECT_TRUE(eos.failure.empty()) << eos.failure;
  EXPECT_LT(eos.last, 1e-4 * eos.first);
}

// The fluid's stable step names the limit that sets it (FluidSolver::stable_step, method.md §7),
// and the step follows that limit's own scaling when its parameter changes: the viscous limit
// Δt ∝ 1/ν, the capillary limit Δt ∝ σ^(−1/2) (Brackbill et al. 1992), the convective Courant limit
// Δt ∝ 1/|u|, the gravity limit Δt ∝ |g|^(−1/2), and time_step.max_s itself. Not exercised: the
// MAFL Courant limit and the phase-change limit, which no set-up here makes binding (the interface's
// speed |ṁ″|/ρ_v is the liquid's, whose convective limit binds first).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "boilcht/fluid/fluid.hpp"
#include "static_bubble.hpp"
#include "stefan_problem.hpp"

using namespace boilcht::fluid;

namespace {

StableStep stable_step_of(const FluidConfig& c) { return FluidSolver(c).stable_step(); }

// The Stefan layer of stefan_problem.hpp (steam under water, Δr = 20 µm): the cross-phase
// viscous coefficient on the light vapour sets the step.
FluidConfig stefan_layer() {
  FluidConfig c = boilcht::fluid::testing::StefanVapourLayer(10.0).config(2.0e-5, 8, 5, 8, 3);
  c.threads = 1;
  return c;
}

// `limit` sets the step of c, and after `change` it sets a step half as long.
void expect_half_the_step(FluidConfig c, TimeStepLimit limit, const std::function<void(FluidConfig&)>& change) {
  const StableStep a = stable_step_of(c);
  EXPECT_EQ(a.limit, limit) << name_of(a.limit);
  change(c);
  const StableStep b = stable_step_of(c);
  EXPECT_EQ(b.limit, limit) << name_of(b.limit);
  EXPECT_NEAR(b.dt_s / a.dt_s, 0.5, 1e-12);
}

}  // namespace

TEST(TimeStepLimits, ViscousLimitOfTheSteamLayerScalesAsOneOverTheViscosity) {
  FluidConfig c = stefan_layer();
  EXPECT_EQ(stable_step_of(c).dt_s, FluidSolver(c).max_dt());
  expect_half_the_step(c, TimeStepLimit::viscous, [](FluidConfig& k) {
    k.liquid.viscosity_Pa_s *= 2.0;
    k.vapour.viscosity_Pa_s *= 2.0;
  });
  // A hundredth of the viscosity: the vapour's thermal diffusivity sets it instead.
  c.liquid.viscosity_Pa_s /= 100.0;
  c.vapour.viscosity_Pa_s /= 100.0;
  EXPECT_EQ(stable_step_of(c).limit, TimeStepLimit::thermal) << name_of(stable_step_of(c).limit);
}

TEST(TimeStepLimits, CapillaryLimitOfTheStaticBubbleScalesAsSigmaToTheMinusOneHalf) {
  FluidConfig c = boilcht::fluid::testing::static_bubble_config(1603.5, 10, Compatibility::mean_free);
  c.time_step.max_s = 1.0;
  expect_half_the_step(c, TimeStepLimit::capillary, [](FluidConfig& k) { k.surface_tension_N_m *= 4.0; });
}

TEST(TimeStepLimits, ConvectiveLimitScalesAsOneOverTheSpeedAndMaxStepCapsAll) {
  FluidConfig c = stefan_layer();
  for (FluidBlock& b : c.blocks) b.velocity_x_m_s = 2.0;  // a uniform stream along the periodic layer
  expect_half_the_step(c, TimeStepLimit::convective, [](FluidConfig& k) {
    for (FluidBlock& b : k.blocks) b.velocity_x_m_s = 4.0;
  });
  c.time_step.max_s = 0.25 * stable_step_of(c).dt_s;
  const StableStep m = stable_step_of(c);
  EXPECT_EQ(m.limit, TimeStepLimit::max_step);
  EXPECT_EQ(m.dt_s, c.time_step.max_s);
}

TEST(TimeStepLimits, GravityLimitOfARestingTankScalesAsGToTheMinusOneHalf) {
  FluidConfig c;
  const double dr = 5.0e-3;
  c.domain = {0.0, 0.0, 16 * dr, 32 * dr};
  c.bottom.present = c.left.present = c.right.present = true;
  c.blocks.push_back({{0.0, 0.0, 16 * dr, 16 * dr}, 293.15, 0.0, 0.0});
  c.spacing_m = dr;
  c.threads = 1;
  c.time_step.max_s = 1.0;
  expect_half_the_step(c, TimeStepLimit::gravity, [](FluidConfig& k) { k.gravity_y_m_s2 *= 4.0; });
}

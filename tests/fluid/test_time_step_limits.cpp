// The fluid's stable step names the limit that sets it (FluidSolver::stable_step, method.md §7),
// and the step follows that limit's own scaling when its parameter changes: the viscous limit
// Δt ∝ 1/ν, the capillary limit Δt ∝ σ^(−1/2) (Brackbill et al. 1992), the convective Courant limit
// Δt ∝ 1/|u|, the gravity limit Δt ∝ |g|^(−1/2), and time_step.max_s itself. Not exercised: the
// MAFL Courant limit and the phase-change limit, which no set-up here makes binding (the interface's
// speed |ṁ″|/ρ_v is the liquid's, whose convective limit binds first).
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace

TEST(TimeStepLimits, ViscousLimitOfTheSteamLayerScalesAsOneOverTheViscosity) {
  FluidConfig c = stefan_layer();
  const StableStep a = stable_step_of(c);
  EXPECT_EQ(a.limit, TimeStepLimit::viscous) << name_of(a.limit);
  EXPECT_EQ(a.dt_s, FluidSolver(c).max_dt());
  c.liquid.viscosity_Pa_s *= 2.0;
  c.vapour.viscosity_Pa_s *= 2.0;
  const StableStep b = stable_step_of(c);
  EXPECT_EQ(b.limit, TimeStepLimit::viscous);
  EXPECT_NEAR(b.dt_s / a.dt_s, 0.5, 1e-12);
  // A hundredth of the viscosity: the vapour's thermal diffusivity sets it instead.
  c.liquid.viscosity_Pa_s /= 200.0;
  c.vapour.viscosity_Pa_s /= 200.0;
  EXPECT_EQ(stable_step_of(c).limit, TimeStepLimit::thermal) << name_of(stable_step_of(c).limit);
}

TEST(TimeStepLimits, CapillaryLimitOfTheStaticBubbleScalesAsSigmaToTheMinusOneHalf) {
  FluidConfig c = boilcht::fluid::testing::static_bubble_config(1603.5, 10, Compatibility::mean_free);
  c.time_step.max_s = 1.0;
  const StableStep a = stable_step_of(c);
  EXPECT_EQ(a.limit, TimeStepLimit::capillary) << name_of(a.limit);
  c.surface_tension_N_m *= 4.0;
  const StableStep b = stable_step_of(c);
  EXPECT_EQ(b.limit, TimeStepLimit::capillary);
  EXPECT_NEAR(b.dt_s / a.dt_s, 0.5, 1e-12);
}

TEST(TimeStepLimits, ConvectiveLimitScalesAsOneOverTheSpeedAndMaxStepCapsAll) {
  FluidConfig c = stefan_layer();
  for (FluidBlock& b : c.blocks) b.velocity_x_m_s = 2.0;  // a uniform stream along the periodic layer
  const StableStep a = stable_step_of(c);
  EXPECT_EQ(a.limit, TimeStepLimit::convective) << name_of(a.limit);
  for (FluidBlock& b : c.blocks) b.velocity_x_m_s = 4.0;
  const StableStep b = stable_step_of(c);
  EXPECT_EQ(b.limit, TimeStepLimit::convective);
  EXPECT_NEAR(b.dt_s / a.dt_s, 0.5, 1e-12);
  c.time_step.max_s = 0.25 * b.dt_s;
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
  const StableStep a = stable_step_of(c);
  EXPECT_EQ(a.limit, TimeStepLimit::gravity) << name_of(a.limit);
  c.gravity_y_m_s2 *= 4.0;
  const StableStep b = stable_step_of(c);
  EXPECT_EQ(b.limit, TimeStepLimit::gravity);
  EXPECT_NEAR(b.dt_s / a.dt_s, 0.5, 1e-12);
}

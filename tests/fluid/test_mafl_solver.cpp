// FluidSolver with the MPS-MAFL phases (motion "eulerian" / "ale", ale_motion.hpp): lagrangian
// motion unchanged bit for bit, Eulerian points fixed, ALE rules, configuration checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "boilcht/fluid/fluid.hpp"
#include "lid_driven_cavity.hpp"
#include "periodic_channel.hpp"

using namespace boilcht::fluid;

namespace {

// A water column collapsing in a tank: free surface, walls, collisions, every Lagrangian phase.
FluidConfig column(Motion motion) {
  FluidConfig c;
  c.domain = {0.0, 0.0, 0.02, 0.02};
  c.bottom.present = c.left.present = c.right.present = true;
  c.blocks.push_back({{0.0, 0.0, 0.01, 0.01}, 293.15, 0.0, 0.0});
  c.spacing_m = 1.0e-3;
  c.motion = motion;
  return c;
}

void expect_same_state(const ParticleSet& a, const ParticleSet& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.y[i], b.y[i]) << i;
    ASSERT_EQ(a.u[i], b.u[i]) << i;
    ASSERT_EQ(a.v[i], b.v[i]) << i;
    ASSERT_EQ(a.pressure[i], b.pressure[i]) << i;
    ASSERT_EQ(a.temperature[i], b.temperature[i]) << i;
  }
}

}  // namespace

// "lagrangian" is the default, the ALE keys are ignored there and the new phases never run: the
// state after 60 steps is identical, bit for bit, to that of a solver built without the keys.
TEST(MaflSolver, LagrangianMotionIsBitForBitPureMps) {
  FluidConfig plain = column(Motion::lagrangian);
  FluidConfig keyed = plain;
  keyed.motion = Motion::lagrangian;
  keyed.ale.shift_coefficient = 0.3;
  keyed.ale.max_shift_ratio = 0.1;
  keyed.ale.max_courant = 0.9;
  plain.threads = keyed.threads = 1;
  FluidSolver a(plain), b(keyed);
  for (int k = 0; k < 60; ++k) {
    const double dt = a.max_dt();
    ASSERT_EQ(dt, b.max_dt());
    a.step(dt);
    b.step(dt);
  }
  expect_same_state(a.particles(), b.particles());
  EXPECT_EQ(b.last_step().max_courant, 0.0);
  EXPECT_TRUE(b.courant().empty());          // the convection phase never ran
  EXPECT_TRUE(b.displacement_x_m().empty());  // nor the re-configuration phase
}

// Eulerian motion: every fluid point is back at its initial position after each step (bit for bit),
// while the flow develops; the re-configuration shift is r^n − r^L = −Δt u^L and q = |u^L|Δt/Δr.
TEST(MaflSolver, EulerianPointsStayFixed) {
  const FluidConfig c = boilcht::fluid::testing::lid_driven_cavity(12, 100.0, Motion::eulerian);
  FluidSolver s(c);
  const ParticleSet p0 = s.particles();
  double qmax = 0.0;
  for (int k = 0; k < 40; ++k) {
    s.step(s.max_dt());
    qmax = std::max(qmax, s.last_step().max_courant);
  }
  const ParticleSet& p = s.particles();
  double umax = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.x[i], p0.x[i]) << i;
    ASSERT_EQ(p.y[i], p0.y[i]) << i;
    if (p.kind[i] == Kind::fluid) umax = std::max(umax, std::hypot(p.u[i], p.v[i]));
  }
  std::printf("Eulerian cavity, 40 steps: |u|max = %.3g U, max q = %.3f\n", umax / boilcht::fluid::testing::kCavityU, qmax);
  EXPECT_GT(umax, 0.1 * boilcht::fluid::testing::kCavityU);  // the lid has set the fluid moving
  EXPECT_GT(qmax, 0.0);
  EXPECT_LE(qmax, c.ale.max_courant);
  const auto dx = s.displacement_x_m(), q = s.courant();
  ASSERT_EQ(dx.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != Kind::fluid) {
      EXPECT_EQ(dx[i], 0.0);
      EXPECT_EQ(q[i], 0.0);
    }
}

// The convection phase's wall ghosts (FluidConfig::ale.wall_extension): a uniform stream U along
// the no-slip walls of a periodic channel, Eulerian points (every step remaps the whole field,
// q = UΔt/Δr), a viscosity so small that the viscous term's own wall friction is nil over the run
// (ν t/Δr² = 1e-7), γ = 0. With "slip" the reconstruction sees the uniform field on the ghosts too and
// must give it back, so the wall row keeps U; with "mirror" the ghosts carry the no-slip image
// −mU and every remap slows the wall row: the friction of the remap alone, which the ALE dam
// break showed (cases/README.md, [fluid.ale]).
namespace {
double wall_row_speed_after_remaps(WallExtension extension, int steps) {
  FluidConfig c = boilcht::fluid::testing::periodic_channel(1.0e-3, 16, 12);
  c.blocks.front().velocity_x_m_s = 0.1;
  c.liquid.viscosity_Pa_s = 1.0e-9;
  c.motion = Motion::eulerian;
  c.ale.wall_extension = extension;
  c.pressure.source_relaxation = 0.0;  // the γ term answers the fluid rows sliding past the wall rows (1e-4 of U here)
  c.threads = 1;
  FluidSolver s(c);
  for (int k = 0; k < steps; ++k) s.step(s.max_dt());
  const ParticleSet& p = s.particles();
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid && p.y[i] < c.spacing_m) {
      sum += p.u[i];
      ++n;
    }
  std::printf("uniform stream along no-slip walls, %s ghosts, %d Eulerian remaps: wall-row u/U = %.6f\n",
              std::string(name_of(extension)).c_str(), steps, sum / n / 0.1);
  return sum / n / 0.1;
}
}  // namespace

// Measured: "slip" 1.000000 (|u/U − 1| 1.4e-7 anywhere, the viscous term's), "mirror" 0.717.
TEST(MaflSolver, SlipWallExtensionRemapsAUniformStreamWithoutWallFriction) {
  EXPECT_NEAR(wall_row_speed_after_remaps(WallExtension::slip, 50), 1.0, 1e-6);
  EXPECT_LT(wall_row_speed_after_remaps(WallExtension::mirror, 50), 0.9);  // measured 0.717
}

// ALE motion: free-surface points stay Lagrangian (no shift), solids never move, and every point's
// convection Courant number respects the limit.
TEST(MaflSolver, AleKeepsFreeSurfaceLagrangianAndCapsTheShift) {
  FluidConfig c = column(Motion::ale);
  FluidSolver s(c);
  std::size_t surface = 0, shifted = 0;
  for (int k = 0; k < 40; ++k) {
    s.step(s.max_dt());
    const ParticleSet& p = s.particles();
    const auto dx = s.displacement_x_m(), dy = s.displacement_y_m(), q = s.courant();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double d = std::hypot(dx[i], dy[i]);
      if (p.kind[i] != Kind::fluid || p.free_surface[i]) {
        ASSERT_EQ(d, 0.0) << i;
        surface += p.kind[i] == Kind::fluid ? 1 : 0;
      } else if (d > 0.0) {
        ++shifted;
      }
      ASSERT_LE(q[i], c.ale.max_courant) << i;
    }
  }
  std::printf("ALE column, 40 steps: %zu free-surface point-steps, %zu shifted or fixed point-steps\n", surface,
              shifted);
  EXPECT_GT(surface, 0u);
  EXPECT_GT(shifted, 0u);
}

// The ALE band under the free surface (reconfiguration.cpp, touches_free_surface): a fluid point
// with a free-surface point within its number-density radius is not shifted, so the collapsing
// column keeps a Lagrangian band two rows deep under its surface. Both ends of such a pair stay
// at r^L, so the pair distance after the step is the one the re-configuration phase saw.
TEST(MaflSolver, AleHoldsTheBandUnderTheFreeSurfaceLagrangian) {
  {
    FluidConfig c = column(Motion::ale);
    c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;  // a child may land in the band
    FluidSolver s(c);
    std::size_t band = 0, band_shifted = 0;
    for (int k = 0; k < 40; ++k) {
      s.step(s.max_dt());
      const ParticleSet& p = s.particles();
      const auto dx = s.displacement_x_m(), dy = s.displacement_y_m();
      const double reach = 0.999 * c.re_number_density * c.spacing_m;
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::fluid || p.free_surface[i]) continue;
        bool next_to_surface = false;
        for (std::size_t j = 0; j < p.size() && !next_to_surface; ++j)
          next_to_surface = p.kind[j] == Kind::fluid && p.free_surface[j] &&
                            std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) < reach;
        if (!next_to_surface) continue;
        ++band;
        band_shifted += std::hypot(dx[i], dy[i]) > 0.0 ? 1 : 0;
      }
    }
    std::printf("ALE column, 40 steps: %zu band point-steps, %zu of them shifted\n", band, band_shifted);
    EXPECT_GT(band, 0u);
    EXPECT_EQ(band_shifted, 0u);
  }
}

TEST(MaflSolver, RejectsBadMotionConfiguration) {
  FluidConfig c = column(Motion::ale);
  c.ale.max_courant = 1.5;
  EXPECT_THROW(FluidSolver{c}, ConfigError);
  c.ale.max_courant = 0.5;
  c.ale.max_shift_ratio = 0.6;
  EXPECT_THROW(FluidSolver{c}, ConfigError);
  c.ale.max_shift_ratio = 0.2;
  EXPECT_NO_THROW(FluidSolver{c});
}

// The "ale" shift on a close pair: in a closed, full box at rest without gravity, one bulk point
// moved to 0.55 Δr from its right-hand neighbour; the phase-R shift of one step
// (displacement_x_m) must open the pair. The concentration gradient pushes the two apart (its
// r_ij/r² w_ij is largest toward the close neighbour); the gradient of the sampled n field, the
// former option, hardly saw the pair (both ends have nearly the same high n).
namespace {
struct PairShift {
  double opening;    // phase-R opening of the pair in one step, / Δr
  double speed_m_s;  // largest fluid speed after the step
};
// The set-up above; with velocity_x_m_s > 0 the box is periodic in x (free-slip bottom and top)
// and the whole fluid moves at that speed.
PairShift shift_of_the_pair(ShiftScaling shift_scaling, double shift_coefficient, double velocity_x_m_s) {
  FluidConfig c;
  c.domain = {0.0, 0.0, 0.012, 0.012};
  c.bottom.present = c.top.present = true;
  if (velocity_x_m_s > 0.0) {
    c.periodic_x = true;
    c.bottom.kind = c.top.kind = WallKind::free_slip;
  } else {
    c.left.present = c.right.present = true;
  }
  c.blocks.push_back({c.domain, 293.15, velocity_x_m_s, 0.0});
  c.spacing_m = 1.0e-3;
  c.gravity_y_m_s2 = 0.0;
  c.free_surface.detect = false;
  c.motion = Motion::ale;
  c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;
  c.ale.shift_scaling = shift_scaling;
  c.ale.shift_coefficient = shift_coefficient;
  c.threads = 1;
  FluidSolver s(c);
  FluidCheckpoint cp = s.checkpoint();
  ParticleSet& p = cp.particles;
  // The fluid point nearest the centre, and its neighbour to the right.
  std::size_t a = 0, b = 0;
  double best = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid && std::hypot(p.x[i] - 0.006, p.y[i] - 0.006) < best)
      best = std::hypot(p.x[i] - 0.006, p.y[i] - 0.006), a = i;
  best = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (i != a && p.kind[i] == Kind::fluid && std::abs(p.y[i] - p.y[a]) < 1e-9 && p.x[i] > p.x[a] &&
        p.x[i] - p.x[a] < best)
      best = p.x[i] - p.x[a], b = i;
  p.x[a] = p.x[b] - 0.55 * c.spacing_m;
  s.restore(cp);
  s.step(1.0e-4);
  return {(s.displacement_x_m()[b] - s.displacement_x_m()[a]) / c.spacing_m,
          largest_fluid_speed(s.particles())};
}
}  // namespace

TEST(MaflSolver, ConcentrationShiftOpensAClosePair) {
  const double conc = shift_of_the_pair(ShiftScaling::step, FluidConfig{}.ale.shift_coefficient, 0.0).opening;
  std::printf("phase-R opening of a pair at 0.55 dr in one step: %.4f dr\n", conc);
  EXPECT_GT(conc, 0.02);
}

// shift_scaling "flow" (δr = −C (U Δt) Δr G, U the step's largest fluid speed): the same close
// pair, Δt = 1e-4 s, Δr = 1 mm, in a fluid moving at 0.5 m/s (periodic in x, free-slip bottom and
// top). The flow-scaled shift must be the per-step one times (U Δt/Δr)(C_flow/C_step). U is read
// after the step (0.6295 m/s: the pair's repulsion adds to the 0.5), which is the speed phase R
// used to 1e-4 here. Measured: ratio 1.2591 against 1.2591. In the resting box the same reading
// gives 0.8237 against 0.8132 (U = 0.41 m/s, the pair's own repulsion, changed more by the
// convection), so it is not asserted. A fluid wholly at rest is not shifted:
// GradedCloud.*WithFlowScaledShift.
TEST(MaflSolver, FlowScaledShiftIsThePerStepShiftTimesTheFlowCourantNumber) {
  const double dt = 1.0e-4, dr = 1.0e-3, u = 0.5, c_step = FluidConfig{}.ale.shift_coefficient, c_flow = 1.0;
  const PairShift step = shift_of_the_pair(ShiftScaling::step, c_step, u);
  const PairShift flow = shift_of_the_pair(ShiftScaling::flow, c_flow, u);
  const double expected = flow.speed_m_s * dt / dr * c_flow / c_step;
  std::printf("pair opening, fluid at %.2f m/s: step %.5f dr, flow %.5f dr (ratio %.4f, expected %.4f from "
              "U = %.4f m/s)\n", u, step.opening, flow.opening, flow.opening / step.opening, expected,
              flow.speed_m_s);
  EXPECT_GT(step.opening, 0.02);
  EXPECT_NEAR(flow.opening / step.opening, expected, 0.005 * expected);
}

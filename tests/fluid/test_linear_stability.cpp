// Linear stability of the Lagrangian MPS step at rest, by power iteration on the real solver: from
// a resting state (an exact steady state, P hydrostatic or 0), restore it plus ε times the current
// direction (positions and Δt·velocities of the fluid particles), take one step, difference
// against the undisturbed step, normalise. CHOLMOD solves the pressure equation exactly, so the
// difference is the linear response and not the iterative solver's. Cases: water filling a
// closed 16 × 16 box (Δr = 5 mm, gravity off, no free surface), a 16 × 16 layer under gravity
// periodic in x over a bottom wall, and the same layer in a tank with side walls (both settled
// 0.3 s first), each at 1, ½ and ¼ of its largest time step.
//
// Measured (this file; 600 iterations, the velocity-part estimate of largest_amplification; the
// enabled cases with P^n in the state: closed box 0.99935 / 0.99967 / 0.99983, periodic layer ½, ¼
// 0.99982 / 0.99989, tank ¼ 0.99981; the table without it):
//   Δt fraction                      1         ½         ¼
//   the defaults (γ on the seed kernel's n* − n⁰ at 2.1 Δr, no first moment):
//     closed box                 1.01867   1.01877   1.01882
//     periodic layer             1.01988   1.02054   1.02092
//     tank                       1.01691   1.01778   1.01782
//   source_density = "divergence_potential" alone:
//     closed box                 0.99928   0.99964   0.99982
//     periodic layer             1.01041   1.00165   1.00001
//     tank                       1.01458   1.00543   0.99986
//   and first_moment = "hydrostatic" (the resting scheme, resting() below):
//     periodic layer             1.00096   0.99961   0.99992
//     tank                       1.01287   1.00067   0.99973
//   and, a temporary change not kept, gravity applied in the correction with the pressure
//   gradient instead of in the predictor (the pressure equation then sees the resting cloud,
//   not one shifted by gΔt² against the walls):
//     periodic layer             0.99967   0.99977   0.99996
//     tank                       1.01334   1.00104   0.99973
// The default γ source grows a 2Δr zig-zag of the columns (von Neumann 1.0227 at
// k = (0.78, 1.0) π/Δr, test_von_neumann.cpp) by the same factor per step at every Δt, so faster in
// time at a smaller Δt: its r = 2Δr shell enters n* with a weight of 0.009 but a slope w' of
// −0.18/Δr, so it answers grid-scale displacements that the divergence (weight w/r²: 0.002
// there) barely sees, with the opposite sign for some k. The divergence potential W of kernel.hpp
// (∂W/∂r = −w/r) makes the source's response to any displacement minus the divergence's own.
// Under gravity the pair Laplacian of the hydrostatic field on a displaced lattice is a spurious
// source unless its first moment is corrected. What remains in the tank is a mode of the
// free-surface particles of the third column from either wall sliding along the surface (0.6 of
// the eigenvector's norm; velocity 1.3 % of the displacement a step). It is no γ mode: with γ = 0
// it grows 1.044 / 1.014 / 1.0045 a step at 1 / ½ / ¼ of Δt (with the potential and gravity in
// the correction), and the γ term damps it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "sessile_bubble.hpp"
#include "static_bubble.hpp"
#include "stefan_problem.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double kSpacing = 5.0e-3, kSide = 16 * kSpacing;

// The resting scheme (cases/README.md, "Stability at rest"): the γ source on the divergence
// potential and the first-moment-corrected pressure Laplacian.
FluidConfig resting(FluidConfig c) {
  c.pressure.source_density = SourceDensity::divergence_potential;
  c.pressure.first_moment = FirstMoment::hydrostatic;
  return c;
}

// Water filling a closed kSide × kSide box at rest, gravity off, in the default scheme.
FluidConfig closed_box() {
  FluidConfig c;
  c.domain = {0.0, 0.0, kSide, kSide};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.free_surface.detect = false;
  c.gravity_y_m_s2 = 0.0;
  c.blocks.push_back({{0.0, 0.0, kSide, kSide}, 293.15, 0.0, 0.0});
  c.spacing_m = kSpacing;
  return c;
}

// A layer kSide wide and deep over a bottom wall, gravity on, free surface on top, periodic in x
// or (side_walls) in a tank: the resting state is hydrostatic, reached after settling. The
// resting scheme.
FluidConfig layer(bool side_walls) {
  FluidConfig c;
  c.domain = {0.0, 0.0, kSide, 2.0 * kSide};
  c.periodic_x = !side_walls;
  c.bottom.present = true;
  c.left.present = c.right.present = side_walls;
  c.blocks.push_back({{0.0, 0.0, kSide, kSide}, 293.15, 0.0, 0.0});
  c.spacing_m = kSpacing;
  return resting(c);
}
FluidConfig periodic_layer() { return layer(false); }
FluidConfig tank() { return layer(true); }

// The static bubble of test_static_bubble.cpp (R = 0.5 mm = 10 Δr in a closed 2 mm box, gravity
// off, "mean_free"), with density ratio `ratio` and surface tension `sigma`; the γ source's
// radius on the second shell, so that the lattice's own mode is gone; Δt that of the water–steam
// capillary limit in either case.
FluidConfig static_bubble(double ratio, double sigma, double dt_fraction = 1.0) {
  FluidConfig c = boilcht::fluid::testing::static_bubble_config(ratio, 10, Compatibility::mean_free);
  c.surface_tension_N_m = sigma;
  c.re_source_density = 2.0;
  c.time_step.max_s = 1.33e-5 * dt_fraction;  // the capillary limit of σ = 0.0589 N/m, with or without σ
  return c;
}

// The Stefan set-up of stefan_problem.hpp at rest: 5 rows of saturated steam on a bottom wall
// under 8 rows of saturated water, open at the top, periodic in x, 8 columns, Δr = 20 µm,
// gravity, surface tension and phase change off, everything at T_sat. The film-boiling
// configuration without its heat: a liquid column on a vapour cushion.
FluidConfig vapour_layer() {
  const boilcht::fluid::testing::StefanVapourLayer stefan(10.0);
  FluidConfig c = stefan.config(2.0e-5, 8, 5, 8, 3);
  c.phase_change.enabled = false;
  c.pressure.source_relaxation = FluidConfig{}.pressure.source_relaxation;
  c.bottom.temperature_K = stefan.t_sat_K;
  for (FluidBlock& b : c.blocks) b.temperature_K = stefan.t_sat_K;
  return c;
}

const char* label(const FluidConfig& c) {
  if (!c.top.present && c.blocks.size() > 1) return "vapour layer";
  if (c.blocks.size() > 1) return "two-phase box";
  if (c.periodic_x) return "periodic layer";
  return c.top.present ? "closed box" : "tank";
}

// Largest |eigenvalue| of the linearised step map at the state reached after settle_s, stepping
// at dt_fraction × max_dt throughout. The map acts on the fluid particles' positions, Δt·velocities
// and pressures (in metres: P Δt²/(ρΔr)): the compressibility term carries P^n into the next
// step's pressure equation, so a compressible phase's acoustic mode lives partly in P, and a
// harness that restores P unperturbed does not see it (the vapour layer below: 1.020 a step
// without P in the state, 1.047 with it, in the "reference" density-error form). Its neutral modes are defective: a divergence-free velocity persists and moves
// the particles on, ξ' = ξ + w (a Jordan block of eigenvalue 1), so the whole state's norm grows
// like the iteration count and its ratio tends to 1 + 1/iterations, not 1 (measured 1.0013 after
// 600 iterations on a neutral box). Every other eigenvalue λ has a velocity part, w = (1 − 1/λ)ξ,
// so the growth of the velocity part's norm estimates |λ| without that block; it is taken as the
// geometric mean over the last quarter of the iterations (complex pairs make single ratios swing).
double largest_amplification(FluidConfig c, int iterations, double settle_s = 0.0, double dt_fraction = 1.0) {
  c.threads = 1;
  c.pressure.solver = PressureSolver::cholmod;
  FluidSolver s(c);
  const double dt = dt_fraction * s.max_dt();
  for (long k = 0; k < static_cast<long>(std::ceil(settle_s / dt - 1e-9)); ++k) s.step(dt);
  const FluidCheckpoint rest = s.checkpoint();
  s.step(dt);
  const ParticleSet base = s.particles();
  std::vector<std::size_t> fluid;
  for (std::size_t i = 0; i < base.size(); ++i)
    if (base.kind[i] == Kind::fluid) fluid.push_back(i);
  constexpr std::size_t kPer = 5;  // x, y, Δt u, Δt v, P Δt²/(ρΔr)
  std::vector<double> d(kPer * fluid.size());
  auto pressure_scale = [&](std::size_t i) { return base.density[i] * c.spacing_m / (dt * dt); };
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (double& e : d) e = normal(rng);
  auto norms = [&] {  // of the whole state and of its velocity part
    double all = 0.0, vel = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
      all += d[k] * d[k];
      if (k % kPer == 2 || k % kPer == 3) vel += d[k] * d[k];
    }
    return std::pair{std::sqrt(all), std::sqrt(vel)};
  };
  auto normalise = [&] {
    const auto [all, vel] = norms();
    for (double& e : d) e /= all;
    return vel / all;  // the velocity part's norm after normalising
  };
  double velocity_before = normalise();
  const double eps = 1.0e-6 * c.spacing_m;
  double state_ratio = 0.0, log_velocity_growth = 0.0;
  const int averaged_from = iterations - iterations / 4;
  for (int it = 0; it < iterations; ++it) {
    FluidCheckpoint disturbed = rest;
    ParticleSet& p0 = disturbed.particles;
    for (std::size_t k = 0; k < fluid.size(); ++k) {
      const std::size_t i = fluid[k];
      p0.x[i] += eps * d[kPer * k];
      p0.y[i] += eps * d[kPer * k + 1];
      p0.u[i] += eps * d[kPer * k + 2] / dt;
      p0.v[i] += eps * d[kPer * k + 3] / dt;
      p0.pressure[i] += eps * d[kPer * k + 4] * pressure_scale(i);
    }
    s.restore(disturbed);
    s.step(dt);
    const ParticleSet& p = s.particles();
    for (std::size_t k = 0; k < fluid.size(); ++k) {
      const std::size_t i = fluid[k];
      d[kPer * k] = (p.x[i] - base.x[i]) / eps;
      d[kPer * k + 1] = (p.y[i] - base.y[i]) / eps;
      d[kPer * k + 2] = (p.u[i] - base.u[i]) * dt / eps;
      d[kPer * k + 3] = (p.v[i] - base.v[i]) * dt / eps;
      d[kPer * k + 4] = (p.pressure[i] - base.pressure[i]) / (eps * pressure_scale(i));
    }
    const auto [all, vel] = norms();
    state_ratio = all;
    if (it >= averaged_from) log_velocity_growth += std::log(vel / velocity_before);
    velocity_before = normalise();
  }
  const double lambda = std::exp(log_velocity_growth / (iterations - averaged_from));
  std::printf("%s at rest, dt %.3g x max_dt = %.2e s: largest amplification per step %.5f (velocity part; whole "
              "state %.5f), %d power iterations\n", label(c), dt_fraction, dt, lambda, state_ratio, iterations);
  return lambda;
}

}  // namespace

// The closed box in the resting scheme: neutral at every fraction of the time step.
TEST(LinearStability, ClosedBoxAtRestIsNeutral) {
  for (const double f : {1.0, 0.5, 0.25})
    EXPECT_LE(largest_amplification(resting(closed_box()), 600, 0.0, f), 1.0 + 1e-4) << f;
}

// The default scheme: NOT NEUTRAL (1.0187 a step at every fraction, the file comment), disabled.
TEST(LinearStability, DISABLED_ClosedBoxAtRestIsNeutralInTheDefaultScheme) {
  for (const double f : {1.0, 0.5, 0.25}) EXPECT_LE(largest_amplification(closed_box(), 600, 0.0, f), 1.0 + 1e-4) << f;
}

// The periodic layer in the resting scheme: neutral at ½ and ¼ of the time step.
TEST(LinearStability, PeriodicLayerAtRestIsNeutralAtHalfAndAQuarterOfTheTimeStep) {
  for (const double f : {0.5, 0.25}) EXPECT_LE(largest_amplification(periodic_layer(), 600, 0.3, f), 1.0 + 1e-4) << f;
}

// The tank in the resting scheme: neutral at ¼ of the time step.
TEST(LinearStability, TankAtRestIsNeutralAtAQuarterOfTheTimeStep) {
  EXPECT_LE(largest_amplification(tank(), 600, 0.3, 0.25), 1.0 + 1e-4);
}

// NOT PASSING at the full time step for the layer (1.00096) and at ½ and 1 for the tank (1.00067,
// 1.0129; the file comment), disabled.
TEST(LinearStability, DISABLED_LayersAtRestAreNeutralAtTheFullTimeStep) {
  EXPECT_LE(largest_amplification(periodic_layer(), 600, 0.3, 1.0), 1.0 + 1e-4);
  for (const double f : {1.0, 0.5}) EXPECT_LE(largest_amplification(tank(), 600, 0.3, f), 1.0 + 1e-4) << f;
}

// The resting bubble (above) is neutral without surface tension: two phases at rest, the γ mode
// off, nothing grows (measured 0.9983 at ratio 10, 300 iterations after settling 2 ms; 1.0024
// with the former whole-state estimate and the source's radius at 2.0).
TEST(LinearStability, StaticBubbleWithoutSurfaceTensionIsNeutral) {
  EXPECT_LE(largest_amplification(static_bubble(10.0, 0.0), 300, 0.002), 1.0 + 1e-4);
}

// With surface tension it is not. NOT PASSING, disabled (run with --gtest_also_run_disabled_tests).
// Measured: this test 1.0194 (with the source's radius at 2.0, the whole-state estimate). Scratch
// copies of this harness (300 iterations after settling 2 ms, R = 10 Δr, the settling one step
// longer):
//   ratio 1 / 10 / 1000: 1.029 / 1.021 / 1.017 per step at the capillary Δt (1.33e-5 s);
//   ratio 10 at ½ and ¼ of it: 1.0112 / 1.0064 — a growth rate in time, 1600–1900 1/s, not a
//   time-step limit: the space-discrete capillary jump has an unstable mode at rest (a radial
//   displacement of interface particles at 45° on the lattice disc, at ratio 1);
//   κ fixed at −1/R in the jump: 1.0025; σ = 0: 1.0024 (the test above); γ = 0: 1.021;
//   κ smoothing passes 0 / 4: 1.027 / 1.018; colour passes 1 / 3: 1.028 / 1.032; κ with the
//   Laplacian's radius 3.1 Δr: 1.015 (every variant a temporary code change, not kept).
// So the local κ's response to displacements of the particles feeds the mode: the jump σκ is
// no gradient of an interface energy, and nothing makes it restoring at the particle scale. On a
// flat interface the κ response to a sinusoidal displacement of the band has the right sign at
// every wavelength down to 3 Δr (scratch program; 2 Δr: −0.008 of the exact k²), so the mode
// needs the curved staircase of the disc. There κ is not uniform (κR from −0.6 to −1.8 on the
// band at R = 10 Δr), so the ghost differences P_j − J_ij − P_i are not zero at rest, and moving
// a particle changes the gradient operator that acts on them: the self-stiffness of the jump
// force on one particle (scratch, lattice disc, pressures P_l = 0, P_v = σ/R) is anti-restoring
// at some sites (radial dF/dr > 0 for the liquid particle at 0° and at 45°, and for the vapour
// particle at 20°; tangential at 45°) and restoring at others. Mapping κ from the particle's
// level set to the interface, κ/(1 + dκ) with d = (C̃ − ½)/|∇C̃|, before or after the smoothing,
// leaves 1.021 / 1.017 (temporary change, not kept). Smoothing κ harder removes the noise and the
// mode, but the physics with it: with the geometry on the 3.1 Δr radius and 4 / 6 / 8 smoothing
// passes the growth is 1.012 / 1.0033 / 1.0029 (rms of κR on the lattice circle of R = 16 Δr
// 0.065 / – / 0.022 against 0.443), and the mode-2 period of the oscillating drop comes out
// +8.5 / +9.5 / +12.5 % (+1.85 % now; tolerance 5 %); 8 passes on 2.1 Δr: 1.0069, +6.7 %.
// Viscosity hardly matters (liquid viscosity × 2 / × 4: 1.019 / 1.018). This mode is what grows
// in the 4000-step static bubble (test_static_bubble.cpp).
TEST(LinearStability, DISABLED_StaticBubbleAtRestIsNeutral) {
  EXPECT_LT(largest_amplification(static_bubble(10.0, 0.05891682234780747), 300, 0.002), 1.003);
}

// Issue #21, item 2: the static bubble with surface tension at ratio 10 and 1603.5, at 1, ½ and ¼
// of the capillary Δt, against the bound 1 + 1e-4. NOT PASSING, disabled (run with
// --gtest_also_run_disabled_tests; about 20–40 s each on one thread). Measured (300 iterations
// after settling 2 ms; the σ = 0 baseline of this harness reads 1.0024, so below ~1.003 it cannot
// tell neutral from weakly growing):
//                                     ratio 10: Δt ×1 / ×½ / ×¼   ratio 1603.5: ×1 / ×½ / ×¼
//   κ = −∇·n̂ (the default)             1.0194 / 1.0112 / 1.0064    1.0202 / 1.0069 / 1.0071
//   κ from a least-squares parabola    1.0203 / 1.0061 / 1.0044    1.0194 / 1.0078 / 1.0052
//   −∇·n̂, ALE (population off)                                     1.0095 / 1.0085 / 1.0063
//     (weighted over the band's interface points r − d n̂, d = (C̃ − ½)/|∇C̃|, within 3.1 Δr, two κ
//     passes; the same as a circle h = a + bs + c(s² + h²): 1.0185 at ratio 10; commit 2ab4692,
//     removed: it failed the contact-angle test, test_contact_angle.cpp)
//   the jump's κ frozen at its values in the rest state (temporary change): −∇·n̂ 1.0204 (ratio
//     1603.5), parabola 1.0157 (ratio 10); κR there: mean 0.996 / 0.992, rms deviation 0.085 /
//     0.125 over the 232 band particles
//   the jump on the band's mean κ, the deviation σ(κ − κ̄)∇C/ρ̄ as a force in the prediction
//     (temporary change): 1.0317 at ratio 10; blew up in the settling at 1603.5
// So the growth does not come from κ's response to the displacements (frozen κ grows as fast) but
// from its non-uniformity in the rest state: with κ fixed at −1/R (uniform) the jump is neutral
// (1.0025, above), with κ frozen non-uniform it is not — the ghost differences P_j − J_ij − P_i
// are then non-zero at rest and the displaced particles' gradient operator acts on them. A lattice
// disc's staircase makes any local κ non-uniform (rms of κR on lattice circles, R/Δr = 8 / 16 / 32:
// −∇·n̂ 0.09 / 0.44 / 1.10, the parabola fit 0.08 / 0.37 / 0.85), so a better local κ alone does not
// make the rest state neutral.
struct BubbleCase {
  double ratio, dt_fraction;
  Motion motion;
};
class StaticBubbleAmplification : public ::testing::TestWithParam<BubbleCase> {};

TEST_P(StaticBubbleAmplification, DISABLED_AtMostOnePlus1e4) {
  const BubbleCase b = GetParam();
  FluidConfig c = static_bubble(b.ratio, 0.05891682234780747, b.dt_fraction);
  c.motion = b.motion;
  if (b.motion == Motion::ale) c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;  // population off
  const double a = largest_amplification(c, 300, 0.002);
  std::printf("static bubble, ratio %g, %s, dt x %.2f: largest amplification %.5f\n", b.ratio,
              std::string(name_of(b.motion)).c_str(), b.dt_fraction, a);
  EXPECT_LE(a, 1.0001);
}

INSTANTIATE_TEST_SUITE_P(
    RatioAndTimeStep, StaticBubbleAmplification,
    ::testing::Values(BubbleCase{10.0, 1.0, Motion::lagrangian}, BubbleCase{10.0, 0.5, Motion::lagrangian},
                      BubbleCase{10.0, 0.25, Motion::lagrangian}, BubbleCase{1603.5, 1.0, Motion::lagrangian},
                      BubbleCase{1603.5, 0.5, Motion::lagrangian}, BubbleCase{1603.5, 0.25, Motion::lagrangian},
                      BubbleCase{1603.5, 1.0, Motion::ale}, BubbleCase{1603.5, 0.5, Motion::ale},
                      BubbleCase{1603.5, 0.25, Motion::ale}));

// Issue #21, item 1: the sessile bubble of test_contact_angle.cpp at 45°, ρ_l/ρ_v = 1603.5,
// R0/Δr = 10, settled 400 steps, at 1, ½ and ¼ of the capillary Δt. NOT PASSING, disabled.
// Measured (300 iterations): Δt × ½ 1.0036, × ¼ 1.0015 (with the imposed normal not turned by
// the curvature, surface_tension.hpp: × ½ 1.0034). At the full capillary Δt the run leaves the
// domain in the settling (t = 0.15 ms) in this harness, turned or not, though test_contact_angle
// runs the same scene through at that Δt; not explained (the harness solves with CHOLMOD).
class SessileBubbleAmplification : public ::testing::TestWithParam<double> {};

TEST_P(SessileBubbleAmplification, DISABLED_AtMostOnePlus1e4) {
  FluidConfig c = boilcht::fluid::testing::sessile_bubble_config(water::kSaturation1atm.vapour.density_kg_m3, 45.0,
                                                                   boilcht::fluid::testing::kSessileRadius_m / 10);
  c.time_step.max_s = 1.27e-5 * GetParam();
  const double a = largest_amplification(c, 300, 400 * 1.27e-5);
  std::printf("sessile bubble 45 deg, ratio 1603.5, dt x %.2f: largest amplification %.5f\n", GetParam(), a);
  EXPECT_LE(a, 1.0001);
}

INSTANTIATE_TEST_SUITE_P(TimeStep, SessileBubbleAmplification, ::testing::Values(1.0, 0.5, 0.25));

// The steam layer under water with an open top (vapour_layer above), run from rest: the start's
// imbalance (largest speed 2.8e-3 m/s after the first step) decays. With the γ term correcting
// (n* − n⁰)/n⁰ (the retired "reference" form, which read the vapour's compression by its own
// pressure as an error) the liquid column bounced on the vapour at its acoustic period (about 20
// steps: c_v = 472 m/s), growing about 1.05 a step, and a particle left within 300 steps. Asserted: the largest speed after 600 steps is below 1e-4 of that after the first
// (measured 2.3e-10 m/s, the largest displacement 2.6e-3 Δr) and no particle has moved by more than
// 0.01 Δr.
TEST(LinearStability, SteamLayerUnderAnOpenTopStaysAtRestWithTheEquationOfState) {
  FluidConfig c = vapour_layer();
  c.threads = 1;
  FluidSolver s(c);
  const ParticleSet start = s.particles();
  const double dt = s.max_dt();
  s.step(dt);
  const double first = largest_fluid_speed(s.particles());
  for (int k = 1; k < 600; ++k) s.step(dt);
  const ParticleSet& p = s.particles();
  double moved = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) moved = std::max(moved, std::hypot(p.x[i] - start.x[i], p.y[i] - start.y[i]));
  std::printf("steam layer under an open top, equation of state: largest speed %.2e m/s after 1 step, %.2e after 600; "
              "largest displacement %.2e dr\n", first, largest_fluid_speed(p), moved / c.spacing_m);
  EXPECT_LT(largest_fluid_speed(p), 1e-4 * first);
  EXPECT_LT(moved, 0.01 * c.spacing_m);
}

// The same layer in the power iteration (P^n in the state). NOT NEUTRAL, disabled. Measured (scratch
// copy of this harness, 300 / 600 iterations):
//                                         Δt ×1     ×½       ×¼
//   default                               1.020                      (the γ source's lattice mode)
//   source_density = divergence_potential
//                          300 iterations 0.998    0.996    0.990
//                          600 iterations 1.0011
// What remains with both is the free surface's: the water alone at this Δt, open top, 1.0023 with
// both options (1.022 in the default), a slow mode of the top row (velocity 0.3 % of its
// displacement a step); with a top wall instead (closed channel) 0.9993.
TEST(LinearStability, DISABLED_SteamLayerUnderAnOpenTopIsNeutral) {
  for (const double f : {1.0, 0.5, 0.25})
    EXPECT_LE(largest_amplification(vapour_layer(), 600, 0.0, f), 1.0 + 1e-4) << f;
}

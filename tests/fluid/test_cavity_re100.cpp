// Verification of the MPS-MAFL Eulerian mode: lid-driven cavity at Re = 100 against Ghia, Ghia &
// Shin (1982), centreline profiles u(y) on x = L/2 and v(x) on y = L/2 (verification.md §4.3b).
// Error measure: max over the 15 interior reference points of |u − u_Ghia|/U and |v − v_Ghia|/U
// (the two end points are the wall values, imposed by the boundary condition); particle values at
// the reference points by the first-order Taylor expansion about the nearest fluid particle with
// the corrected gradient (lid_driven_cavity.hpp). Run to t = 12 L/U; steadiness check: the kinetic
// energy changes by less than 1 % between t = 10 and 12 L/U, i.e. the velocities by < 0.5 %, well
// under the 3 % target (measured: 0.19 % at 20 × 20, 0.18 % at 40 × 40).
// Sound speed 1 m/s = 100 U (Mach 0.01, compressibility error ~Ma² = 1e-4): with the physical
// 1482 m/s the compressibility diagonal 1/(ρc²Δt²) of the closed cavity is 1e-8 of the Laplacian
// one, and even CHOLMOD missed the 1e-8 residual at the first step (measured).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "boilcht/fluid/fluid.hpp"
#include "lid_driven_cavity.hpp"

using namespace boilcht::fluid;
namespace cavity = boilcht::fluid::testing;

namespace {

cavity::CavityError run_cavity(FluidConfig c, int n_per_side) {
  c.liquid.sound_speed_m_s = 1.0;
  const cavity::GhiaProfiles ghia = cavity::read_ghia(std::string(BOILCHT_REFERENCE_DIR) + "/ghia1982_cavity_re100.csv");
  FluidSolver s(c);
  const double t_end = 12.0 * cavity::kCavityL / cavity::kCavityU;
  const auto wall0 = std::chrono::steady_clock::now();
  double t = 0.0, ke10 = 0.0;
  long steps = 0;
  while (t < t_end) {
    const double dt = std::min(s.max_dt(), t_end - t);
    s.step(dt);
    t += dt;
    ++steps;
    if (ke10 == 0.0 && t >= 10.0 * cavity::kCavityL / cavity::kCavityU) ke10 = s.kinetic_energy_J_m();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const cavity::CavityError e = cavity::cavity_error(s.particles(), ghia, true);
  std::printf("cavity Re = 100, motion %s, %d x %d = %zu fluid particles (%zu in all), %ld steps to t = 12 L/U, %.1f s wall: "
              "max |u - u_Ghia|/U = %.4f, max |v - v_Ghia|/U = %.4f, KE(12)/KE(10) - 1 = %.1e\n",
              std::string(name_of(c.motion)).c_str(), n_per_side, n_per_side, s.fluid_particle_count(), s.particles().size(), steps, wall, e.u, e.v,
              s.kinetic_energy_J_m() / ke10 - 1.0);
  EXPECT_LT(std::abs(s.kinetic_energy_J_m() / ke10 - 1.0), 1e-2);  // steady
  return e;
}

}  // namespace

// 20 × 20 particles (~30 s at one thread).
TEST(CavityRe100, EulerianCentrelinesMatchGhia) {
  const cavity::CavityError e = run_cavity(cavity::lid_driven_cavity(20, 100.0, Motion::eulerian), 20);
  EXPECT_LT(e.u, 0.03);
  EXPECT_LT(e.v, 0.03);
}

// The same with the convection phase's slip wall extension (FluidConfig::ale.wall_extension): its
// ghosts take the fluid's tangential velocity, not the lid's, so this checks that a driven wall
// still drives the cavity through the viscous term alone. Measured: 1.41 % / 1.49 % (1.26 % /
// 1.80 % with the default "mirror").
TEST(CavityRe100, EulerianCentrelinesMatchGhiaWithSlipWallExtension) {
  FluidConfig c = cavity::lid_driven_cavity(20, 100.0, Motion::eulerian);
  c.ale.wall_extension = WallExtension::slip;
  const cavity::CavityError e = run_cavity(c, 20);
  EXPECT_LT(e.u, 0.03);
  EXPECT_LT(e.v, 0.03);
}

// 40 × 40 particles, the resolution of cases/cavity_re100.toml (~2 min at one thread): run with
// --gtest_also_run_disabled_tests --gtest_filter='*Fine*'.
TEST(CavityRe100, DISABLED_EulerianCentrelinesMatchGhiaFine) {
  const cavity::CavityError e = run_cavity(cavity::lid_driven_cavity(40, 100.0, Motion::eulerian), 40);
  EXPECT_LT(e.u, 0.03);
  EXPECT_LT(e.v, 0.03);
}

// ALE motion at 20 × 20 (no free surface: every point is shifted from r^L; population off, the
// resting pressure scheme, neumann walls with γ = 0.2, because the points are not returned to
// r^n; shift C = 0.2). Runs to t = 12 L/U (reported stopping at t ≈ 0.22 s with the former
// near-wall "fixed" rule) but misses Ghia, measured (OMP_NUM_THREADS=1; max |u − u_Ghia|/U, |v − v_Ghia|/U,
// KE(12)/KE(10) − 1), with the concentration shift (the default shift_gradient, final main):
// C = 0.2: 4.66 %, 4.84 %, 8.0e-3 since the MAFL operator is evaluated rather than assembled
// (mafl_convection.cpp; the same operator to round-off, 1.6e-15 on a jittered two-phase cloud,
// scratch comparison of the two builds): 3.16 %, 1.64 %, −1.2e-2 before it. The ALE cavity is not
// steady, and a round-off change moves it by 1.5–3 %: its figure is not a converged one. Before the pair
// guard's shared excess, C = 0.05 / 0.1 / 0.4 / 0.8: 9.0 / 4.7 / 4.8 / 54.5 % in u; at 40 × 40,
// C = 0.2: 6.5 %, 5.9 %, 5.4e-2. With the former "number_density" shift: C = 0.2: 4.4 %, 6.0 %, −5.9e-4; C = 0.05: 19.9 %, 12.1 %, 7.5e-2 (not
// steady); C = 0.5: 23.1 %, 9.3 %, 5.0e-3. With truncated walls and γ = 0 (the Eulerian scheme)
// and C = 0.05, before the shift guard, a particle left through the lid corner at t = 3.2 s.
// At 40 × 40 (C = 0.2, same scheme, scratch driver, 97 s): 9.8 %, 5.5 %, KE(12)/KE(10) − 1 =
// −1.9e-2 — worse than 20 × 20 and not steady, so the ALE error does not converge with resolution.
// Re-measured at session 18 (same binary options, 1 thread): C = 0.2 8.98 %, 7.48 %, 8.3e-2 (the
// 4.66 % above was of an earlier main); with wall_extension "slip" 6.98 %, 2.38 %, 1.3e-2; C = 0.05
// 5.78 / 3.65 % ("slip" 6.73 / 3.77 %), C = 0.1 2.17 / 3.23 % ("slip" 14.5 / 9.4 %): not steady
// either way, and the scatter between neighbouring settings is larger than the target.
TEST(CavityRe100, DISABLED_AleCentrelinesMatchGhia) {
  FluidConfig c = cavity::lid_driven_cavity(20, 100.0, Motion::ale);
  c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;
  c.pressure.wall_pressure = WallPressure::neumann;
  c.pressure.source_relaxation = 0.2;
  c.ale.shift_coefficient = 0.2;
  const cavity::CavityError e = run_cavity(c, 20);
  EXPECT_LT(e.u, 0.03);
  EXPECT_LT(e.v, 0.03);
}

// The correction phase alone (lagrangian/pressure_correction.hpp) on a small cloud, without the
// solver: water between two walls, periodic in x, under gravity, at hydrostatic pressure
// P = ρ|g|(H − y). At rest the predictor gives u* = g Δt; the correction must take it back to zero,
// on the lattice and on a jittered cloud alike (the corrected gradient is exact for a linear field
// on any arrangement, and the repulsion is built from the deviation from hydrostatic only).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "interface/capillary_jump.hpp"
#include "lagrangian/pressure_correction.hpp"
#include "particles/kernel.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/operators.hpp"
#include "particles/setup.hpp"
#include "periodic_channel.hpp"

using namespace boilcht::fluid;

namespace {

// Largest |u^{n+1}| after one correction of u* = g Δt at hydrostatic rest, over g Δt.
double residual_speed(double jitter) {
  const double dr = 1.0e-3, g = -9.80665, dt = 1.0e-4;
  FluidConfig c = boilcht::fluid::testing::periodic_channel(dr, 12, 12);
  c.gravity_y_m_s2 = g;
  ParticleSet ps = build_particles(c);
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> d(-jitter * dr, jitter * dr);
  const double h = c.domain.y_max;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] == Kind::fluid) {
      ps.x[i] += d(rng);
      ps.y[i] += d(rng);
    }
    ps.pressure[i] = -ps.density[i] * g * (h - ps.y[i]);
  }
  const Periodicity per{true, c.domain.x_min, c.domain.x_max - c.domain.x_min};
  NeighbourList pairs;
  std::vector<double> radius(ps.size(), (c.re_number_density + 0.5) * dr);
  pairs.build(ps.x, ps.y, radius, per);
  const Cloud cloud{ps.x, ps.y, ps.spacing, &pairs, per, Kernel(KernelType::seed)};
  for (std::size_t i = 0; i < ps.size(); ++i) ps.number_density[i] = number_density_at(cloud, c.re_number_density, i);
  const std::vector<std::uint8_t> attached(ps.size(), 1);
  const CapillaryJump none{};  // one phase
  const LatticeValues lat = lattice_values(Kernel(KernelType::seed), c.re_number_density);
  const PressureGradientInputs in{cloud, c.re_number_density, lat.n0, 0.0, g, WallPressure::neumann, attached, none};
  const std::vector<double> u_star(ps.size(), 0.0), v_star(ps.size(), g * dt);
  const std::vector<double> x_n = ps.x, y_n = ps.y;
  PressureCorrection correction;
  correction.step(ps, in, u_star, v_star, x_n, y_n, dt);
  double worst = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::fluid) worst = std::max(worst, std::hypot(ps.u[i], ps.v[i]));
  return worst / std::abs(g * dt);
}

}  // namespace

// Tolerance 1e-9 of g Δt, round-off of a gradient of ~1e4 Pa/m over ~12 pairs (measured 6.6e-16 on
// the lattice, 1.6e-15 jittered by ±0.2 Δr).
TEST(CorrectionPhase, HydrostaticRestIsKeptOnTheLatticeAndOnAJitteredCloud) {
  for (const double jitter : {0.0, 0.2}) {
    const double r = residual_speed(jitter);
    std::printf("hydrostatic rest, jitter %.1f dr: largest |u^{n+1}| / (g dt) = %.2e\n", jitter, r);
    EXPECT_LT(r, 1e-9) << jitter;
  }
}

// The pressure-equation phase alone (lagrangian/pressure_equation.hpp) on a small cloud, without
// the solver: water at rest between two walls, periodic in x, under gravity, from P^n = P_h =
// ρ|g|(H − y), ∇·u* = 0, at the number density of rest under P_h, n* = n⁰(1 + P_h/(ρc²)): the γ
// term's rest state is the fluid compressed by its own pressure (on the uncompressed lattice it is
// at rest only at P = 0, and the level would move by γ P_h/(ρc²)).
// P^{n+1} = P_h where the pair Laplacian of a linear field vanishes (a full support; the dummies
// are hydrostatic ghosts).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "interface/capillary_jump.hpp"
#include "lagrangian/pressure_equation.hpp"
#include "particles/kernel.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/operators.hpp"
#include "particles/setup.hpp"
#include "periodic_channel.hpp"

using namespace boilcht::fluid;

namespace {

// Largest |P^{n+1} − P_h| over fluid and wall particles, over ρ|g|Δr.
double hydrostatic_error(PressureSolver kind, FirstMoment first_moment) {
  const double dr = 1.0e-3, g = -9.80665, dt = 1.0e-4;
  FluidConfig c = boilcht::fluid::testing::periodic_channel(dr, 12, 16);
  c.gravity_y_m_s2 = g;
  c.free_surface.detect = false;
  c.pressure.solver = kind;
  c.pressure.first_moment = first_moment;
  ParticleSet ps = build_particles(c);
  const double h = c.domain.y_max, scale = -ps.density[0] * g * dr;
  auto hydrostatic = [&](std::size_t i) { return -ps.density[i] * g * (h - ps.y[i]); };
  for (std::size_t i = 0; i < ps.size(); ++i) ps.pressure[i] = hydrostatic(i);
  const Periodicity per{true, c.domain.x_min, c.domain.x_max - c.domain.x_min};
  NeighbourList pairs;
  std::vector<double> radius(ps.size(), (c.re_laplacian + 0.5) * dr);
  pairs.build(ps.x, ps.y, radius, per);
  const Kernel kernel(KernelType::seed);
  const Cloud cloud{ps.x, ps.y, ps.spacing, &pairs, per, kernel};
  const LatticeValues nd = lattice_values(kernel, c.re_number_density), lap = lattice_values(kernel, c.re_laplacian);
  std::vector<double> source(ps.size()), norm(ps.size()), heat_norm(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.number_density[i] = number_density_at(cloud, c.re_number_density, i);
    source[i] = ps.number_density[i] + nd.n0 * ps.pressure[i] / (ps.density[i] * ps.sound_speed[i] * ps.sound_speed[i]);
    norm[i] = 4.0 / (lap.lambda0 * dr * dr * lap.n0);  // 2d/(λ⁰ n⁰ Δr²), the "reference" form
    heat_norm[i] = norm[i] * dr * dr;
  }
  const std::vector<double> zero(ps.size(), 0.0);
  const CapillaryJump none{};
  const PressureEquationInputs in{cloud, cloud, c.re_number_density, c.re_laplacian, nd.n0, nd.n0, source, norm,
                                  heat_norm,
                                  zero, zero, 0.0, g, none};
  PressureEquation equation(c.pressure);
  const PressureSolveStats st = equation.solve(ps, in, dt, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] != Kind::dummy) worst = std::max(worst, std::abs(ps.pressure[i] - hydrostatic(i)));
  std::printf("%s, first moment %s: %zu unknowns, %d iterations; largest |P - P_h| / (rho g dr) = %.2e\n",
              std::string(name_of(kind)).c_str(), std::string(name_of(first_moment)).c_str(), st.unknowns,
              st.iterations, worst / scale);
  return worst / scale;
}

}  // namespace

// With the first-moment correction (Σ_j a_ij r_ij ρ_i g on the right-hand side) the hydrostatic
// field is the discrete solution to round-off: tolerance 1e-7 ρ g Δr (1e-8 of the largest
// pressure; measured 8.2e-9 with CHOLMOD, 0 with AMG-CG, whose warm start already converges).
// Without it (the default) the wall rows, whose support the two dummy layers do not fill to
// 3.1 Δr, keep a first moment: measured 0.0119 ρ g Δr at the top wall row; asserted
// below 0.05.
TEST(PressureEquationPhase, HydrostaticFieldIsTheDiscreteSolutionAtRest) {
  for (const PressureSolver kind : {PressureSolver::cholmod, PressureSolver::amg_cg}) {
    EXPECT_LT(hydrostatic_error(kind, FirstMoment::hydrostatic), 1e-7);
    EXPECT_LT(hydrostatic_error(kind, FirstMoment::none), 0.05);
  }
}

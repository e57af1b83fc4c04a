// FluidSolver, free-surface detection: the particles at P = 0, and the attachment of the fluid
// particles.
#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// ---- Phase: free surface (number density + neighbour distribution), P = 0 there ------------
void FluidSolver::Impl::detect_free_surface() {
  const std::size_t n = ps.size();
  std::size_t count = 0;
  const Cloud c = nd_cloud();  // at the positions of the number density
  const double n0 = lat_nd.n0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < n; ++i) {
    bool s = false;
    if (cfg.free_surface.detect && ps.kind[i] == Kind::fluid) {
      const double nd = ps.number_density[i];
      // Deficient AND one-sided, or nearly isolated, or strongly one-sided.
      s = (nd < cfg.free_surface.beta * n0 && asym[i] > cfg.free_surface.asymmetry_min) ||
          nd < cfg.free_surface.beta_isolated * n0 || asym[i] > cfg.free_surface.asymmetry;
    }
    ps.free_surface[i] = s ? 1 : 0;
    count += s ? 1 : 0;
  }
  // Attachment of the fluid particles and the wall particles' flags, after the fluid flags they
  // read.
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] == Kind::fluid) {
      bool a = !ps.free_surface[i];
      for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
        a = a || (ps.kind[p.j] == Kind::fluid && !ps.free_surface[p.j]);
      });
      attached[i] = a ? 1 : 0;
    }
    if (!cfg.free_surface.detect || ps.kind[i] != Kind::wall) continue;
    bool s = ps.number_density[i] < cfg.free_surface.beta * n0;
    if (cfg.pressure.wall_pressure == WallPressure::neumann) {
      // P = 0 also on a wall particle that no liquid below the surface touches: dry, or touched
      // only by free-surface particles (a splash particle sliding along a dry wall made it
      // "wet", and its solve with hydrostatic ghosts gave P ≈ −400 Pa that sucked the particle
      // through the wall, dam break a/Δr = 10, t = 0.11 s, measured).
      bool wet = false;
      for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
        wet = wet || (ps.kind[p.j] == Kind::fluid && !ps.free_surface[p.j]);
      });
      s = s || !wet;
    }
    ps.free_surface[i] = s ? 1 : 0;
    count += s ? 1 : 0;
  }
  stats.free_surface_particles = count;
}

}  // namespace boilcht::fluid

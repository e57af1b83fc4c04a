// FluidSolver, the neighbour phases of the step: the cell-linked list at r^n, and its refresh at
// r* when the predictor moved the points beyond the skin.
#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// ---- Phase: neighbour search (cell-linked list, rebuilt each step) -------------------------
// Skipped when the points have not moved since the last build (Eulerian motion returns them to
// r^n every step): the list would be the same.
void FluidSolver::Impl::search() {
  const double t0 = now();
  if (built_x == ps.x && built_y == ps.y) return;
  neighbours.build(ps.x, ps.y, search_radius, periodicity);
  built_x = ps.x;
  built_y = ps.y;
  stats.t_neighbours += now() - t0;
}

// Re-search if the predictor moved particles by more than a quarter of the skin (pairs within
// r_e,ij at r* might otherwise be missing from the list built at r^n).
void FluidSolver::Impl::refresh_neighbours_if_needed(double dt) {
  double dmax = 0.0;
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static) reduction(max : dmax)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    dmax = std::max(dmax, dt * std::hypot(u_star[i], v_star[i]) / ps.spacing[i]);
  }
  stats.neighbours_refreshed = 2.0 * dmax >= skin_ratio;
  if (stats.neighbours_refreshed) search();
}

}  // namespace boilcht::fluid

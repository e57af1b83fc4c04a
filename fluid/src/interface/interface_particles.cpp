// FluidSolver, interface detection: fluid particles next to the other phase.
#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// ---- Phase: interface particles (method.md §4): fluid particles with a fluid neighbour of the
//      other phase inside the number-density radius ------------------------------------------
void FluidSolver::Impl::detect_interface() {
  if (!two_phase) return;
  const Cloud c = cloud(nd_pairs);  // at the positions of the number density
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    bool other = false;
    if (ps.kind[i] == Kind::fluid)
      for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
        other = other || (ps.kind[p.j] == Kind::fluid && ps.phase[p.j] != ps.phase[i]);
      });
    ps.interface[i] = other ? 1 : 0;
  }
}

}  // namespace boilcht::fluid

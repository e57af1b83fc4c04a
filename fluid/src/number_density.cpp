// FluidSolver, number density (eq. 7), λ (eq. 10) and the Laplacian normalisation of each particle.
#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// ---- Phase: number density (eq. 7), λ (eq. 10), Laplacian normalisation 2d/(λ n) --------------
void FluidSolver::Impl::compute_number_density() {
  const double t0 = now();
  const Cloud c = cloud();
  const std::size_t n = ps.size();
  const bool local = cfg.laplacian_normalisation == "local";
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double nd = 0.0, ax = 0.0, ay = 0.0;
    for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
      nd += p.w;
      ax += p.dx * p.w;
      ay += p.dy * p.w;
    });
    ps.number_density[i] = nd;
    asym[i] = std::sqrt(ax * ax + ay * ay) / (lat_nd.n0 * ps.spacing[i]);
    double nl = 0.0, num = 0.0;
    for_each_pair(c, k_lap, i, all_neighbours, [&](const Pair& p) {
      nl += p.w;
      num += p.r2 * p.w;
    });
    n_lap[i] = nl;
    lam[i] = nl > 0.0 ? num / nl : 0.0;
    const double dr2 = ps.spacing[i] * ps.spacing[i];
    if (local && ps.kind[i] != Kind::dummy && nl > 0.0 && lam[i] > 0.0)
      norm[i] = 2.0 * kDim / (lam[i] * nl);
    else
      norm[i] = 2.0 * kDim / (lat_lap.lambda0 * dr2 * lat_lap.n0);
    heat_norm[i] = norm[i] * dr2;  // volume-weighted: pair heat flows stay antisymmetric
  }
  stats.t_operators += now() - t0;
}

}  // namespace boilcht::fluid

// FluidSolver, end-of-step check of the particle state.
#include <algorithm>
#include <cmath>

#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// ---- Check: NaN, particle outside the domain --------------------------------------------
void FluidSolver::Impl::check_state() const {
  const std::size_t n = ps.size();
  const Rect& d = cfg.domain;
  std::ptrdiff_t bad = -1;
  int reason = 0;
#pragma omp parallel for schedule(static) reduction(max : bad)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    const bool finite = std::isfinite(ps.x[i]) && std::isfinite(ps.y[i]) && std::isfinite(ps.u[i]) &&
                        std::isfinite(ps.v[i]) && std::isfinite(ps.pressure[i]) &&
                        std::isfinite(ps.temperature[i]);
    if (!finite) bad = std::max(bad, static_cast<std::ptrdiff_t>(i));
  }
  if (bad >= 0) reason = 1;
  if (reason == 0) {
#pragma omp parallel for schedule(static) reduction(max : bad)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      const double m = 0.5 * ps.spacing[i];
      const bool out = ps.y[i] < d.y_min - m || ps.y[i] > d.y_max + m ||
                       (!cfg.periodic_x && (ps.x[i] < d.x_min - m || ps.x[i] > d.x_max + m));
      if (out) bad = std::max(bad, static_cast<std::ptrdiff_t>(i));
    }
    if (bad >= 0) reason = 2;
  }
  if (reason == 0) return;
  const auto b = static_cast<std::size_t>(bad);
  throw FluidFailure(reason == 1 ? "non-finite value" : "particle left the domain", bad, ps.x[b],
                     ps.y[b], time);
}

}  // namespace boilcht::fluid

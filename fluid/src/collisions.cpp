// FluidSolver, collisions of approaching particle pairs (Koshizuka).
#include <cmath>

#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// ---- Phase: collision (Koshizuka): approaching pairs closer than α Δr exchange the normal
//      relative velocity with restitution e (equal masses; walls are immovable). -------------
void FluidSolver::Impl::collide(double dt) {
  if (cfg.collision_distance_ratio <= 0.0) return;
  const double t0 = now();
  const std::size_t n = ps.size();
  const double e = cfg.collision_restitution;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    du[i] = dv[i] = 0.0;
    if (ps.kind[i] != Kind::fluid) continue;
    const double lim = cfg.collision_distance_ratio * ps.spacing[i];
    for (const auto jj : neighbours.of(i)) {
      const auto j = static_cast<std::size_t>(jj);
      const double dx = periodicity.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= lim * lim || r2 <= 0.0) continue;
      const double r = std::sqrt(r2);
      const double vn = ((ps.u[i] - ps.u[j]) * dx + (ps.v[i] - ps.v[j]) * dy) / r;  // > 0: approaching
      if (vn <= 0.0) continue;
      // Momentum-conserving share m_j/(m_i + m_j) (½ within a phase; walls are immovable).
      const double mi = ps.density[i] * ps.spacing[i] * ps.spacing[i];
      const double mj = ps.density[j] * ps.spacing[j] * ps.spacing[j];
      const double f = is_solid(j) ? (1.0 + e) : (1.0 + e) * (mj / (mi + mj));
      du[i] -= f * vn * dx / r;
      dv[i] -= f * vn * dy / r;
    }
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    ps.u[i] += du[i];
    ps.v[i] += dv[i];
    ps.x[i] = periodicity.wrap(ps.x[i] + dt * du[i]);
    ps.y[i] += dt * dv[i];
  }
  stats.t_operators += now() - t0;
}

}  // namespace boilcht::fluid

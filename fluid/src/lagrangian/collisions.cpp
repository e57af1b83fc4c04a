// The collision phase (lagrangian/collisions.hpp).
#include "lagrangian/collisions.hpp"

#include <cmath>

namespace boilcht::fluid {

void Collisions::step(ParticleSet& ps, const NeighbourList& neighbours, const Periodicity& periodicity,
                      const FluidConfig& cfg, double dt) {
  const bool pairs = cfg.collision.distance_ratio > 0.0;  // 0: no pair collisions, walls still rebound
  const std::size_t n = ps.size();
  const double e = cfg.collision.restitution;
  du_.resize(n);
  dv_.resize(n);
  auto& du = du_;
  auto& dv = dv_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    du[i] = dv[i] = 0.0;
    if (!pairs || ps.kind[i] != Kind::fluid) continue;
    for (const auto jj : neighbours.of(i)) {
      const auto j = static_cast<std::size_t>(jj);
      // α times the pair's mean spacing: the same limit seen from either side, so that both
      // take their share of a pair's impulse when the sizes differ ("ale" population).
      const double lim = cfg.collision.distance_ratio * (0.5 * (ps.spacing[i] + ps.spacing[j]));
      const double dx = periodicity.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= lim * lim || r2 <= 0.0) continue;
      const double r = std::sqrt(r2);
      const double vn = ((ps.u[i] - ps.u[j]) * dx + (ps.v[i] - ps.v[j]) * dy) / r;  // > 0: approaching
      if (vn <= 0.0) continue;
      // Momentum-conserving share m_j/(m_i + m_j) (½ within a phase; walls are immovable).
      const double mi = ps.mass[i], mj = ps.mass[j];
      const double f = ps.kind[j] != Kind::fluid ? (1.0 + e) : (1.0 + e) * (mj / (mi + mj));
      du[i] -= f * vn * dx / r;
      dv[i] -= f * vn * dy / r;
    }
  }
  // The wall surface (the domain's side, Δr/2 before the wall layer) as the limit of the pair
  // collision with a wall particle right opposite: a particle beyond it and still moving out
  // rebounds with e. Needed where the pairs miss: between two wall particles the nearest one is
  // 0.5 Δr away exactly at the wall layer, so the surge tip of the a/Δr = 80 dam break (2 m/s,
  // a free-surface particle with P = 0) passed between them and through the dummies (T = 2.95).
  const Rect& d = cfg.domain;
  const bool left = cfg.left.present, right = cfg.right.present, bottom = cfg.bottom.present, top = cfg.top.present;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    double u = ps.u[i] + du[i], v = ps.v[i] + dv[i];
    if ((left && ps.x[i] < d.x_min && u < 0.0) || (right && ps.x[i] > d.x_max && u > 0.0)) {
      du[i] -= (1.0 + e) * u;
      u = -e * u;
    }
    if ((bottom && ps.y[i] < d.y_min && v < 0.0) || (top && ps.y[i] > d.y_max && v > 0.0)) {
      dv[i] -= (1.0 + e) * v;
      v = -e * v;
    }
    ps.u[i] = u;
    ps.v[i] = v;
    ps.x[i] = periodicity.wrap(ps.x[i] + dt * du[i]);
    ps.y[i] += dt * dv[i];
  }
}

}  // namespace boilcht::fluid

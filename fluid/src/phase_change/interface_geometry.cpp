// The interface normals (phase_change/interface_geometry.hpp).
#include "phase_change/interface_geometry.hpp"

#include <limits>

namespace boilcht::fluid {

void InterfaceNormals::compute(const ParticleSet& ps, const Cloud& lap, double k_lap, double spacing) {
  const std::size_t n = ps.size();
  nx.assign(n, 0.0);
  ny.assign(n, 0.0);
  near.assign(n, 0);
  depth.assign(n, 0.0);
  front.assign(n, -1);
  back.assign(n, -0.5 * spacing);
  auto fluid = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
  auto colour = [&](std::size_t j) { return ps.phase[j] == Phase::liquid ? 1.0 : 0.0; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    bool other = false;
    double sx = 0.0, sy = 0.0;  // Σ of the pair directions to the other phase: the fallback
    for_each_pair(lap, k_lap, i, fluid, [&](const Pair& p) {
      if (ps.phase[p.j] == ps.phase[i]) return;
      other = true;
      const double s = ps.phase[i] == Phase::vapour ? 1.0 : -1.0;
      sx += s * p.dx / std::sqrt(p.r2);
      sy += s * p.dy / std::sqrt(p.r2);
    });
    if (!other) continue;
    near[i] = 1;
    double gx = 0.0, gy = 0.0;
    if (!corrected_gradient_at(lap, k_lap, i, colour(i), fluid, colour, gx, gy) || !(std::hypot(gx, gy) > 0.0)) {
      gx = sx;
      gy = sy;
    }
    const double g = std::hypot(gx, gy);
    if (g > 0.0) {
      nx[i] = gx / g;
      ny[i] = gy / g;
    }
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!near[i] || ps.phase[i] != Phase::liquid) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for_each_pair(lap, k_lap, i, fluid, [&](const Pair& p) {
      if (ps.phase[p.j] == Phase::liquid || p.r2 >= nearest) return;
      nearest = p.r2;
      front[i] = static_cast<std::ptrdiff_t>(p.j);
    });
  }
  is_front.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (front[i] >= 0) is_front[static_cast<std::size_t>(front[i])] = 1;
  const auto area = [&](std::size_t j) { return ps.mass[j] / ps.density[j]; };
  // The back of a front's cell: the front of the cell of the vapour particle right behind it
  // along its normal (that one at its cell's centre), else half the spacing Δr₀ behind it.
#pragma omp parallel for schedule(static)
  for (std::size_t f = 0; f < n; ++f) {
    if (!is_front[f]) continue;
    bool behind = false;
    double b = 0.0;
    for_each_pair(lap, k_lap, f, fluid, [&](const Pair& p) {
      if (ps.phase[p.j] != Phase::vapour) return;
      const double along = p.dx * nx[f] + p.dy * ny[f], across = std::abs(p.dx * ny[f] - p.dy * nx[f]);
      const double sj = std::sqrt(area(p.j));
      if (along < -0.5 * sj && across < 0.5 * sj && (!behind || along + 0.5 * sj > b)) {
        behind = true;
        b = along + 0.5 * sj;
      }
    });
    if (behind) back[f] = b;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (front[i] < 0) continue;
    const auto f = static_cast<std::size_t>(front[i]);
    const double dx = lap.periodicity.dx(ps.x[i], ps.x[f]), dy = ps.y[f] - ps.y[i];
    double mx = nx[i] + nx[f], my = ny[i] + ny[f];
    const double m = std::hypot(mx, my);
    const double h = m > 0.0 ? std::abs(dx * mx + dy * my) / m : std::hypot(dx, dy);
    const double ahead = back[f] + area(f) / ps.spacing[i];  // the interface, from f
    depth[i] = std::max(h - ahead, kInterfaceFractionMin * h);
  }
}

}  // namespace boilcht::fluid

// The interface normals (phase_change/interface_geometry.hpp).
#include "phase_change/interface_geometry.hpp"

#include <limits>

namespace boilcht::fluid {

void InterfaceNormals::compute(const ParticleSet& ps, const Cloud& lap, double k_lap) {
  const std::size_t n = ps.size();
  nx.assign(n, 0.0);
  ny.assign(n, 0.0);
  near.assign(n, 0);
  depth.assign(n, 0.0);
  front.assign(n, -1);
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
    double nearest = std::numeric_limits<double>::infinity(), h = 0.0;
    std::size_t f = i;
    for_each_pair(lap, k_lap, i, fluid, [&](const Pair& p) {
      if (ps.phase[p.j] == Phase::liquid || p.r2 >= nearest) return;
      nearest = p.r2;
      f = p.j;
      double mx = nx[i] + nx[p.j], my = ny[i] + ny[p.j];
      const double m = std::hypot(mx, my);
      h = m > 0.0 ? std::abs(p.dx * mx + p.dy * my) / m : std::sqrt(p.r2);
    });
    const double s = ps.spacing[i];
    const double ahead = 0.5 * ps.mass[f] / (ps.density[f] * s);  // of the front particle
    depth[i] = std::max(h - ahead, kInterfaceFractionMin * h);
    front[i] = static_cast<std::ptrdiff_t>(f);
  }
}

}  // namespace boilcht::fluid

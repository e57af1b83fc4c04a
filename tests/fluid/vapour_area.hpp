// Test support: the bubble's area as the vapour particles' Voronoi area. Parameter-free, exactly
// the particle count × Δr² on the lattice, and it grows when the vapour particles move apart
// (the particle count × Δr² cannot change without phase change).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "boilcht/fluid/fluid.hpp"

namespace boilcht::fluid::testing {

// Area of the vapour particles' Voronoi cells (each point of a grid of spacing Δr/8 over the
// bubble's bounding box ± 3 Δr belongs to its nearest fluid particle): parameter-free, exactly
// the particle count × Δr² on the lattice, and it grows when the vapour particles move apart.
inline double vapour_voronoi_area(const ParticleSet& p, double dr) {
  double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid && p.phase[i] == Phase::vapour)
      x0 = std::min(x0, p.x[i]), x1 = std::max(x1, p.x[i]), y0 = std::min(y0, p.y[i]), y1 = std::max(y1, p.y[i]);
  const double pad = 3.0 * dr, cell = 2.0 * dr;
  x0 -= pad, y0 -= pad, x1 += pad, y1 += pad;
  const int nx = static_cast<int>((x1 - x0) / cell) + 1, ny = static_cast<int>((y1 - y0) / cell) + 1;
  std::vector<std::vector<std::size_t>> bucket(static_cast<std::size_t>(nx * ny));
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const int cx = static_cast<int>(std::floor((p.x[i] - x0) / cell)), cy = static_cast<int>(std::floor((p.y[i] - y0) / cell));
    if (cx >= 0 && cy >= 0 && cx < nx && cy < ny) bucket[static_cast<std::size_t>(cy * nx + cx)].push_back(i);
  }
  const double h = dr / 8.0;
  long vapour_points = 0;
  for (double y = y0 + 0.5 * h; y < y1; y += h)
    for (double x = x0 + 0.5 * h; x < x1; x += h) {
      const int cx = static_cast<int>((x - x0) / cell), cy = static_cast<int>((y - y0) / cell);
      double best = 1e30;
      bool vapour = false;
      for (int b = std::max(cy - 1, 0); b <= std::min(cy + 1, ny - 1); ++b)
        for (int a = std::max(cx - 1, 0); a <= std::min(cx + 1, nx - 1); ++a)
          for (const std::size_t j : bucket[static_cast<std::size_t>(b * nx + a)]) {
            const double d2 = (p.x[j] - x) * (p.x[j] - x) + (p.y[j] - y) * (p.y[j] - y);
            if (d2 < best) best = d2, vapour = p.phase[j] == Phase::vapour;
          }
      vapour_points += vapour ? 1 : 0;
    }
  return static_cast<double>(vapour_points) * h * h;
}

}  // namespace boilcht::fluid::testing

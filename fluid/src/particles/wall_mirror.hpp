// The wall mirror (Morris, Fox & Zhu 1997): a solid particle j shows fluid particle i the image
// of i's value about the wall surface, f_j = f_w − m (f_i − f_w), m = d_j/d_i (d the distances
// behind and in front of the surface), capped. The no-slip velocity of the viscous term, the
// temperature of conduction and the convection phase's ghosts all use it.
#pragma once

#include <algorithm>
#include <cstddef>

#include "boilcht/fluid/particles.hpp"
#include "particles/neighbour_search.hpp"

namespace boilcht::fluid {

inline constexpr double kWallMirrorCap = 4.0;

inline double wall_mirror_ratio(const ParticleSet& ps, const Periodicity& periodicity, std::size_t i, std::size_t j) {
  const double nxw = ps.wall_normal_x[j], nyw = ps.wall_normal_y[j];
  if (nxw == 0.0 && nyw == 0.0) return 0.0;
  const double di = periodicity.dx(ps.x[j], ps.x[i]) * nxw + (ps.y[i] - ps.y[j]) * nyw - ps.wall_depth[j];
  const double floor_d = 0.25 * ps.spacing[i];
  return std::min(ps.wall_depth[j] / std::max(di, floor_d), kWallMirrorCap);
}

}  // namespace boilcht::fluid

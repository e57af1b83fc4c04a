// Where the liquid–vapour interface lies between two particles (method.md §5), for the phases
// that hold it at saturation: the unit normal from vapour into liquid at every fluid particle with
// a neighbour of the other phase inside the Laplacian radius, and, for such a pair, the fraction of
// the segment i→j on i's side, from the liquid particle's depth below the interface (the front
// vapour particle's area includes the vapour it has received since it was made,
// phase_change/evaporation.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "boilcht/fluid/particles.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

inline bool across_interface(const ParticleSet& ps, std::size_t i, std::size_t j) {
  return ps.kind[i] == Kind::fluid && ps.kind[j] == Kind::fluid && ps.phase[i] != ps.phase[j];
}

struct InterfaceNormals {
  std::vector<double> nx, ny;       // 0 away from the interface
  std::vector<std::uint8_t> near;   // 1: a neighbour of the other phase within the Laplacian radius
  // Of a liquid particle near the interface: its distance from the interface along the normal.
  // The front vapour particle f (the nearest) holds its area A_f = m_f/ρ_f in a cell as wide as
  // the liquid's spacing s and centred on it (the volume source grows the cell on both sides of
  // its particle, measured): the interface lies A_f/(2s) in front of f (s/2 on the lattice).
  std::vector<double> depth;
  std::vector<std::ptrdiff_t> front;  // of a liquid particle near the interface: f; else −1
  // The colour C (1 liquid, 0 vapour) differentiated by the corrected gradient over the fluid
  // neighbours of each particle near the interface, normalised; then the liquid depths.
  void compute(const ParticleSet& ps, const Cloud& lap, double k_lap);
};

// Nearest the segment's ends the interface is kept a twentieth of it away from a particle: the
// one-sided difference (T_sat − T_i)/θ stays bounded (and the conduction is point-implicit in it).
inline constexpr double kInterfaceFractionMin = 0.05;

// θ_i of the pair (i, j) across the interface, p the pair seen from i.
inline double interface_fraction(const ParticleSet& ps, const InterfaceNormals& n, std::size_t i,
                                 const Pair& p) {
  const std::size_t j = p.j;
  double mx = n.nx[i] + n.nx[j], my = n.ny[i] + n.ny[j];
  const double r = std::sqrt(p.r2);
  double m = std::hypot(mx, my);
  if (!(m > 0.0)) {  // no normal: the pair's own direction
    mx = p.dx;
    my = p.dy;
    m = r;
  }
  const double h = std::abs(p.dx * mx + p.dy * my) / m;  // the pair's distance along the normal
  const std::size_t liquid = ps.phase[i] == Phase::liquid ? i : j;
  const double on_liquid_side =
      std::clamp(n.depth[liquid] / std::max(h, 1e-300), kInterfaceFractionMin, 1.0 - kInterfaceFractionMin);
  return liquid == i ? on_liquid_side : 1.0 - on_liquid_side;
}

}  // namespace boilcht::fluid

namespace boilcht::fluid {

// The interface condition of the conduction phase: T_Γ = T_sat on every pair across it.
struct InterfaceCondition {
  const InterfaceNormals* normals = nullptr;  // null: no phase change, pairs conduct across
  double saturation_temperature_K = 0.0;
};

// i's side of a pair across the interface: i gains a (T_sat − T_i), W/(m K); the pair Laplacian
// of conduction with the interface value at θ_i of the segment, i.e. the ghost value
// T_i + (T_sat − T_i)/θ_i at j (the liquid's k on its side, the vapour's on its own).
inline double interface_coefficient(const ParticleSet& ps, const InterfaceNormals& n,
                                    std::span<const double> heat_norm, std::size_t i, const Pair& p) {
  return ps.conductivity[i] * 0.5 * (heat_norm[i] + heat_norm[p.j]) * p.w / interface_fraction(ps, n, i, p);
}

}  // namespace boilcht::fluid

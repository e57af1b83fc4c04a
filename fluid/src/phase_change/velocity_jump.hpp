// The velocity jump of phase change across the interface (Gibou, Chen, Nguyen & Banerjee 2007,
// JCP 222, §2: [u] = u_l − u_v = ṁ″(1/ρ_v − 1/ρ_l) n, n from vapour into liquid). An operator at
// i that reads a neighbour j of the other phase reads u_j shifted by the jump, u_j ∓ [u] (the
// ghost velocity), so that each phase sees a continuous field of its own; the volume the phase
// change makes is then in the jump, not in a volume source (phase_change/evaporation.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <span>

#include "boilcht/fluid/particles.hpp"
#include "phase_change/interface_geometry.hpp"

namespace boilcht::fluid {

struct VelocityJump {
  const ParticleSet* ps = nullptr;  // null: no phase change, no jump
  const InterfaceNormals* normals = nullptr;
  std::span<const double> mass_flux;  // ṁ″ of this step near the interface, kg/(m² s) (Evaporation)

  // What i adds to u_j: +[u] where i is liquid and j vapour, −[u] where i is vapour and j liquid,
  // with the pair's ṁ″ and normal the means of its two ends'; 0 within a phase and to solids.
  void operator()(std::size_t i, std::size_t j, double& du, double& dv) const {
    du = dv = 0.0;
    if (ps == nullptr || !across_interface(*ps, i, j)) return;
    const double nx = normals->nx[i] + normals->nx[j], ny = normals->ny[i] + normals->ny[j];
    const double m = std::hypot(nx, ny);
    if (!(m > 0.0)) return;
    const bool vapour_i = ps->phase[i] == Phase::vapour;
    const double rho_v = vapour_i ? ps->density[i] : ps->density[j], rho_l = vapour_i ? ps->density[j] : ps->density[i];
    const double jump = 0.5 * (mass_flux[i] + mass_flux[j]) * (1.0 / rho_v - 1.0 / rho_l) / m;
    du = (vapour_i ? -jump : jump) * nx;
    dv = (vapour_i ? -jump : jump) * ny;
  }
};

}  // namespace boilcht::fluid

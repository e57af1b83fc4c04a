// The free-surface phase of the Lagrangian step (method.md §3), a phase of its own: the particles
// where P = 0 is imposed, from the number density and the one-sidedness of the neighbourhood, and
// the attachment of the fluid particles (part of a liquid body, not a splash).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "boilcht/fluid/fluid_config.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

// True where no free surface can exist: walls (or periodicity) on every side and the fluid
// particles tiling the domain to within half the smallest particle's area. The solver then detects
// no free surface and the pressure level is the mean-free one (FluidConfig::pressure.compatibility).
bool fills_an_enclosed_domain(const FluidConfig& c, const ParticleSet& ps);

struct FreeSurfaceInputs {
  const Cloud& nd;                     // number-density pairs at r* (weights stored or not)
  double k_nd;                         // their radius ratio
  double n0;                           // the lattice number density of that radius
  std::span<const double> asymmetry;   // |Σ (r_j − r_i) w_ij| / (n⁰ Δr_i) (number_density)
  WallPressure walls;
  const FluidConfig::FreeSurface& options;
  // Phase change: particles next to the liquid–vapour interface are never free surface (the gap
  // the evaporated volume opens there is not a surface); empty: none.
  std::span<const std::uint8_t> interface_band = {};
};

// Sets ps.free_surface and `attached` (fluid particles off the free surface or next to one that
// is); returns the number of free-surface particles.
std::size_t detect_free_surface(ParticleSet& ps, const FreeSurfaceInputs& in, std::span<std::uint8_t> attached);

}  // namespace boilcht::fluid

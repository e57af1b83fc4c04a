// The interface particles (method.md §4), a phase of its own: a fluid particle is on the
// liquid–vapour interface when a fluid neighbour of the other phase lies inside its
// number-density radius; ps.interface is 1 there and 0 elsewhere.
#pragma once

#include "boilcht/fluid/particles.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

// Over the number-density pairs `nd` (radius ratio k_nd) at the current positions.
void detect_interface(ParticleSet& ps, const Cloud& nd, double k_nd);

}  // namespace boilcht::fluid

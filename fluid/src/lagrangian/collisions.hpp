// The collision phase of the Lagrangian step (Koshizuka's collision model), a phase of its own:
// approaching pairs closer than α (Δr_i + Δr_j)/2 exchange the normal relative velocity with
// restitution e (momentum-conserving shares; walls are immovable), and a particle beyond a wall
// surface moving outward rebounds from it.
#pragma once

#include <vector>

#include "boilcht/fluid/fluid_config.hpp"
#include "particles/neighbour_search.hpp"

namespace boilcht::fluid {

class Collisions {
 public:
  // Velocities and positions of the fluid particles after the step's collisions; `config` gives
  // the model's constants, the domain and which walls are present.
  void step(ParticleSet& ps, const NeighbourList& neighbours, const Periodicity& periodicity,
            const FluidConfig& config, double dt);

 private:
  std::vector<double> du_, dv_;  // velocity changes, applied after every pair is seen
};

}  // namespace boilcht::fluid

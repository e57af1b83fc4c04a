// Initial particle cloud from a FluidConfig (uniform lattice or graded layout, spacing_field): fluid
// blocks and the tank walls (one wall layer in the pressure equation + dummy layers filling the
// largest kernel radius, at the spacing of the fluid next to them), and config checks.
#pragma once

#include "boilcht/fluid/fluid.hpp"

namespace boilcht::fluid {

void validate(const FluidConfig& config);

// Layers behind each wall (wall + dummies) needed by kernel ratio k for a fluid particle that
// comes to Δr/4 of the wall surface: floor(k − 1/4) + 1.
int wall_layers(double max_ratio);

ParticleSet build_particles(const FluidConfig& config);

}  // namespace boilcht::fluid

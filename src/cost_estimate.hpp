// What `boilcht check` prints before a run: sizes and a rough cost, in well under a second.
#pragma once

#include <string>

#include "scene.hpp"
#include "simulation.hpp"

namespace boilcht {

std::string cost_estimate(const Scene& scene, const ModuleFacts& facts);

// The fluid's explicit diffusion limit on its time step (method.md §7), capped by time_step.max_s.
double fluid_diffusion_dt(const fluid::FluidConfig& f);

}  // namespace boilcht

// What `boilcht check` prints before a run: sizes and a rough cost, in well under a second.
#pragma once

#include <string>

#include "scene.hpp"
#include "simulation.hpp"

namespace boilcht {

std::string cost_estimate(const Scene& scene, const ModuleFacts& facts);

}  // namespace boilcht

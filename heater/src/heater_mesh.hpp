// Internal: the heater's cell-centred grid (x uniform, y per layer, optionally graded).
#pragma once

#include <vector>

#include "boilcht/heater/heater.hpp"

namespace boilcht::heater {

// Thicknesses of a layer's cells listed from the wetted side of the layer downward:
// d_k = d_0 r^k with sum d_k = thickness, i.e. d_0 = thickness (r - 1) / (r^n - 1)
// (d_0 = thickness / n when r = 1).
std::vector<double> graded_cell_thicknesses(double thickness_m, int cells, double ratio);

// The grid of a (validated) configuration: layers are listed top-down, y = 0 is the bottom face.
HeaterMesh build_heater_mesh(const HeaterConfig& config);

}  // namespace boilcht::heater

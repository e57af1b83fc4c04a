// Heater grid: uniform in x; in y a stack of layers, each optionally graded geometrically toward
// its wetted (upper) side so that the thin thermal layer under the wetted wall is resolved.
#include "heater_mesh.hpp"

#include <cmath>

namespace boilcht::heater {

std::vector<double> graded_cell_thicknesses(double thickness_m, int cells, double ratio) {
  std::vector<double> d(static_cast<std::size_t>(cells));
  if (std::abs(ratio - 1.0) < 1e-12) {
    for (auto& v : d) v = thickness_m / cells;
    return d;
  }
  // Geometric series: sum_{k<n} d0 r^k = d0 (r^n - 1)/(r - 1) = thickness.
  const double d0 = thickness_m * (ratio - 1.0) / (std::pow(ratio, cells) - 1.0);
  double dk = d0;
  for (auto& v : d) {
    v = dk;
    dk *= ratio;
  }
  return d;
}

HeaterMesh build_heater_mesh(const HeaterConfig& config) {
  HeaterMesh mesh;
  mesh.nx = config.cells_x;
  mesh.x_faces_m.resize(static_cast<std::size_t>(mesh.nx) + 1);
  for (int i = 0; i <= mesh.nx; ++i) mesh.x_faces_m[i] = config.width_m * i / mesh.nx;

  for (const Layer& layer : config.layers) mesh.ny += layer.cells;
  mesh.y_faces_m.reserve(static_cast<std::size_t>(mesh.ny) + 1);
  mesh.layer_of_row.reserve(static_cast<std::size_t>(mesh.ny));

  // Walk bottom-up: the last listed layer sits on the bottom face.
  double y_layer_bottom = 0.0;
  mesh.y_faces_m.push_back(0.0);
  for (int l = static_cast<int>(config.layers.size()) - 1; l >= 0; --l) {
    const Layer& layer = config.layers[l];
    const std::vector<double> d =
        graded_cell_thicknesses(layer.thickness_m, layer.cells, layer.grading_ratio);
    const double y_layer_top = y_layer_bottom + layer.thickness_m;
    double y = y_layer_bottom;
    // d is listed from the layer's upper side downward; going up we read it backward.
    for (int k = layer.cells - 1; k >= 0; --k) {
      y += d[k];
      mesh.layer_of_row.push_back(l);
      // The layer's upper face is pinned to the exact cumulative thickness (no drift).
      mesh.y_faces_m.push_back(k == 0 ? y_layer_top : y);
    }
    y_layer_bottom = y_layer_top;
  }
  return mesh;
}

}  // namespace boilcht::heater

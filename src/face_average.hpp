// The width-weighted mean of a per-cell value along the heater's wetted face.
#pragma once

#include <vector>

namespace boilcht {

inline double area_mean(const std::vector<double>& values, const std::vector<double>& faces) {
  double s = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) s += values[i] * (faces[i + 1] - faces[i]);
  return s / (faces.back() - faces.front());
}

}  // namespace boilcht

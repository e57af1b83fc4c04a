#include "boilcht/coupling/interface_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace boilcht::coupling {

InterfaceMapping::InterfaceMapping(std::vector<double> cell_faces_x, std::span<const double> point_x,
                                   std::span<const double> point_width, bool periodic)
    : faces_(std::move(cell_faces_x)) {
  if (faces_.size() < 2 || !std::is_sorted(faces_.begin(), faces_.end()) ||
      std::adjacent_find(faces_.begin(), faces_.end()) != faces_.end()) {
    throw MappingError("interface mapping: cell faces must be at least two strictly increasing values");
  }
  if (point_x.size() != point_width.size()) throw MappingError("interface mapping: x and width sizes differ");
  const double x0 = faces_.front();
  const double width = faces_.back() - x0;
  start_.assign(1, 0);
  for (std::size_t j = 0; j < point_x.size(); ++j) {
    if (!(point_width[j] > 0.0) || !std::isfinite(point_x[j])) {
      throw MappingError("interface mapping: particle " + std::to_string(j) + " has no positive width");
    }
    // The segment, and for a periodic wall its images one period to either side.
    const double a = point_x[j] - 0.5 * point_width[j];
    const double b = point_x[j] + 0.5 * point_width[j];
    const std::size_t first = cell_.size();
    double total = 0.0;
    for (int image = periodic ? -1 : 0; image <= (periodic ? 1 : 0); ++image) {
      const double lo = a + image * width;
      const double hi = b + image * width;
      for (std::size_t i = 0; i + 1 < faces_.size(); ++i) {
        const double overlap = std::min(hi, faces_[i + 1]) - std::max(lo, faces_[i]);
        if (overlap <= 0.0) continue;
        const auto found = std::find(cell_.begin() + static_cast<std::ptrdiff_t>(first), cell_.end(), i);
        if (found != cell_.end()) {
          fraction_[static_cast<std::size_t>(found - cell_.begin())] += overlap;
        } else {
          cell_.push_back(i);
          fraction_.push_back(overlap);
        }
        total += overlap;
      }
    }
    if (!(total > 0.0)) {
      throw MappingError("interface mapping: particle " + std::to_string(j) + " at x = " +
                         std::to_string(point_x[j]) + " m does not overlap the heater face");
    }
    for (std::size_t k = first; k < cell_.size(); ++k) fraction_[k] /= total;
    start_.push_back(cell_.size());
  }
}

void InterfaceMapping::to_points(std::span<const double> cell_values, std::span<double> point_values) const {
  if (cell_values.size() != cells() || point_values.size() != points()) {
    throw MappingError("interface mapping: wrong sizes in to_points");
  }
  for (std::size_t j = 0; j < points(); ++j) {
    double v = 0.0;
    for (std::size_t k = start_[j]; k < start_[j + 1]; ++k) v += fraction_[k] * cell_values[cell_[k]];
    point_values[j] = v;
  }
}

void InterfaceMapping::to_cells(std::span<const double> point_amounts, std::span<double> cell_amounts) const {
  if (cell_amounts.size() != cells() || point_amounts.size() != points()) {
    throw MappingError("interface mapping: wrong sizes in to_cells");
  }
  std::fill(cell_amounts.begin(), cell_amounts.end(), 0.0);
  for (std::size_t j = 0; j < points(); ++j) {
    for (std::size_t k = start_[j]; k < start_[j + 1]; ++k) cell_amounts[cell_[k]] += fraction_[k] * point_amounts[j];
  }
}

}  // namespace boilcht::coupling

// Mapping across the wetted wall between the heater's top-face cells (intervals of x) and the
// fluid's wall particles (each standing for an interval of width Δr_j centred on x_j).
// Weights are the overlap lengths w_ij = |cell_i ∩ segment_j| (periodic in x when asked):
//   consistent (temperature, heater -> fluid):  T_j = Σ_i w_ij T_i / Σ_i w_ij
//   conservative (heat, fluid -> heater):        Q_i = Σ_j Q_j w_ij / Σ_i w_ij
// The conservative map is the transpose of the consistent one, and each particle's heat is
// split into fractions that sum to one, so Σ_i Q_i = Σ_j Q_j to round-off for any ratio of
// particle spacing to cell width (preCICE's consistent / conservative pair, for 1-D overlaps).
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

namespace boilcht::coupling {

class MappingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InterfaceMapping {
 public:
  // cell_faces_x: increasing, nx + 1 values. A particle whose segment does not overlap the
  // cells at all is an error (its heat would have nowhere to go).
  InterfaceMapping(std::vector<double> cell_faces_x, std::span<const double> point_x,
                   std::span<const double> point_width, bool periodic);

  std::size_t cells() const { return faces_.size() - 1; }
  std::size_t points() const { return start_.size() - 1; }

  // Intensive field, cells -> points (exact for a constant field).
  void to_points(std::span<const double> cell_values, std::span<double> point_values) const;
  // Extensive amounts, points -> cells (sum preserved to round-off).
  void to_cells(std::span<const double> point_amounts, std::span<double> cell_amounts) const;

 private:
  std::vector<double> faces_;
  // CSR by point: cells touched and the fraction of the point's segment in each (sums to 1).
  std::vector<std::size_t> start_;
  std::vector<std::size_t> cell_;
  std::vector<double> fraction_;
};

}  // namespace boilcht::coupling

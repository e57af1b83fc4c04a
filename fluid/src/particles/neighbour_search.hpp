// Cell-linked-list (bucket sort) neighbour search, rebuilt each step, O(N).
// j is a neighbour of i (j ≠ i) when |r_j − r_i| < (s_i + s_j)/2, s_i the particle's search radius
// (r_e,i plus an optional skin). The cell size is max s_i / 2, so the 5×5 surrounding cells hold every
// candidate. Periodic in x on request (minimum-image displacement). Each list is sorted by index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace boilcht::fluid {

// Minimum-image displacement in x for a periodic strip [x_min, x_min + length).
struct Periodicity {
  bool periodic_x = false;
  double x_min = 0.0;
  double length = 0.0;

  double dx(double xi, double xj) const {
    double d = xj - xi;
    if (periodic_x) {
      if (d > 0.5 * length) d -= length;
      else if (d < -0.5 * length) d += length;
    }
    return d;
  }
  double wrap(double x) const {
    if (!periodic_x) return x;
    while (x < x_min) x += length;
    while (x >= x_min + length) x -= length;
    return x;
  }
};

class NeighbourList {
 public:
  std::span<const std::int32_t> of(std::size_t i) const {
    return {index_.data() + offset_[i], end_[i] - offset_[i]};
  }
  std::size_t size() const { return end_.size(); }
  // Position of the list of i in the list storage, and the storage's length: arrays of one value
  // per listed pair (the kernel weights of compute_number_density) use the same layout.
  std::size_t first(std::size_t i) const { return offset_[i]; }
  std::size_t storage_size() const { return index_.size(); }

  // Rebuild from positions and per-particle search radii (all arrays of length n).
  void build(std::span<const double> x, std::span<const double> y,
             std::span<const double> search_radius, const Periodicity& periodicity);

  // A sub-list of `full` (the pairs within a smaller radius, at one set of positions), filled
  // particle by particle, in parallel: the list of i is written at slot(i), in full's order (so
  // the loops over it add the same terms in the same order), then closed by set_length(i, len),
  // len ≤ full.of(i).size(). Each list sits in the slot of full's list: no counting pass.
  void start_subset(const NeighbourList& full);
  std::int32_t* slot(std::size_t i) { return index_.data() + offset_[i]; }
  void set_length(std::size_t i, std::size_t len) { end_[i] = offset_[i] + len; }

 private:
  std::vector<std::size_t> offset_, end_;  // the list of i is index_[offset_[i], end_[i])
  std::vector<std::int32_t> index_;
  // Work arrays kept between builds.
  std::vector<std::int64_t> cell_of_;
  std::vector<std::size_t> cell_start_, cell_fill_;
  std::vector<std::int32_t> sorted_;
  std::vector<std::size_t> count_, fill_;
  std::vector<double> cell_x_, cell_y_, cell_s_;     // candidates in cell order
  std::vector<std::vector<std::int32_t>> chunk_;     // one list buffer per thread
};

// O(N²) oracle with the same criterion, for tests.
std::vector<std::vector<std::int32_t>> brute_force_neighbours(std::span<const double> x,
                                                              std::span<const double> y,
                                                              std::span<const double> search_radius,
                                                              const Periodicity& periodicity);

}  // namespace boilcht::fluid

// Film boiling's bubble releases (cases/README.md, "Film boiling"): the vapour still joined to the
// heated wall, and the times a bubble leaves it.
#pragma once

#include <boilcht/fluid/fluid.hpp>

#include <optional>
#include <span>
#include <vector>

namespace boilcht {

// Area of the vapour joined to the bottom wall, m² per metre: the bubbles of fluid::find_bubbles
// (vapour pairs closer than 0.75 (Δr_i + Δr_j): lattice neighbours and diagonals; two vapour
// particles with a liquid one between them, 2Δr apart, are not joined) that reach the wall's first
// row (a centre within its own spacing of y_min). Across the periodic sides when `periodic_x`.
double wall_vapour_area_m2(const fluid::ParticleSet& p, const fluid::Rect& domain, bool periodic_x);

// A bubble leaves the film between two rows when the wall's vapour area falls by more than this
// fraction of the earlier row's (the film itself grows by evaporation and changes little
// between rows; a bubble that pinches off takes a large part of it at once).
inline constexpr double kReleaseDropFraction = 0.2;

// The times (of the later row) at which the wall's vapour area fell by more than
// kReleaseDropFraction from one row to the next. Throws std::invalid_argument on spans of
// different lengths.
std::vector<double> bubble_release_times(std::span<const double> time_s, std::span<const double> wall_vapour_area_m2);

// Means over the whole release cycles after the first release: from the first to the last release.
struct CycleAverage {
  double start_s = 0.0, end_s = 0.0;
  int cycles = 0;
  double period_s = 0.0;           // (end − start)/cycles
  double wall_heat_flux_W_m2 = 0.0;  // (Q(end) − Q(start))/(width (end − start)), Q the cumulative wall heat
  double vapour_area_m2 = 0.0;     // time mean of the vapour area over the window (trapezoidal)
};
// None with fewer than two releases. `wall_heat_J_m`: cumulative heat through the wall at each row.
std::optional<CycleAverage> release_cycle_average(std::span<const double> time_s, std::span<const double> wall_heat_J_m,
                                                  std::span<const double> vapour_area_m2,
                                                  std::span<const double> release_times_s, double width_m);

}  // namespace boilcht

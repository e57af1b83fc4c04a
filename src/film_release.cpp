#include "film_release.hpp"

#include <boilcht/fluid/wall_bubbles.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace boilcht {

double wall_vapour_area_m2(const fluid::ParticleSet& p, const fluid::Rect& domain, bool periodic_x) {
  // The connected vapour regions (fluid/wall_bubbles.hpp, the same link rule) that touch the wall.
  double area = 0.0;
  for (const fluid::Bubble& b : fluid::find_bubbles(p, domain.y_min, periodic_x ? domain.x_max - domain.x_min : 0.0))
    if (b.on_wall) area += b.area_m2;
  return area;
}

std::vector<double> bubble_release_times(std::span<const double> time_s, std::span<const double> area_m2) {
  if (time_s.size() != area_m2.size()) throw std::invalid_argument("bubble_release_times: spans of different lengths");
  std::vector<double> releases;
  for (std::size_t k = 1; k < time_s.size(); ++k)
    if (area_m2[k] < (1.0 - kReleaseDropFraction) * area_m2[k - 1]) releases.push_back(time_s[k]);
  return releases;
}

std::optional<CycleAverage> release_cycle_average(std::span<const double> time_s, std::span<const double> wall_heat_J_m,
                                                  std::span<const double> vapour_area_m2,
                                                  std::span<const double> release_times_s, double width_m) {
  if (time_s.size() != wall_heat_J_m.size() || time_s.size() != vapour_area_m2.size())
    throw std::invalid_argument("release_cycle_average: spans of different lengths");
  if (release_times_s.size() < 2) return std::nullopt;
  CycleAverage a;
  a.start_s = release_times_s.front();
  a.end_s = release_times_s.back();
  a.cycles = static_cast<int>(release_times_s.size()) - 1;
  a.period_s = (a.end_s - a.start_s) / a.cycles;
  // The releases are row times: find their rows.
  const auto row = [&](double t) {
    return static_cast<std::size_t>(std::lower_bound(time_s.begin(), time_s.end(), t) - time_s.begin());
  };
  const std::size_t first = row(a.start_s), last = row(a.end_s);
  if (last >= time_s.size() || first >= last) throw std::invalid_argument("release_cycle_average: releases not at rows");
  a.wall_heat_flux_W_m2 = (wall_heat_J_m[last] - wall_heat_J_m[first]) / (width_m * (a.end_s - a.start_s));
  double integral = 0.0;
  for (std::size_t k = first; k < last; ++k)
    integral += 0.5 * (vapour_area_m2[k] + vapour_area_m2[k + 1]) * (time_s[k + 1] - time_s[k]);
  a.vapour_area_m2 = integral / (a.end_s - a.start_s);
  return a;
}

}  // namespace boilcht

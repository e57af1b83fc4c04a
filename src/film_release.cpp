#include "film_release.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace boilcht {

double wall_vapour_area_m2(const fluid::ParticleSet& p, const fluid::Rect& domain, bool periodic_x) {
  std::vector<std::size_t> vapour;
  double largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == fluid::Kind::fluid && p.phase[i] == fluid::Phase::vapour) {
      vapour.push_back(i);
      largest = std::max(largest, p.spacing[i]);
    }
  if (vapour.empty()) return 0.0;
  // Cells of the longest link, 1.5 Δr_max: a particle's partners lie in its own and the 8 next cells.
  const double cell = 1.5 * largest;
  const double width = domain.x_max - domain.x_min;
  const long columns = std::max(1L, static_cast<long>(std::floor(width / cell)));
  const auto column_of = [&](double x) {
    return std::clamp(static_cast<long>(std::floor((x - domain.x_min) / cell)), 0L, columns - 1);
  };
  const auto row_of = [&](double y) { return static_cast<long>(std::floor((y - domain.y_min) / cell)); };
  const auto key = [&](long c, long r) { return r * (columns + 2) + c; };
  std::unordered_map<long, std::vector<std::size_t>> cells;
  for (std::size_t k = 0; k < vapour.size(); ++k) cells[key(column_of(p.x[vapour[k]]), row_of(p.y[vapour[k]]))].push_back(k);

  std::vector<char> reached(vapour.size(), 0);
  std::vector<std::size_t> front;
  for (std::size_t k = 0; k < vapour.size(); ++k)
    if (p.y[vapour[k]] - domain.y_min < p.spacing[vapour[k]]) reached[k] = 1, front.push_back(k);
  double area = 0.0;
  while (!front.empty()) {
    const std::size_t k = front.back();
    front.pop_back();
    const std::size_t i = vapour[k];
    area += p.spacing[i] * p.spacing[i];
    const long c0 = column_of(p.x[i]), r0 = row_of(p.y[i]);
    for (long dc = -1; dc <= 1; ++dc) {
      long c = c0 + dc;
      if (periodic_x) c = (c + columns) % columns;
      else if (c < 0 || c >= columns) continue;
      for (long dr = -1; dr <= 1; ++dr) {
        const auto found = cells.find(key(c, r0 + dr));
        if (found == cells.end()) continue;
        for (const std::size_t m : found->second) {
          if (reached[m]) continue;
          const std::size_t j = vapour[m];
          double dx = std::abs(p.x[j] - p.x[i]);
          if (periodic_x) dx = std::min(dx, width - dx);
          if (std::hypot(dx, p.y[j] - p.y[i]) < 0.75 * (p.spacing[i] + p.spacing[j])) reached[m] = 1, front.push_back(m);
        }
      }
    }
  }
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

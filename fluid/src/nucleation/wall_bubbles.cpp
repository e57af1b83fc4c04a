#include "boilcht/fluid/wall_bubbles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace boilcht::fluid {

double wall_distance_x(double a, double b, double periodic_length_m) {
  double d = a - b;
  if (periodic_length_m > 0.0) d -= periodic_length_m * std::round(d / periodic_length_m);
  return d;
}

bool in_wall_cap(const WallCap& cap, double wall_y_m, double periodic_length_m, double x, double y) {
  if (y <= wall_y_m) return false;
  const double centre_y = wall_y_m + cap.radius_m * std::cos(cap.contact_angle_deg * std::numbers::pi / 180.0);
  const double dx = wall_distance_x(x, cap.x_m, periodic_length_m);
  return dx * dx + (y - centre_y) * (y - centre_y) < cap.radius_m * cap.radius_m;
}

namespace {
std::size_t root_of(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
}  // namespace

std::vector<Bubble> find_bubbles(const ParticleSet& ps, double wall_y_m, double periodic_length_m) {
  std::vector<std::size_t> vapour;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::fluid && ps.phase[i] == Phase::vapour) vapour.push_back(i);
  // Sorted by x, a particle's links lie within the widest link length ahead of it (plus the
  // periodic wrap, checked against the other end).
  std::sort(vapour.begin(), vapour.end(), [&](std::size_t a, std::size_t b) { return ps.x[a] < ps.x[b]; });
  const std::size_t n = vapour.size();
  double widest = 0.0;
  for (std::size_t i : vapour) widest = std::max(widest, ps.spacing[i]);
  const double reach = 1.5 * widest;
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto linked = [&](std::size_t a, std::size_t b) {
    const std::size_t i = vapour[a], j = vapour[b];
    const double dx = wall_distance_x(ps.x[i], ps.x[j], periodic_length_m), dy = ps.y[i] - ps.y[j];
    const double link = 0.75 * (ps.spacing[i] + ps.spacing[j]);
    return dx * dx + dy * dy < link * link;
  };
  const auto join = [&](std::size_t a, std::size_t b) { parent[root_of(parent, a)] = root_of(parent, b); };
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n && ps.x[vapour[b]] - ps.x[vapour[a]] < reach; ++b)
      if (linked(a, b)) join(a, b);
    if (periodic_length_m > 0.0)  // across the periodic seam: the other end of the sorted list
      for (std::size_t b = n; b-- > a + 1 && ps.x[vapour[a]] + periodic_length_m - ps.x[vapour[b]] < reach;)
        if (linked(a, b)) join(a, b);
  }
  std::vector<std::size_t> bubble_of(n, n);
  std::vector<Bubble> bubbles;
  std::vector<double> anchor_x;  // first particle's x: centroids summed relative to it (periodic)
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t r = root_of(parent, a);
    if (bubble_of[r] == n) {
      bubble_of[r] = bubbles.size();
      bubbles.push_back(Bubble{0.0, 0.0, 0.0, 0.0, ps.y[vapour[a]], false});
      anchor_x.push_back(ps.x[vapour[a]]);
    }
    const std::size_t k = bubble_of[r], i = vapour[a];
    Bubble& b = bubbles[k];
    const double area = ps.spacing[i] * ps.spacing[i];
    b.area_m2 += area;
    b.centroid_x_m += area * wall_distance_x(ps.x[i], anchor_x[k], periodic_length_m);
    b.centroid_y_m += area * ps.y[i];
    b.lowest_y_m = std::min(b.lowest_y_m, ps.y[i]);
    b.on_wall = b.on_wall || ps.y[i] - wall_y_m < ps.spacing[i];
  }
  for (std::size_t k = 0; k < bubbles.size(); ++k) {
    Bubble& b = bubbles[k];
    b.centroid_x_m = anchor_x[k] + b.centroid_x_m / b.area_m2;
    b.centroid_y_m /= b.area_m2;
    b.equivalent_radius_m = std::sqrt(b.area_m2 / std::numbers::pi);
  }
  std::sort(bubbles.begin(), bubbles.end(), [](const Bubble& a, const Bubble& b) { return a.area_m2 > b.area_m2; });
  return bubbles;
}

double wall_void_fraction(const ParticleSet& ps, double wall_y_m, double layer_m) {
  double fluid = 0.0, vapour = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::fluid || ps.y[i] - wall_y_m >= layer_m) continue;
    const double area = ps.spacing[i] * ps.spacing[i];
    fluid += area;
    if (ps.phase[i] == Phase::vapour) vapour += area;
  }
  return fluid > 0.0 ? vapour / fluid : 0.0;
}

}  // namespace boilcht::fluid

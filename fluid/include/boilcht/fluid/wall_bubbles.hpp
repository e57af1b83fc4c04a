// Bubbles on and over the bottom wall (issue #24): the seed bubble a nucleation site places, a
// circular cap of radius R whose contact angle θ (through the liquid) puts its centre R cos θ
// above the wall, and the connected vapour regions a frame holds.
#pragma once

#include <cstddef>
#include <vector>

#include "boilcht/fluid/particles.hpp"

namespace boilcht::fluid {

// A cap on the wall y = wall_y_m at x = x_m: the part above the wall of the circle of radius_m
// about (x_m, wall_y_m + radius_m cos θ). Its area is R² (π − θ + sin θ cos θ).
struct WallCap {
  double x_m = 0.0;
  double radius_m = 0.0;
  double contact_angle_deg = 45.0;
};

// x-distance a − b, the nearest image when periodic_length_m > 0.
double wall_distance_x(double a, double b, double periodic_length_m);

// Whether (x, y) lies inside the cap.
bool in_wall_cap(const WallCap& cap, double wall_y_m, double periodic_length_m, double x, double y);

// A connected vapour region: vapour particles whose centres lie closer than 1.5 (Δr_i + Δr_j)/2
// (the lattice's diagonal neighbours included) belong to one bubble.
struct Bubble {
  double area_m2 = 0.0;                 // Σ Δr_i²
  double equivalent_radius_m = 0.0;     // sqrt(area / π): the 2-D bubble's radius
  double centroid_x_m = 0.0, centroid_y_m = 0.0;
  double lowest_y_m = 0.0;              // the lowest particle centre
  bool on_wall = false;                 // a particle in the first row over the wall (y − wall_y < Δr_i)
};

// The bubbles of the fluid particles of phase vapour, largest first.
std::vector<Bubble> find_bubbles(const ParticleSet& ps, double wall_y_m, double periodic_length_m);

// Vapour share of the fluid area with y − wall_y < layer_m (0 when the layer holds no fluid).
double wall_void_fraction(const ParticleSet& ps, double wall_y_m, double layer_m);

}  // namespace boilcht::fluid

// The admissible values of the fluid's numeric keys, defined once: the solver's validate() and
// the scene loader (src/scene_fluid.cpp) check the same intervals, so a value the scene accepts
// is one the solver runs and the other way round.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace boilcht::fluid {

struct Interval {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;

  constexpr bool contains(double v) const {  // false for NaN
    const bool above = min_open ? v > min : v >= min;
    const bool below = max_open ? v < max : v <= max;
    return above && below && v == v;
  }
  std::string text() const;  // "(0, 1]", "[1.5, 5]", "> 0"
};

namespace limits {
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Interval positive{0.0, kInf, true, false};
inline constexpr Interval non_negative{0.0, kInf, false, false};
// r_e/Δr of the number density, the Laplacians and the γ source: below 1.5 the lattice's first
// shell is barely inside the kernel, beyond 5 a particle's neighbours are hundreds.
inline constexpr Interval kernel_radius_ratio{1.5, 5.0, false, false};
inline constexpr Interval growth_ratio{1.0, 1.5, true, false};       // graded spacing, Δr_{k+1}/Δr_k
inline constexpr Interval contact_angle_deg{0.0, 180.0, true, true};  // 0 in FluidConfig: no adhesion
inline constexpr Interval source_relaxation{0.0, 1.0, false, false};  // γ
inline constexpr Interval pressure_tolerance{1e-14, 1e-2, false, false};
inline constexpr Interval pressure_max_iterations{1.0, 1e7, false, false};
inline constexpr Interval amg_setup_interval{1.0, 1e6, false, false};
inline constexpr Interval surface_beta{0.5, 1.0, false, true};
inline constexpr Interval surface_asymmetry{0.0, kInf, true, false};
inline constexpr Interval surface_asymmetry_min{0.0, kInf, false, false};
inline constexpr Interval surface_beta_isolated{0.0, 1.0, true, true};  // and ≤ beta
inline constexpr Interval collision_distance_ratio{0.0, 1.0, false, true};
inline constexpr Interval collision_restitution{0.0, 1.0, false, false};
inline constexpr Interval courant{0.0, 1.0, true, false};
inline constexpr Interval diffusion_factor{0.0, 1.0, true, false};
inline constexpr Interval mafl_max_courant{0.0, 1.0, true, false};     // one upstream cell
inline constexpr Interval shift_coefficient{0.0, 1.0, false, false};
inline constexpr Interval max_shift_ratio{0.0, 1.0, false, false};     // and ≤ max_courant
// Split above √2 Δr_t (a square lattice's diagonal gap), or 0 = off; merge below 1/√2 Δr_t (the
// spacing of a split point's two children).
inline constexpr Interval insert_spacing_ratio{0.0, 4.0, false, false};
inline constexpr double kInsertSpacingRatioMin = std::numbers::sqrt2;
inline constexpr Interval merge_spacing_ratio{0.0, 1.0 / std::numbers::sqrt2, false, true};
}  // namespace limits

}  // namespace boilcht::fluid

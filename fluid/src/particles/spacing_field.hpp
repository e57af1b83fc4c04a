// Variable particle size (method.md §2, issue 5 item 3): a target spacing field graded from a wall
// and an initial particle layout on it. build_particles (setup.cpp) lays the fluid out on it when
// FluidConfig::spacing_field.kind is "graded" (the wall there may also be the top: mirrored).
//
// Spacing field. The wall is the bottom, y = y_min. Rows are stacked upward; row k has the nominal
// thickness
//     Δr_0 = dr_min,   Δr_{k+1} = min(growth_ratio·Δr_k, dr_max),
// so the spacing grows geometrically with distance from the wall and then stays at dr_max, with
// a neighbour ratio Δr_{k+1}/Δr_k in [1, growth_ratio].
//
// Last-row adjustment (the rows must fill y_max − y_min = H exactly). Let S_m be the sum of the
// first m nominal rows, m the largest count with S_m ≤ H, and t = H − S_m ∈ [0, Δr_m) the
// remainder. Two ways to close the column:
//   (a) add a thinner last row of thickness t          (deviation factor Δr_m/t from nominal), or
//   (b) widen row m−1 to Δr_{m−1} + t                  (deviation factor 1 + t/Δr_{m−1}).
// graded_rows picks the one whose last row is closer to its nominal thickness in ratio (i.e. it
// rounds the row count to the nearest in log-spacing; ties go to (a)). With c = Δr_m/Δr_{m−1}
// ∈ [1, growth_ratio], the chosen last row deviates from its nominal by at most the factor
//     D(c) = (1 + sqrt(1 + 4c))/2     (1.618 on the dr_max plateau, c = 1; 1.823 for c = 1.5),
// so the neighbour ratio involving the last row is bounded by growth_ratio·D(c) (option (b)) or
// D(c) (option (a)); every other neighbour ratio is ≤ growth_ratio, and row 0 is exactly dr_min
// unless the column is a single row (then of thickness H, dr_min ≤ H < dr_min + Δr_1). The last
// row may exceed dr_max by up to D(c) under (b). The top edge of the last row is y_max exactly;
// row edges are accumulated with compensated summation, so a uniform column (dr_max = dr_min,
// H/dr_min an integer) comes out as the exact lattice.
//
// Layout. Row k (thickness h_k, from graded_rows) holds n_k = max(1, round(W/h_k)) particles,
// W = x_max − x_min, at x spacing s_k = W/n_k, each at the centre of its s_k × h_k cell. The cells
// tile the rectangle exactly, so Σ area = W·H up to round-off. Per particle the layout records
// spacing = sqrt(s_k·h_k), the solver's convention area = spacing² (so Σ spacing² = W·H); the
// cell's x spacing and row thickness are kept as spacing_x and spacing_y. The cell aspect s_k/h_k
// lies in [1 − 1/(2n_k), 1 + 1/(2n_k)] (|W/h_k − n_k| ≤ ½), except for a domain narrower than
// h_k/2, where n_k = 1 and the aspect is W/h_k < ½.
//
// Particles are ordered row by row from the wall up, left to right within a row.
#pragma once

#include <cstddef>
#include <vector>

namespace boilcht::fluid {

struct GradedSpacing {
  double dr_min_m = 0.0;      // spacing of the first row at the wall [m], > 0
  double dr_max_m = 0.0;      // cap on the spacing [m], ≥ dr_min_m (= dr_min_m: uniform lattice)
  double growth_ratio = 0.0;  // ratio between successive rows, in (1, 1.5]
};

// Throws std::invalid_argument (naming the field and value) unless dr_min_m > 0, dr_max_m ≥
// dr_min_m, both finite, and growth_ratio ∈ (1, 1.5].
void validate(const GradedSpacing& spec);

// Nominal target spacing at distance d ≥ 0 from the wall: the nominal thickness of the row whose
// nominal extent [S_k, S_{k+1}) contains d (no last-row adjustment; the field extends to any d).
double target_spacing(const GradedSpacing& spec, double distance_m);

// Row thicknesses from the wall up, filling `height_m` exactly (see the last-row rule above).
// Throws std::invalid_argument on a bad spec, or unless dr_min_m ≤ height_m (finite).
std::vector<double> graded_rows(const GradedSpacing& spec, double height_m);

struct GradedLayout {
  std::vector<double> x, y;     // particle positions [m] (cell centres)
  std::vector<double> spacing;  // sqrt(cell area) [m]: area = spacing²
  std::vector<double> spacing_x, spacing_y;  // cell width (W/n_k) and row thickness h_k [m]
  std::vector<std::size_t> row;              // row index k of each particle (0 at the wall)
  std::vector<double> row_thickness;         // h_k, from graded_rows
  std::vector<std::size_t> row_count;        // n_k
  std::size_t size() const { return x.size(); }
};

// Lay out particles on the graded field in [x_min, x_max] × [y_min, y_max], wall at y = y_min.
// Throws std::invalid_argument on a bad spec, non-finite bounds, x_max ≤ x_min, y_max ≤ y_min or
// y_max − y_min < dr_min_m.
GradedLayout lay_out_graded(const GradedSpacing& spec, double x_min, double x_max, double y_min,
                            double y_max);

}  // namespace boilcht::fluid

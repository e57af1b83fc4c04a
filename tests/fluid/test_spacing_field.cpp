// Variable particle size (fluid/src/spacing_field.hpp, issue 5 item 3): graded target spacing
// from the bottom wall and the initial particle layout on it.
//   unit: bad inputs throw; the cells tile the rectangle (Σ spacing² = W·H to 1e-12 relative);
//         row 0 is dr_min; neighbour-row ratio ≤ growth_ratio except at the last row, where the
//         documented bound growth_ratio·D(c) holds; the uniform case gives the lattice count.
//   report: particle counts for the seed's film-boiling domain (15.7 mm × 30 mm, dr_min =
//         0.05 mm), uniform vs graded, printed in Markdown for the closing note.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "particles/spacing_field.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double kMm = 1e-3;

// Worst-case deviation factor of the adjusted last row from its nominal (header comment).
double deviation_bound(double c) { return 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * c)); }

// Nominal rows (no adjustment), as many as `count`.
std::vector<double> nominal_rows(const GradedSpacing& s, std::size_t count) {
  std::vector<double> rows;
  double dr = s.dr_min_m;
  for (std::size_t k = 0; k < count; ++k) {
    rows.push_back(dr);
    dr = std::min(s.growth_ratio * dr, s.dr_max_m);
  }
  return rows;
}

// Σ spacing², compensated (Neumaier) so the check measures the layout, not the summation.
double total_area(const GradedLayout& g) {
  double a = 0.0, c = 0.0;
  for (double s : g.spacing) {
    const double v = s * s, t = a + v;
    c += std::abs(a) >= std::abs(v) ? (a - t) + v : (v - t) + a;
    a = t;
  }
  return a + c;
}

// Checks every property of a layout; returns the largest neighbour-row ratio (max/min).
double check_layout(const GradedSpacing& s, double x0, double x1, double y0, double y1) {
  SCOPED_TRACE(testing::Message() << "dr_min " << s.dr_min_m << " dr_max " << s.dr_max_m << " g "
                                  << s.growth_ratio << " box [" << x0 << ", " << x1 << "] x ["
                                  << y0 << ", " << y1 << "]");
  const GradedLayout g = lay_out_graded(s, x0, x1, y0, y1);
  const double w = x1 - x0, h = y1 - y0;
  const std::size_t n_rows = g.row_thickness.size();
  EXPECT_GE(n_rows, 1u);

  // Area tiles the rectangle.
  EXPECT_NEAR(total_area(g) / (w * h), 1.0, 1e-12);
  double sum_h = 0.0, comp = 0.0;
  for (double t : g.row_thickness) {
    const double u = sum_h + t;
    comp += std::abs(sum_h) >= std::abs(t) ? (sum_h - u) + t : (t - u) + sum_h;
    sum_h = u;
  }
  sum_h += comp;
  EXPECT_NEAR(sum_h / h, 1.0, 1e-13);

  // Row 0 is dr_min exactly (when the column holds more than one row).
  if (n_rows > 1) {
    EXPECT_EQ(g.row_thickness[0], s.dr_min_m);
  }
  // All rows but the last are the nominal sequence, exactly.
  const std::vector<double> nominal = nominal_rows(s, n_rows);
  for (std::size_t k = 0; k + 1 < n_rows; ++k) EXPECT_EQ(g.row_thickness[k], nominal[k]) << k;

  // Neighbour ratios: ≤ g away from the last row; at the last row the documented bound.
  double worst = 1.0;
  for (std::size_t k = 0; k + 1 < n_rows; ++k) {
    const double a = g.row_thickness[k], b = g.row_thickness[k + 1];
    const double ratio = std::max(a, b) / std::min(a, b);
    worst = std::max(worst, ratio);
    if (k + 2 < n_rows) {
      EXPECT_GE(b, a) << k;
      EXPECT_LE(b / a, s.growth_ratio * (1.0 + 1e-14)) << k;
    } else {
      EXPECT_LE(ratio, s.growth_ratio * deviation_bound(s.growth_ratio) * (1.0 + 1e-14)) << k;
    }
  }
  // The last row's deviation from its nominal thickness.
  {
    const double last = g.row_thickness.back(), nom = nominal.back();
    const double c = n_rows > 1 ? nominal[n_rows - 1] / nominal[n_rows - 2] : s.growth_ratio;
    EXPECT_LE(std::max(last / nom, nom / last), deviation_bound(c) * (1.0 + 1e-12));
  }

  // Particles: row by row, at cell centres, each row's cells spanning [x0, x1].
  std::size_t p = 0;
  double bottom = y0, comp_b = 0.0;  // compensated running edge
  for (std::size_t k = 0; k < n_rows; ++k) {
    const std::size_t n = g.row_count[k];
    EXPECT_EQ(n, std::max<std::size_t>(
                     1, static_cast<std::size_t>(std::round(w / g.row_thickness[k]))));
    double next = bottom, comp_n = comp_b;
    {
      const double t = g.row_thickness[k], u = next + t;
      comp_n += std::abs(next) >= std::abs(t) ? (next - u) + t : (t - u) + next;
      next = u;
    }
    const double top = (k + 1 == n_rows) ? y1 : next + comp_n;
    for (std::size_t i = 0; i < n; ++i, ++p) {
      EXPECT_EQ(g.row[p], k);
      EXPECT_NEAR(g.spacing_x[p] * static_cast<double>(n), w, 1e-12 * w);
      EXPECT_EQ(g.spacing_y[p], g.row_thickness[k]);
      if (w >= 0.5 * g.row_thickness[k]) {  // documented cell aspect bound
        const double aspect = g.spacing_x[p] / g.spacing_y[p], half = 0.5 / static_cast<double>(n);
        EXPECT_GE(aspect, (1.0 - half) * (1.0 - 1e-14));
        EXPECT_LE(aspect, (1.0 + half) * (1.0 + 1e-14));
      }
      EXPECT_NEAR(g.spacing[p] * g.spacing[p], g.spacing_x[p] * g.spacing_y[p],
                  1e-14 * g.spacing_x[p] * g.spacing_y[p]);
      EXPECT_NEAR(g.x[p], x0 + (static_cast<double>(i) + 0.5) * g.spacing_x[p], 1e-12 * w);
      EXPECT_NEAR(g.y[p], 0.5 * (bottom + comp_b + top), 1e-12 * h);
      EXPECT_GT(g.x[p], x0);
      EXPECT_LT(g.x[p], x1);
      EXPECT_GT(g.y[p], y0);
      EXPECT_LT(g.y[p], y1);
    }
    bottom = next;
    comp_b = comp_n;
  }
  EXPECT_EQ(p, g.size());
  EXPECT_EQ(g.y.size(), g.size());
  EXPECT_EQ(g.spacing.size(), g.size());
  return worst;
}

}  // namespace

TEST(SpacingField, BadInputsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const GradedSpacing ok{0.05 * kMm, 0.2 * kMm, 1.1};
  EXPECT_NO_THROW(validate(ok));
  for (const GradedSpacing& bad : {
           GradedSpacing{0.0, 0.2 * kMm, 1.1},          // dr_min = 0
           GradedSpacing{-1e-5, 0.2 * kMm, 1.1},        // dr_min < 0
           GradedSpacing{nan, 0.2 * kMm, 1.1},          // dr_min NaN
           GradedSpacing{inf, inf, 1.1},                // dr_min infinite
           GradedSpacing{0.05 * kMm, 0.04 * kMm, 1.1},  // dr_max < dr_min
           GradedSpacing{0.05 * kMm, nan, 1.1},         // dr_max NaN
           GradedSpacing{0.05 * kMm, inf, 1.1},         // dr_max infinite
           GradedSpacing{0.05 * kMm, 0.2 * kMm, 1.0},   // ratio = 1
           GradedSpacing{0.05 * kMm, 0.2 * kMm, 0.9},   // ratio < 1
           GradedSpacing{0.05 * kMm, 0.2 * kMm, 1.51},  // ratio > 1.5
           GradedSpacing{0.05 * kMm, 0.2 * kMm, nan},   // ratio NaN
       }) {
    EXPECT_THROW(validate(bad), std::invalid_argument);
    EXPECT_THROW(lay_out_graded(bad, 0.0, 1e-3, 0.0, 1e-3), std::invalid_argument);
    EXPECT_THROW(graded_rows(bad, 1e-3), std::invalid_argument);
  }
  EXPECT_NO_THROW(validate(GradedSpacing{0.05 * kMm, 0.2 * kMm, 1.5}));  // upper end included
  // Bad domains.
  EXPECT_THROW(lay_out_graded(ok, 1e-3, 1e-3, 0.0, 1e-3), std::invalid_argument);   // W = 0
  EXPECT_THROW(lay_out_graded(ok, 2e-3, 1e-3, 0.0, 1e-3), std::invalid_argument);   // W < 0
  EXPECT_THROW(lay_out_graded(ok, 0.0, 1e-3, 1e-3, 1e-3), std::invalid_argument);   // H = 0
  EXPECT_THROW(lay_out_graded(ok, 0.0, nan, 0.0, 1e-3), std::invalid_argument);     // NaN
  EXPECT_THROW(lay_out_graded(ok, 0.0, 1e-3, -inf, 1e-3), std::invalid_argument);   // infinite
  EXPECT_THROW(lay_out_graded(ok, 0.0, 1e-3, 0.0, 0.04 * kMm), std::invalid_argument);  // H<dr
  EXPECT_THROW(target_spacing(ok, -1e-6), std::invalid_argument);
  // The message names the field.
  try {
    validate(GradedSpacing{0.05 * kMm, 0.2 * kMm, 2.0});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("growth_ratio"), std::string::npos) << e.what();
  }
}

TEST(SpacingField, TargetSpacingGrowsToCap) {
  const GradedSpacing s{0.05 * kMm, 0.2 * kMm, 1.1};
  EXPECT_EQ(target_spacing(s, 0.0), s.dr_min_m);
  EXPECT_EQ(target_spacing(s, 0.5 * s.dr_min_m), s.dr_min_m);
  EXPECT_EQ(target_spacing(s, 1.01 * s.dr_min_m), 1.1 * s.dr_min_m);
  EXPECT_EQ(target_spacing(s, 1.0), s.dr_max_m);
  double previous = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double d = 5e-3 * i / 1000.0;
    const double dr = target_spacing(s, d);
    EXPECT_GE(dr, previous);
    EXPECT_LE(dr, s.dr_max_m);
    previous = dr;
  }
}

TEST(SpacingField, LastRowRule) {
  // Uniform rows of 1 (dr_min = dr_max = 1): H = 10.7 → an extra row of 0.7 (deviation 1.43 <
  // 1.7); H = 10.3 → the 10th row widened to 1.3 (1.3 < 3.33); H = 10 → exactly 10 rows.
  const GradedSpacing s{1.0, 1.0, 1.2};
  std::vector<double> r = graded_rows(s, 10.7);
  ASSERT_EQ(r.size(), 11u);
  EXPECT_NEAR(r.back(), 0.7, 1e-12);
  r = graded_rows(s, 10.3);
  ASSERT_EQ(r.size(), 10u);
  EXPECT_NEAR(r.back(), 1.3, 1e-12);
  r = graded_rows(s, 10.0);
  ASSERT_EQ(r.size(), 10u);
  EXPECT_EQ(r.back(), 1.0);
  // Single row: H between dr_min and 1.5 dr_min → one row of H.
  r = graded_rows(s, 1.3);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], 1.3);
}

TEST(SpacingField, AreaTilesAndRatiosBounded) {
  // Sweep heights so the column ends in the graded part and on the plateau, both last-row options.
  for (double g : {1.02, 1.05, 1.1, 1.2, 1.5}) {
    for (double dr_max_over_min : {1.0, 1.7, 4.0, 8.0}) {
      const GradedSpacing s{0.05 * kMm, 0.05 * kMm * dr_max_over_min, g};
      for (int i = 0; i < 37; ++i) {
        const double h = (0.05 + 0.173 * i) * kMm + 0.05 * kMm;
        const double w = (0.03 + 0.41 * (i % 7)) * kMm;
        check_layout(s, -0.3 * kMm, -0.3 * kMm + w, 1.1 * kMm, 1.1 * kMm + h);
      }
    }
  }
  check_layout(GradedSpacing{0.05 * kMm, 0.4 * kMm, 1.05}, 0.0, 15.7 * kMm, 0.0, 30 * kMm);
}

TEST(SpacingField, UniformGivesLatticeCount) {
  // dr_max = dr_min: the ratio never acts; a W/dr × H/dr lattice with spacing dr.
  struct Case {
    double dr, w, h;
    std::size_t nx, ny;
  };
  for (const Case& c : {Case{0.05 * kMm, 15.7 * kMm, 30 * kMm, 314, 600},
                        Case{0.1, 2.0, 3.0, 20, 30}, Case{0.025, 1.0, 0.5, 40, 20}}) {
    const GradedLayout g = lay_out_graded(GradedSpacing{c.dr, c.dr, 1.3}, 0.0, c.w, 0.0, c.h);
    EXPECT_EQ(g.row_thickness.size(), c.ny);
    EXPECT_EQ(g.size(), c.nx * c.ny);
    for (std::size_t n : g.row_count) EXPECT_EQ(n, c.nx);
    double worst = 0.0;
    for (std::size_t p = 0; p < g.size(); ++p) {
      worst = std::max(worst, std::abs(g.spacing[p] / c.dr - 1.0));
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_NEAR(total_area(g) / (c.w * c.h), 1.0, 1e-12);
  }
}

TEST(SpacingField, FilmBoilingDomainCounts) {
  // The seed's film-boiling domain: 15.7 mm × 30 mm, wall resolution dr_min = 0.05 mm.
  const double w = 15.7 * kMm, h = 30 * kMm, dr_min = 0.05 * kMm;
  const GradedLayout uniform = lay_out_graded(GradedSpacing{dr_min, dr_min, 1.1}, 0, w, 0, h);
  const double n_uniform = static_cast<double>(uniform.size());
  EXPECT_EQ(uniform.size(), 314u * 600u);
  std::printf("\n| layout (15.7 x 30 mm, dr_min 0.05 mm) | rows | particles | ratio to uniform |"
              " graded band [mm] | last row / nominal | max neighbour ratio |\n"
              "|---|---|---|---|---|---|---|\n");
  std::printf("| uniform 0.05 mm | %zu | %zu | 1.000 | - | 1.000 | 1.000 |\n",
              uniform.row_thickness.size(), uniform.size());
  for (double dr_max : {0.2 * kMm, 0.4 * kMm}) {
    for (double g : {1.05, 1.1, 1.2}) {
      const GradedSpacing s{dr_min, dr_max, g};
      const GradedLayout l = lay_out_graded(s, 0, w, 0, h);
      const double worst = check_layout(s, 0, w, 0, h);
      // Thickness of the graded band (rows below dr_max, the adjusted last row excluded).
      double band = 0.0;
      for (std::size_t k = 0; k + 1 < l.row_thickness.size(); ++k) {
        if (l.row_thickness[k] < dr_max) band += l.row_thickness[k];
      }
      const double last = l.row_thickness.back();
      const double nom = nominal_rows(s, l.row_thickness.size()).back();
      std::printf("| graded g = %.2f, dr_max = %.1f mm | %zu | %zu | %.3f | %.3f | %.3f | %.3f |\n",
                  g, dr_max / kMm, l.row_thickness.size(), l.size(),
                  static_cast<double>(l.size()) / n_uniform, band / kMm, last / nom, worst);
      EXPECT_LT(static_cast<double>(l.size()), n_uniform);
      EXPECT_NEAR(total_area(l) / (w * h), 1.0, 1e-12);
    }
  }
}

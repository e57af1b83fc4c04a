// Graded target spacing and initial particle layout (spacing_field.hpp).
#include "particles/spacing_field.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace boilcht::fluid {

namespace {

[[noreturn]] void fail(const std::string& what, double value) {
  std::ostringstream out;
  out.precision(17);
  out << "GradedSpacing: " << what << " (got " << value << ")";
  throw std::invalid_argument(out.str());
}

// Compensated (Neumaier) running sum: row edges to ~1 ulp however many rows are stacked, so the
// last row absorbs no accumulated round-off and a uniform column comes out as an exact lattice.
struct Sum {
  double s = 0.0, c = 0.0;
  void add(double v) {
    const double t = s + v;
    c += std::abs(s) >= std::abs(v) ? (s - t) + v : (v - t) + s;
    s = t;
  }
  double value() const { return s + c; }
};

// Next nominal row thickness.
double next_row(const GradedSpacing& spec, double current) {
  return std::min(spec.growth_ratio * current, spec.dr_max_m);
}

}  // namespace

void validate(const GradedSpacing& spec) {
  if (!std::isfinite(spec.dr_min_m) || !(spec.dr_min_m > 0.0)) {
    fail("dr_min_m must be finite and > 0", spec.dr_min_m);
  }
  if (!std::isfinite(spec.dr_max_m) || !(spec.dr_max_m >= spec.dr_min_m)) {
    fail("dr_max_m must be finite and >= dr_min_m = " + std::to_string(spec.dr_min_m),
         spec.dr_max_m);
  }
  if (!(spec.growth_ratio > 1.0) || !(spec.growth_ratio <= 1.5)) {
    fail("growth_ratio must be in (1, 1.5]", spec.growth_ratio);
  }
}

double target_spacing(const GradedSpacing& spec, double distance_m) {
  validate(spec);
  if (!std::isfinite(distance_m) || !(distance_m >= 0.0)) {
    fail("distance from the wall must be finite and >= 0", distance_m);
  }
  double start = 0.0;
  double dr = spec.dr_min_m;
  while (dr < spec.dr_max_m && start + dr <= distance_m) {
    start += dr;
    dr = next_row(spec, dr);
  }
  return dr;
}

std::vector<double> graded_rows(const GradedSpacing& spec, double height_m) {
  validate(spec);
  if (!std::isfinite(height_m) || !(height_m >= spec.dr_min_m)) {
    fail("height must be finite and >= dr_min_m = " + std::to_string(spec.dr_min_m), height_m);
  }
  std::vector<double> rows;
  Sum sum;  // S_m
  double sum_before_last = 0.0;
  double dr = spec.dr_min_m;
  while (sum.value() + dr <= height_m) {
    rows.push_back(dr);
    sum_before_last = sum.value();
    sum.add(dr);
    dr = next_row(spec, dr);
  }
  // rows is non-empty (dr_min <= height); dr is the nominal Δr_m of the first row that did not fit.
  const double t = height_m - sum.value();
  const double previous = rows.back();
  // Option (a): an extra row of thickness t, deviation Δr_m/t; option (b): widen the last row,
  // deviation 1 + t/Δr_{m−1}. Pick the smaller deviation.
  const bool add_row = t > 0.0 && dr / t <= 1.0 + t / previous;
  if (add_row) {
    rows.push_back(t);
  } else {
    rows.back() = height_m - sum_before_last;
  }
  return rows;
}

GradedLayout lay_out_graded(const GradedSpacing& spec, double x_min, double x_max, double y_min,
                            double y_max) {
  validate(spec);
  if (!std::isfinite(x_min) || !std::isfinite(x_max) || !(x_max > x_min)) {
    fail("x_max must be finite and > x_min = " + std::to_string(x_min), x_max);
  }
  if (!std::isfinite(y_min) || !std::isfinite(y_max) || !(y_max > y_min)) {
    fail("y_max must be finite and > y_min = " + std::to_string(y_min), y_max);
  }
  const double width = x_max - x_min;
  const double height = y_max - y_min;

  GradedLayout out;
  out.row_thickness = graded_rows(spec, height);
  const std::size_t n_rows = out.row_thickness.size();
  out.row_count.resize(n_rows);
  std::size_t total = 0;
  for (std::size_t k = 0; k < n_rows; ++k) {
    const double n = std::round(width / out.row_thickness[k]);
    out.row_count[k] = n < 1.0 ? std::size_t{1} : static_cast<std::size_t>(n);
    total += out.row_count[k];
  }
  out.x.reserve(total);
  out.y.reserve(total);
  out.spacing.reserve(total);
  out.spacing_x.reserve(total);
  out.spacing_y.reserve(total);
  out.row.reserve(total);

  Sum edge;  // distance of the row's bottom edge from y_min
  for (std::size_t k = 0; k < n_rows; ++k) {
    const double h = out.row_thickness[k];
    const double bottom = y_min + edge.value();
    edge.add(h);
    const double top = (k + 1 == n_rows) ? y_max : y_min + edge.value();
    const double yc = 0.5 * (bottom + top);
    const std::size_t n = out.row_count[k];
    const double sx = width / static_cast<double>(n);
    const double s = std::sqrt(sx * h);
    for (std::size_t i = 0; i < n; ++i) {
      out.x.push_back(x_min + (static_cast<double>(i) + 0.5) * sx);
      out.y.push_back(yc);
      out.spacing.push_back(s);
      out.spacing_x.push_back(sx);
      out.spacing_y.push_back(h);
      out.row.push_back(k);
    }
  }
  return out;
}

}  // namespace boilcht::fluid

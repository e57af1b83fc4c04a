// Particle quality of a dam break (Martin & Moyce 1952 geometry, a = 57.15 mm, Δr = a/20, to
// T = t sqrt(2g/a) = 3), for the ALE particle-quality test (issue 5, method.md §3 step R, §8
// "particle clustering"): after every step, the smallest fluid–fluid distance over the target
// spacing, and the spread of the number density n_i/n⁰ − 1 (the solver's kernel, radius
// re_number_density Δr_t, wall and dummy particles included, n⁰ the solver's lattice value) over
// the fluid points off the free surface. Until the ALE population review this sum used
// w = r_e/r − 1 (the "standard" kernel) against the seed kernel's n⁰: a lattice read +0.07, and a
// single pair at 0.52 Δr_t gave +0.45 where the solver's own n at r* read −0.02 (Lagrangian dam
// break, T = 1.43); the test comments give that reading in brackets, as history.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "dam_break_front.hpp"
#include "kernel.hpp"
#include "neighbour_search.hpp"

namespace boilcht::fluid::testing {

constexpr double kDamA = 0.05715;  // column width a, m

inline FluidConfig dam_break_config(const std::string& motion) {
  FluidConfig c = dam_break_tank(kDamA, 20);
  c.domain.y_max = 4.0 * kDamA;  // room for the splash at the far wall
  c.motion = motion;
  return c;
}

struct QualityTrace {
  double t_reached = 0.0;       // T = t sqrt(2g/a) at the end (or at the failure)
  std::string failure;          // empty when the run reached T = 3
  double min_distance = std::numeric_limits<double>::infinity();  // min over the run, / Δr_t
  double nd_low = 0.0, nd_high = 0.0;  // min / max over the run of n_i/n⁰ − 1 (off the surface)
  double mass_change = 0.0;     // |M − M₀|/M₀ at the end
  std::size_t inserted = 0, merged = 0;
  // Where and when the smallest distance and the largest n occurred (T, x/a, y/a; surface pair?).
  double min_at_t = 0.0, min_at_x = 0.0, min_at_y = 0.0, high_at_t = 0.0, high_at_x = 0.0, high_at_y = 0.0;
  bool min_on_surface = false;
};

// One sample of the current state: min distance / Δr_t and the number-density extremes.
inline void sample(const FluidSolver& s, const FluidConfig& c, NeighbourList& nl, std::vector<double>& radius,
                   QualityTrace& q) {
  const ParticleSet& ps = s.particles();
  const Kernel kernel = make_kernel(c.kernel);
  const double dr = c.spacing_m, re = c.re_number_density * dr, n0 = s.reference_number_density();
  radius.assign(ps.size(), re);
  const Periodicity none;
  nl.build(ps.x, ps.y, radius, none);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    double n = 0.0;
    for (const auto jj : nl.of(i)) {
      const auto j = static_cast<std::size_t>(jj);
      const double r = std::hypot(ps.x[j] - ps.x[i], ps.y[j] - ps.y[i]);
      if (ps.kind[j] == Kind::fluid && r / dr < q.min_distance) {
        q.min_distance = r / dr;
        q.min_at_t = s.time_s();
        q.min_at_x = ps.x[i] / kDamA;
        q.min_at_y = ps.y[i] / kDamA;
        q.min_on_surface = ps.free_surface[i] != 0 || ps.free_surface[j] != 0;
      }
      if (j != i) n += kernel(r, re);  // method.md §2
    }
    if (ps.free_surface[i]) continue;
    q.nd_low = std::min(q.nd_low, n / n0 - 1.0);
    if (n / n0 - 1.0 > q.nd_high) {
      q.nd_high = n / n0 - 1.0;
      q.high_at_t = s.time_s();
      q.high_at_x = ps.x[i] / kDamA;
      q.high_at_y = ps.y[i] / kDamA;
    }
  }
}

inline QualityTrace dam_break_quality(const FluidConfig& c) {
  QualityTrace q;
  FluidSolver s(c);
  const double scale = std::sqrt(2.0 * 9.80665 / kDamA), t_end = 3.0 / scale;
  const double mass0 = s.fluid_mass_kg_m();
  NeighbourList nl;
  std::vector<double> radius;
  try {
    while (s.time_s() < t_end) {
      s.step(std::min(s.max_dt(), t_end - s.time_s() + 1e-12));
      q.inserted += s.last_step().particles_inserted;
      q.merged += s.last_step().particles_merged;
      sample(s, c, nl, radius, q);
    }
  } catch (const FluidFailure& e) {
    q.failure = e.what();
  }
  q.t_reached = s.time_s() * scale;
  q.mass_change = std::abs(s.fluid_mass_kg_m() - mass0) / mass0;
  std::printf("dam break, motion %s: reached T = %.3f%s; min distance %.4f Δr_t, n/n0 - 1 in [%.3f, %.3f] off the "
              "surface; %zu inserted, %zu merged, mass change %.2e\n",
              c.motion.c_str(), q.t_reached, q.failure.empty() ? "" : (" (" + q.failure + ")").c_str(), q.min_distance,
              q.nd_low, q.nd_high, q.inserted, q.merged, q.mass_change);
  const double sc = std::sqrt(2.0 * 9.80665 / kDamA);
  std::printf("  smallest distance at T = %.3f, (x, y)/a = (%.2f, %.2f)%s; largest n at T = %.3f, (x, y)/a = (%.2f, %.2f)\n",
              q.min_at_t * sc, q.min_at_x, q.min_at_y, q.min_on_surface ? ", a free-surface pair" : "",
              q.high_at_t * sc, q.high_at_x, q.high_at_y);
  return q;
}

}  // namespace boilcht::fluid::testing

// Particle quality of a dam break (Martin & Moyce 1952 geometry, a = 57.15 mm, Δr = a/20, to
// T = t sqrt(2g/a) = 3), for the ALE particle-quality test (issue 5, method.md §3 step R, §8
// "particle clustering"): after every step, the smallest fluid–fluid distance over the target
// spacing (of all pairs, and of the pairs off the free surface), and the number density of every fluid point off the free surface, area-weighted,
// n_i = Σ_j (Δr_j/Δr_t)² w(r_ij) (the solver's kernel, radius re_number_density Δr_t, wall and
// dummy particles included), against the solver's lattice n⁰: on points of one size it is eq. 7;
// a split pair of children (Δr_t/√2 each) counts as the one point it replaced, so the measure
// reads how well the points tile the fluid and not how many there are. Two statistics of
// n_i/n⁰ − 1 over the run: its extremes (single points: both motions reach them at the floor
// behind the surge front), and its spread, the RMS over the points of a step, largest over the
// run. History: until the ALE population review the sum used w = r_e/r − 1 (the "standard"
// kernel) against the seed kernel's n⁰ (a lattice read +0.07); until session 16 the points were
// counted unweighted and the spread was the extremes' difference; the test comments give those
// readings as history.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "dam_break_front.hpp"
#include "particles/kernel.hpp"
#include "particles/neighbour_search.hpp"

namespace boilcht::fluid::testing {

constexpr double kDamA = 0.05715;  // column width a, m

inline FluidConfig dam_break_config(Motion motion) {
  FluidConfig c = dam_break_tank(kDamA, 20);
  c.domain.y_max = 4.0 * kDamA;  // room for the splash at the far wall
  c.motion = motion;
  return c;
}

struct QualityTrace {
  double t_reached = 0.0;       // T = t sqrt(2g/a) at the end (or at the failure)
  std::string failure;          // empty when the run reached T = 3
  double min_distance = std::numeric_limits<double>::infinity();  // min over the run, / Δr_t
  // The same over the pairs of which neither point is on the free surface.
  double min_distance_bulk = std::numeric_limits<double>::infinity();
  double nd_low = 0.0, nd_high = 0.0;  // min / max over the run of n_i/n⁰ − 1 (off the surface)
  double nd_rms_max = 0.0;      // largest over the run of the RMS of n_i/n⁰ − 1 over a step's points
  double nd_rms_sum = 0.0;      // sum over the samples of that RMS (its mean: / samples)
  std::size_t samples = 0;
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
  const Kernel kernel(KernelType::seed);
  const double dr = c.spacing_m, re = c.re_number_density * dr, n0 = s.reference_number_density();
  radius.assign(ps.size(), re);
  const Periodicity none;
  nl.build(ps.x, ps.y, radius, none);
  double sum_sq = 0.0;
  std::size_t count = 0;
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
      if (ps.kind[j] == Kind::fluid && ps.free_surface[i] == 0 && ps.free_surface[j] == 0 && j != i)
        q.min_distance_bulk = std::min(q.min_distance_bulk, r / dr);
      const double area = (ps.spacing[j] / dr) * (ps.spacing[j] / dr);
      if (j != i) n += area * kernel(r, re);  // method.md §2, eq. 7 area-weighted
    }
    if (ps.free_surface[i]) continue;
    sum_sq += (n / n0 - 1.0) * (n / n0 - 1.0);
    ++count;
    q.nd_low = std::min(q.nd_low, n / n0 - 1.0);
    if (n / n0 - 1.0 > q.nd_high) {
      q.nd_high = n / n0 - 1.0;
      q.high_at_t = s.time_s();
      q.high_at_x = ps.x[i] / kDamA;
      q.high_at_y = ps.y[i] / kDamA;
    }
  }
  if (count == 0) return;
  const double rms = std::sqrt(sum_sq / static_cast<double>(count));
  q.nd_rms_max = std::max(q.nd_rms_max, rms);
  q.nd_rms_sum += rms;
  ++q.samples;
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
  std::printf("dam break, motion %s: reached T = %.3f%s; min distance %.4f Δr_t (%.4f off the surface), n/n0 - 1 in [%.3f, %.3f] off the "
              "surface, RMS at most %.4f (mean %.4f); %zu inserted, %zu merged, mass change %.2e\n",
              std::string(name_of(c.motion)).c_str(), q.t_reached, q.failure.empty() ? "" : (" (" + q.failure + ")").c_str(), q.min_distance, q.min_distance_bulk,
              q.nd_low, q.nd_high, q.nd_rms_max, q.samples ? q.nd_rms_sum / static_cast<double>(q.samples) : 0.0, q.inserted, q.merged, q.mass_change);
  const double sc = std::sqrt(2.0 * 9.80665 / kDamA);
  std::printf("  smallest distance at T = %.3f, (x, y)/a = (%.2f, %.2f)%s; largest n at T = %.3f, (x, y)/a = (%.2f, %.2f)\n",
              q.min_at_t * sc, q.min_at_x, q.min_at_y, q.min_on_surface ? ", a free-surface pair" : "",
              q.high_at_t * sc, q.high_at_x, q.high_at_y);
  return q;
}

}  // namespace boilcht::fluid::testing

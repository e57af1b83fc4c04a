// Test support: a static steam bubble in saturated water (R = 0.5 mm, closed 2 mm box, no
// gravity, R/Δr = per_radius), `steps` steps at the solver's own Δt: the time mean over the
// second half of the steps of the Laplace jump against σ/R, the parasitic capillary number, the centroid drift
// and the change of the vapour's Voronoi area (see test_static_bubble.cpp for the measures). Used by the test and by
// bench_fluid_tradeoff.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "two_phase_blocks.hpp"
#include "vapour_area.hpp"

namespace boilcht::fluid::testing {

struct BubbleResult {
  double mean_dp_rel, ca, drift_dr;
  double voronoi_area_change;  // the vapour particles' Voronoi area at the end / at the start − 1
  long vapour0, vapour1;
  double cpu_s;  // process CPU time of the run
};

// The set-up: a steam disc of radius kStaticBubbleRadius_m in the middle of a closed box of four
// radii of saturated water, 1 thread.
inline constexpr double kStaticBubbleRadius_m = 0.5e-3;
inline FluidConfig static_bubble_config(double density_ratio, int per_radius, Compatibility compatibility) {
  const double radius = kStaticBubbleRadius_m, side = 4.0 * radius;
  FluidConfig c;
  c.domain = {0.0, 0.0, side, side};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.gravity_y_m_s2 = 0.0;
  // Saturated water at 1 atm, IAPWS-95 (shared/reference/sat_water_1atm.csv).
  c.liquid = water::kSaturation1atm.liquid;
  c.vapour.density_kg_m3 = c.liquid.density_kg_m3 / density_ratio;
  c.spacing_m = radius / per_radius;
  c.threads = 1;
  c.pressure.compatibility = compatibility;
  c.blocks = boilcht::fluid::testing::disc_in_box(Phase::vapour, 0.5 * side, 0.5 * side, radius, c.domain,
                                                  water::kSaturation1atm.temperature_K);
  return c;
}

inline BubbleResult static_bubble(double density_ratio, int per_radius = 10, Compatibility compatibility = Compatibility::none,
                                  int steps = 1000) {
  const FluidConfig c = static_bubble_config(density_ratio, per_radius, compatibility);
  const double radius = kStaticBubbleRadius_m, dr = c.spacing_m, side = c.domain.x_max - c.domain.x_min;
  const std::clock_t cpu0 = std::clock();
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  const double sigma = c.surface_tension_N_m, jump = sigma / radius;
  auto centroid = [&](double& cx, double& cy) {
    long nv = 0;
    cx = cy = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::fluid && p.phase[i] == Phase::vapour) {
        cx += p.x[i];
        cy += p.y[i];
        ++nv;
      }
    cx /= static_cast<double>(nv);
    cy /= static_cast<double>(nv);
    return nv;
  };
  double cx0 = 0.0, cy0 = 0.0;
  BubbleResult r{};
  r.vapour0 = centroid(cx0, cy0);
  const double voronoi0 = vapour_voronoi_area(p, dr);
  double dp_sum = 0.0;
  for (int k = 1; k <= steps; ++k) {
    s.step(s.max_dt());
    if (k <= steps / 2) continue;
    double pin = 0.0, pout = 0.0;
    int nin = 0, nout = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fluid) continue;
      if (p.phase[i] == Phase::vapour && std::hypot(p.x[i] - cx0, p.y[i] - cy0) < 0.5 * radius) {
        pin += p.pressure[i];
        ++nin;
      }
      const double rc = std::hypot(p.x[i] - 0.5 * side, p.y[i] - 0.5 * side);
      if (p.phase[i] == Phase::liquid && rc > 1.5 * radius && rc < 1.9 * radius) {
        pout += p.pressure[i];
        ++nout;
      }
    }
    dp_sum += (pin / nin - pout / nout) / jump;
  }
  r.mean_dp_rel = dp_sum / (steps / 2) - 1.0;
  r.ca = c.liquid.viscosity_Pa_s * largest_fluid_speed(p) / sigma;
  double cx = 0.0, cy = 0.0;
  r.vapour1 = centroid(cx, cy);
  r.drift_dr = std::hypot(cx - cx0, cy - cy0) / dr;
  r.voronoi_area_change = vapour_voronoi_area(p, dr) / voronoi0 - 1.0;
  r.cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return r;
}

// Frame by frame, as the verification reads it: every `frame_s` the jump of that frame
// (P̄_vapour(r < R/2) − P̄_liquid(1.5 R < r < 1.9 R), not time-averaged) against σ/R, the
// capillary number of the largest speed and the vapour's Voronoi area change.
struct BubbleFrame {
  double t_s, jump_rel, ca, area_change;
};

inline std::vector<BubbleFrame> static_bubble_frames(FluidConfig c, double end_s, double frame_s) {
  const double radius = kStaticBubbleRadius_m, dr = c.spacing_m, side = c.domain.x_max - c.domain.x_min;
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  const double sigma = c.surface_tension_N_m, jump = sigma / radius;
  const double voronoi0 = vapour_voronoi_area(p, dr);
  std::vector<BubbleFrame> frames;
  double next = frame_s;
  while (s.time_s() < end_s * (1.0 - 1e-9)) {
    s.step(s.max_dt());
    if (s.time_s() < next * (1.0 - 1e-9)) continue;
    next += frame_s;
    double pin = 0.0, pout = 0.0;
    int nin = 0, nout = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fluid) continue;
      const double rc = std::hypot(p.x[i] - 0.5 * side, p.y[i] - 0.5 * side);
      if (p.phase[i] == Phase::vapour && rc < 0.5 * radius) {
        pin += p.pressure[i];
        ++nin;
      }
      if (p.phase[i] == Phase::liquid && rc > 1.5 * radius && rc < 1.9 * radius) {
        pout += p.pressure[i];
        ++nout;
      }
    }
    frames.push_back({s.time_s(), (pin / nin - pout / nout) / jump - 1.0,
                      c.liquid.viscosity_Pa_s * largest_fluid_speed(p) / sigma, vapour_voronoi_area(p, dr) / voronoi0 - 1.0});
    std::printf("R/dr %.0f t %.4f s: jump %+.4f Ca %.2e area %+.4f\n", radius / dr, frames.back().t_s,
                frames.back().jump_rel, frames.back().ca, frames.back().area_change);
    std::fflush(stdout);
  }
  return frames;
}

}  // namespace boilcht::fluid::testing

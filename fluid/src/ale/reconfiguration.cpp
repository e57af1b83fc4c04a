// Phase R of MPS-MAFL (method.md §3 step R, seed §2.4): the new computing-point positions.
#include <algorithm>
#include <cmath>

#include "ale/ale_motion.hpp"
#include "ale/point_population.hpp"

namespace boilcht::fluid {

Motion motion_mode(const FluidConfig& c) {
  if (!limits::mafl_max_courant.contains(c.ale.max_courant))
    throw ConfigError("fluid: ale.max_courant must lie in " + limits::mafl_max_courant.text() +
                      " (the MAFL stencil holds one upstream cell)");
  if (!limits::shift_coefficient.contains(c.ale.shift_coefficient))
    throw ConfigError("fluid: ale.shift_coefficient must lie in " + limits::shift_coefficient.text());
  if (!limits::max_shift_ratio.contains(c.ale.max_shift_ratio) || c.ale.max_shift_ratio > c.ale.max_courant)
    throw ConfigError("fluid: ale.max_shift_ratio must lie in [0, ale.max_courant] (q of a shifted point is |δr|/Δr)");
  return c.motion;
}

AleMotion::AleMotion(const FluidConfig& c)
    : motion_(motion_mode(c)),
      shift_coefficient_(c.ale.shift_coefficient),
      max_shift_ratio_(c.ale.max_shift_ratio),
      max_courant_(c.ale.max_courant),
      guard_ratio_(c.collision.distance_ratio),
      flow_scaled_shift_(c.ale.shift_scaling == ShiftScaling::flow),
      slip_extension_(c.ale.wall_extension == WallExtension::slip),
      free_slip_(free_slip_sides(c)) {}

void AleMotion::resize(std::size_t n) {
  for (auto* a : {&x_new_, &y_new_, &ua_, &va_, &nd_, &gnx_, &gny_, &f_old_, &f_old_v_, &f_old_t_, &f_new_,
                  &disp_x_, &disp_y_, &courant_, &ratio_})
    a->assign(n, 0.0);
  source_.assign(n, -1);
  phase_.assign(n, 0);  // single phase: the wall ghosts take part in every fit
}

void AleMotion::follow_population(std::span<const std::size_t> origin) {
  if (disp_x_.empty()) return;
  for (auto* a : {&disp_x_, &disp_y_, &courant_}) remap(*a, origin);
}

void AleMotion::clear_diagnostics(std::size_t n) {
  for (auto* a : {&disp_x_, &disp_y_, &courant_}) a->assign(n, 0.0);
}

Cloud AleMotion::cloud(const ParticleSet& ps, const Periodicity& periodicity, const Kernel& kernel) const {
  return Cloud{ps.x, ps.y, ps.spacing, &neighbours_, periodicity, kernel};
}

void AleMotion::reconfigure(const ParticleSet& ps, double dt, std::span<const double> x_n, std::span<const double> y_n,
                            const Periodicity& periodicity, const Kernel& kernel, double k_nd) {
  const std::size_t n = ps.size();
  const Cloud c = cloud(ps, periodicity, kernel);
  if (motion_ == Motion::ale) shift_gradient(c, k_nd);
  // "flow" scaling: the step's shift times U Δt/Δr_i (U the largest fluid speed).
  const double flow_length = flow_scaled_shift_ ? largest_fluid_speed(ps) * dt : 0.0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double xn = ps.x[i], yn = ps.y[i];  // solids, and Lagrangian free-surface points: r^L
    if (ps.kind[i] == Kind::fluid) {
      if (motion_ == Motion::eulerian) {
        xn = x_n[i];
        yn = y_n[i];
      } else if (motion_ == Motion::ale && !ps.free_surface[i]) {
        const double dr = ps.spacing[i];
        double sx = 0.0, sy = 0.0;
        shift(i, dr, flow_scaled_shift_ ? flow_length / dr : 1.0, sx, sy);
        if (touches_free_surface(ps, c, i, k_nd) || closes_a_pair(c, i, sx, sy)) sx = sy = 0.0;
        xn = periodicity.wrap(ps.x[i] + sx);
        yn = ps.y[i] + sy;
      }
    }
    x_new_[i] = xn;
    y_new_[i] = yn;
    disp_x_[i] = periodicity.dx(ps.x[i], xn);
    disp_y_[i] = yn - ps.y[i];
  }
}

void AleMotion::shift_gradient(const Cloud& c, double k_nd) {
  number_density(c, k_nd, nd_);
  const std::size_t n = nd_.size();
  // Concentration gradient: eq. 6 with the difference Δr_j/Δr_i on every pair, (d/n_i) Σ (Δr_j/Δr_i)
  // r_ij/r_ij² w_ij: 1 on a uniform cloud; on a graded one a row of finer, nearer points weighs
  // in by its points' own width, so the rows of a resting grading balance. Measured (the graded
  // layer of test_graded_cloud.cpp in ALE, at rest): with the difference 1 a point leaves through
  // the wall at t = 0.44 s, with ½(Δr_i + Δr_j)/Δr_i too; with Δr_j/Δr_i the largest drift over
  // 1 s is 0.117 Δr_i (with the eq. 6 gradient of n, blind to a close pair: 0.154 Δr_i).
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double si = c.spacing[i];
    auto width = [&](std::size_t j) { return c.spacing[j] / si; };
    gradient_at(c, k_nd, i, 0.0, nd_[i], all_neighbours, width, gnx_[i], gny_[i]);
  }
}

void AleMotion::shift(std::size_t i, double dr, double strength, double& sx, double& sy) const {
  // Shift toward uniform spacing (method.md §3 R; particle shifting, Xu et al. 2009):
  // δr = −C s Δr² G_i (G_i from shift_gradient, s = strength: 1, or U Δt/Δr for "flow"), capped
  // so that q = |δr|/Δr ≤ max_shift_ratio.
  sx = sy = 0.0;
  if (!(strength > 0.0)) return;
  const double scale = 1.0 / strength;  // one divisor: "step" (s = 1) keeps its arithmetic
  sx = -shift_coefficient_ * dr * dr * gnx_[i] / scale;
  sy = -shift_coefficient_ * dr * dr * gny_[i] / scale;
  const double s = std::hypot(sx, sy), cap = max_shift_ratio_ * dr;
  if (s > cap) {
    sx *= cap / s;
    sy *= cap / s;
  }
}

bool AleMotion::closes_a_pair(const Cloud& c, std::size_t i, double sx, double sy) const {
  // The shift must not undo the collision model of the Lagrangian phase (pairs kept beyond
  // collision_distance_ratio Δr, method.md §8 "collision or anti-clustering"): a shift that brings
  // i closer than that to a neighbour at r^L, and closer than it was, is not made. Measured: the
  // ALE dam break with the default population stopped at T = 1.35 without it and runs through
  // T = 3 with it; without population the smallest distance went 0.424 → 0.5002 Δr_t; the ALE
  // cavity (20 × 20, C = 0.2) 11.6 % / 6.6 % → 4.4 % / 6.0 % against Ghia. Both points of a pair
  // shift at once, each checked against the other's r^L: each may take half of the pair's excess
  // over the limit (keep below). With the full excess to each, the ALE dam break without
  // population ended at 0.4994 Δr_t (an interior pair); with half, 0.5010 Δr_t.
  bool closes = false;
  for_each_pair(c, 2.0 * guard_ratio_, i, all_neighbours, [&](const Pair& p) {
    const double lim = guard_ratio_ * 0.5 * (c.spacing[i] + c.spacing[p.j]);
    // j shifts in the same phase, from its r^L as i from its own: each of the two may close the
    // pair by half of its excess over the limit at most, so that together they stay beyond it.
    const double ex = p.dx - sx, ey = p.dy - sy, r2 = ex * ex + ey * ey;
    const double keep = 0.5 * (lim + std::sqrt(p.r2));
    if (r2 < keep * keep && r2 < p.r2) closes = true;
  });
  return closes;
}

bool AleMotion::touches_free_surface(const ParticleSet& ps, const Cloud& c, std::size_t i, double k_nd) const {
  // Next to the free surface ⟨∇n⟩ is the surface's own deficit, not a spacing error: a shift there
  // pushes the row under the surface into the (Lagrangian) surface points, so the band within
  // the number-density radius of a surface point stays Lagrangian too (removing only the normal
  // component, Lind et al. 2012, carried points along thin tongues to their tips: cases/README.md).
  bool touches = false;
  auto on_surface = [&](std::size_t j) { return ps.kind[j] == Kind::fluid && ps.free_surface[j] != 0; };
  for_each_pair(c, k_nd, i, on_surface, [&](const Pair&) { touches = true; });
  return touches;
}

}  // namespace boilcht::fluid

// Phase R of MPS-MAFL (method.md §3 step R, seed §2.4): the new computing-point positions.
#include <algorithm>
#include <cmath>

#include "ale_motion.hpp"
#include "point_population.hpp"

namespace boilcht::fluid {

Motion motion_mode(const FluidConfig& c) {
  if (!(c.mafl_max_courant > 0.0 && c.mafl_max_courant <= 1.0))
    throw ConfigError("fluid: mafl_max_courant must lie in (0, 1] (the MAFL stencil holds one upstream cell)");
  if (!(c.shift_coefficient >= 0.0 && std::isfinite(c.shift_coefficient)))
    throw ConfigError("fluid: shift_coefficient must be a finite value >= 0");
  if (!(c.max_shift_ratio >= 0.0 && c.max_shift_ratio <= c.mafl_max_courant))
    throw ConfigError("fluid: max_shift_ratio must lie in [0, mafl_max_courant] (q of a shifted point is |δr|/Δr)");
  if (c.motion == "lagrangian") return Motion::lagrangian;
  if (c.motion == "eulerian") return Motion::eulerian;
  if (c.motion == "ale") return Motion::ale;
  throw ConfigError("fluid: motion must be \"lagrangian\", \"eulerian\" or \"ale\" (got \"" + c.motion + "\")");
}

AleMotion::AleMotion(const FluidConfig& c)
    : motion_(motion_mode(c)),
      shift_coefficient_(c.shift_coefficient),
      max_shift_ratio_(c.max_shift_ratio),
      max_courant_(c.mafl_max_courant),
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

void AleMotion::reconfigure(const ParticleSet& ps, std::span<const double> x_n, std::span<const double> y_n,
                            const Periodicity& periodicity, const Kernel& kernel, double k_nd, double n0) {
  const std::size_t n = ps.size();
  const Cloud c = cloud(ps, periodicity, kernel);
  if (motion_ == Motion::ale) {
    number_density(c, k_nd, nd_);
    gradient(c, k_nd, nd_, nd_, false, gnx_, gny_);  // ⟨∇n⟩ by eq. 6
  }
  auto is_solid = [&](std::size_t j) { return ps.kind[j] != Kind::fluid; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double xn = ps.x[i], yn = ps.y[i];  // solids, and Lagrangian free-surface points: r^L
    if (ps.kind[i] == Kind::fluid) {
      bool fixed = motion_ == Motion::eulerian;
      if (motion_ == Motion::ale && !ps.free_surface[i]) {
        bool near_wall = false;
        for_each_pair(c, k_nd, i, is_solid, [&](const Pair&) { near_wall = true; });
        if (near_wall) {
          fixed = true;
        } else {
          // Shift toward uniform spacing (method.md §3 R; particle shifting, Xu et al. 2009):
          // δr = −C Δr² ⟨∇n⟩/n⁰, capped so that q = |δr|/Δr ≤ max_shift_ratio.
          const double dr = ps.spacing[i];
          double sx = -shift_coefficient_ * dr * dr * gnx_[i] / n0;
          double sy = -shift_coefficient_ * dr * dr * gny_[i] / n0;
          const double s = std::hypot(sx, sy), cap = max_shift_ratio_ * dr;
          if (s > cap) {
            sx *= cap / s;
            sy *= cap / s;
          }
          xn = periodicity.wrap(ps.x[i] + sx);
          yn = ps.y[i] + sy;
        }
      }
      if (fixed) {
        xn = x_n[i];
        yn = y_n[i];
      }
    }
    x_new_[i] = xn;
    y_new_[i] = yn;
    disp_x_[i] = periodicity.dx(ps.x[i], xn);
    disp_y_[i] = yn - ps.y[i];
  }
}

}  // namespace boilcht::fluid

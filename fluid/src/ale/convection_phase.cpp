// Phase C of MPS-MAFL (method.md §3 step C, seed §2.5, eq. 4): f(r^{n+1}) = f(r^L − Δt u^a) by the
// MaflConvection operator, built once per step on the Lagrangian cloud and applied to u, v, T.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ale/ale_motion.hpp"

namespace boilcht::fluid {

void AleMotion::search(const ParticleSet& ps, std::span<const double> search_radius,
                       const Periodicity& periodicity) {
  if (source_.size() != ps.size()) resize(ps.size());
  neighbours_.build(ps.x, ps.y, search_radius, periodicity);
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j)
    source_[j] = ps.kind[j] == Kind::fluid ? -1 : mirror_source(ps, periodicity, j);
}

std::ptrdiff_t AleMotion::mirror_source(const ParticleSet& ps, const Periodicity& periodicity,
                                        std::size_t j) const {
  // Image of j about the wall surface, r_j + 2 d_j n (a corner particle, n = 0, is its own image).
  const double d = ps.wall_depth[j];
  const double mx = ps.x[j] + 2.0 * d * ps.wall_normal_x[j], my = ps.y[j] + 2.0 * d * ps.wall_normal_y[j];
  auto dist2 = [&](std::size_t k) {
    const double dx = periodicity.dx(mx, ps.x[k]), dy = ps.y[k] - my;
    return dx * dx + dy * dy;
  };
  // Greedy descent toward the image: the image of a deep dummy lies beyond one search radius.
  std::size_t at = j;
  double best = dist2(j);
  for (bool moved = true; moved;) {
    moved = false;
    for (const auto kk : neighbours_.of(at)) {
      const auto k = static_cast<std::size_t>(kk);
      const double d2 = dist2(k);
      if (d2 < best) {
        best = d2;
        at = k;
        moved = true;
      }
    }
  }
  if (ps.kind[at] == Kind::fluid) return static_cast<std::ptrdiff_t>(at);
  std::ptrdiff_t found = -1;
  best = std::numeric_limits<double>::infinity();
  for (const auto kk : neighbours_.of(at)) {
    const auto k = static_cast<std::size_t>(kk);
    if (ps.kind[k] == Kind::fluid && dist2(k) < best) {
      best = dist2(k);
      found = kk;
    }
  }
  return found;
}

// Ghost values of solid particle j, mirrored about the wall from source i = source_[j] with
// m = ratio_[j]: no-slip velocity u_w − m (u_i − u_w); reflected velocity u_i − 2(u_i·n)n (at a
// corner, n = 0: −u_i) for a free-slip wall or when `reflect`; with wall_extension "slip" (not at
// a corner) u_w + (u_i − u_w)_t − m (u_i − u_w)_n, the tangential part even and the normal one as
// the no-slip image; temperature T_w − m (T_i − T_w) on a prescribed-temperature wall, T_i on an
// adiabatic one. Without a source: the wall velocity and the particle's own temperature.
void AleMotion::ghost_velocity(const ParticleSet& ps, std::span<const double> u, std::span<const double> v,
                               std::size_t j, bool reflect, double& gu, double& gv) const {
  gu = ps.wall_u[j];
  gv = ps.wall_v[j];
  if (source_[j] < 0) return;
  const auto i = static_cast<std::size_t>(source_[j]);
  const double nx = ps.wall_normal_x[j], ny = ps.wall_normal_y[j];
  const bool corner = nx == 0.0 && ny == 0.0;
  if (free_slip_[static_cast<std::size_t>(ps.side[j])] || reflect) {
    const double un = u[i] * nx + v[i] * ny;
    gu = corner ? -u[i] : u[i] - 2.0 * un * nx;
    gv = corner ? -v[i] : v[i] - 2.0 * un * ny;
    return;
  }
  const double ru = u[i] - gu, rv = v[i] - gv;
  if (slip_extension_ && !corner) {
    const double rn = ru * nx + rv * ny;
    gu += ru - (1.0 + ratio_[j]) * rn * nx;
    gv += rv - (1.0 + ratio_[j]) * rn * ny;
    return;
  }
  gu -= ratio_[j] * ru;
  gv -= ratio_[j] * rv;
}

double AleMotion::ghost_temperature(const ParticleSet& ps, std::size_t j) const {
  if (source_[j] < 0) return ps.temperature[j];
  const auto i = static_cast<std::size_t>(source_[j]);
  const double tw = ps.temperature[j];
  return ps.wall_thermal[j] == WallThermal::temperature ? tw - ratio_[j] * (ps.temperature[i] - tw)
                                                        : ps.temperature[i];
}

void AleMotion::mirror_velocity(const ParticleSet& ps, std::span<double> u, std::span<double> v) const {
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j)
    if (ps.kind[j] != Kind::fluid) ghost_velocity(ps, u, v, j, true, u[j], v[j]);
}

void AleMotion::convect(ParticleSet& ps, const Periodicity& periodicity, const Kernel& kernel, double dt,
                        double time_s) {
  const std::size_t n = ps.size();
  // u^a = (r^L − r^{n+1})/Δt; q = |u^a|Δt/Δr (seed: Courant number of the convection phase).
  std::ptrdiff_t worst = -1;
  double qmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ua_[i] = -disp_x_[i] / dt;
    va_[i] = -disp_y_[i] / dt;
    courant_[i] = std::hypot(disp_x_[i], disp_y_[i]) / ps.spacing[i];
    if (courant_[i] > qmax) {
      qmax = courant_[i];
      worst = static_cast<std::ptrdiff_t>(i);
    }
  }
  max_courant_seen_ = qmax;
  if (qmax > max_courant_) {
    std::ostringstream s;
    s << "MAFL convection: Courant number q = " << qmax << " > mafl_max_courant = " << max_courant_
      << " (reduce the time step courant factor)";
    const auto w = static_cast<std::size_t>(worst);
    throw FluidFailure(s.str(), worst, ps.x[w], ps.y[w], time_s);
  }
  MaflOptions options;
  options.max_courant = 1.0;  // checked above against the configured limit
  operator_.build(cloud(ps, periodicity, kernel), phase_, ua_, va_, dt, options);

#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j) {
    if (ps.kind[j] == Kind::fluid) {
      f_old_[j] = ps.u[j];
      f_old_v_[j] = ps.v[j];
      f_old_t_[j] = ps.temperature[j];
    } else {
      ghost_velocity(ps, ps.u, ps.v, j, false, f_old_[j], f_old_v_[j]);
      f_old_t_[j] = ghost_temperature(ps, j);
    }
  }
  auto convect_field = [&](const std::vector<double>& f_old, std::vector<double>& field) {
    operator_.apply(f_old, f_new_);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind[i] == Kind::fluid) field[i] = f_new_[i];
  };
  convect_field(f_old_, ps.u);
  convect_field(f_old_v_, ps.v);
  convect_field(f_old_t_, ps.temperature);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::fluid) {
      ps.x[i] = x_new_[i];
      ps.y[i] = y_new_[i];
    }
}

}  // namespace boilcht::fluid

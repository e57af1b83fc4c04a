#include "interface/surface_tension.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace boilcht::fluid {

namespace {

// n̂ = t_w sin θ − n_w cos θ on band particles next to a wall (WallAdhesion).
void apply_wall_adhesion(const Cloud& c, double ratio, std::span<const Kind> kind,
                         const WallAdhesion& a, InterfaceGeometry& g) {
  const std::size_t n = c.x.size();
  const double cos_t = std::cos(a.contact_angle_rad), sin_t = std::sin(a.contact_angle_rad);
  auto wall = [&](std::size_t j) { return kind[j] == Kind::wall; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.band[i]) continue;
    // n_w: kernel-weighted wall normal; d: distance of i from the wall surface (r_i − r_j)·n_j − depth_j.
    double wx = 0.0, wy = 0.0, d = std::numeric_limits<double>::infinity();
    for_each_pair(c, ratio, i, wall, [&](const Pair& p) {
      const double nx = a.normal_x[p.j], ny = a.normal_y[p.j];
      if (nx == 0.0 && ny == 0.0) return;  // corner particle: no normal
      wx += p.w * nx;
      wy += p.w * ny;
      d = std::min(d, -(p.dx * nx + p.dy * ny) - a.depth[p.j]);
    });
    const double wn = std::hypot(wx, wy);
    if (!(wn > 0.0) || !(d < a.thickness_ratio * c.spacing[i])) continue;
    wx /= wn;
    wy /= wn;
    const double along = g.normal_x[i] * wx + g.normal_y[i] * wy;
    double tx = g.normal_x[i] - along * wx, ty = g.normal_y[i] - along * wy;
    const double tn = std::hypot(tx, ty);
    if (!(tn > 1e-12)) continue;
    tx /= tn;
    ty /= tn;
    double mx = tx * sin_t - wx * cos_t, my = ty * sin_t - wy * cos_t;
    if (!a.curvature.empty() && sin_t > 0.0) {
      // The normal at the particle's height, not at the wall: turned by κ ℓ, ℓ = d / sin θ the arc
      // from the contact line up to height d, in the sense that carries n_w into t_w.
      const double turn = (wx * ty - wy * tx) > 0.0 ? 1.0 : -1.0;
      const double alpha = turn * a.curvature[i] * std::max(d, 0.0) / sin_t;
      const double ca = std::cos(alpha), sa = std::sin(alpha);
      const double rx = mx * ca - my * sa, ry = mx * sa + my * ca;
      mx = rx;
      my = ry;
    }
    g.normal_x[i] = mx;
    g.normal_y[i] = my;
  }
}

void geometry(const Cloud& c, double ratio, std::span<const Phase> phase, std::span<const Kind> kind,
              const SurfaceTensionOptions& opt, const WallAdhesion* adhesion, InterfaceGeometry& g) {
  const std::size_t n = c.x.size();
  for (auto* a : {&g.colour_grad_x, &g.colour_grad_y, &g.normal_x, &g.normal_y, &g.curvature, &g.colour,
                  &g.scratch})
    a->assign(n, 0.0);
  g.band.assign(n, 0);
  auto fluid = [&](std::size_t j) { return kind[j] == Kind::fluid; };
  for (std::size_t i = 0; i < n; ++i) g.colour[i] = phase[i] == Phase::liquid ? 1.0 : 0.0;
  for (int pass = 0; pass < opt.colour_smoothing_passes; ++pass) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!fluid(i)) continue;
      const double w0 = c.kernel(0.0, ratio * c.spacing[i]);
      double num = w0 * g.colour[i], den = w0;
      for_each_pair(c, ratio, i, fluid, [&](const Pair& p) {
        num += p.w * g.colour[p.j];
        den += p.w;
      });
      g.scratch[i] = num / den;
    }
    g.colour.swap(g.scratch);
  }
  auto colour = [&](std::size_t j) { return g.colour[j]; };
  // ∇C and the band.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!fluid(i)) continue;
    double gx = 0.0, gy = 0.0;
    corrected_gradient_at(c, ratio, i, colour(i), fluid, colour, gx, gy);
    g.colour_grad_x[i] = gx;
    g.colour_grad_y[i] = gy;
    const double gm = std::hypot(gx, gy);
    g.band[i] = gm * c.spacing[i] >= opt.band_threshold ? 1 : 0;
    if (g.band[i]) {
      g.normal_x[i] = gx / gm;
      g.normal_y[i] = gy / gm;
    }
  }
  if (adhesion) apply_wall_adhesion(c, ratio, kind, *adhesion, g);
  // κ = −∇·n̂ over band neighbours (n̂ is defined only there); defined where they span the plane.
  auto on_band = [&](std::size_t j) { return g.band[j] != 0; };
  auto nx = [&](std::size_t j) { return g.normal_x[j]; };
  auto ny = [&](std::size_t j) { return g.normal_y[j]; };
  g.curvature_defined.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.band[i]) continue;
    double div_n = 0.0;
    const bool ok = corrected_divergence_at(c, ratio, i, g.normal_x[i], g.normal_y[i], on_band, nx, ny,
                                            opt.min_conditioning, div_n);
    g.curvature[i] = -div_n;
    g.curvature_defined[i] = ok ? 1 : 0;
  }
  // Smoothing: κ_i ← Σ_j w_ij |∇C_j| κ_j / Σ_j w_ij |∇C_j| over the defined band, i included
  // (weight w(0)).
  auto weight = [&](std::size_t j) {
    return g.curvature_defined[j] ? std::hypot(g.colour_grad_x[j], g.colour_grad_y[j]) : 0.0;
  };
  for (int pass = 0; pass < opt.smoothing_passes; ++pass) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!g.band[i]) continue;
      const double w0 = c.kernel(0.0, ratio * c.spacing[i]) * weight(i);
      double num = w0 * g.curvature[i], den = w0;
      for_each_pair(c, ratio, i, on_band, [&](const Pair& p) {
        const double w = p.w * weight(p.j);
        num += w * g.curvature[p.j];
        den += w;
      });
      g.scratch[i] = den > 0.0 ? num / den : 0.0;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (g.band[i]) g.curvature[i] = g.scratch[i];
  }
}

}  // namespace

void interface_geometry(const Cloud& c, double ratio, std::span<const Phase> phase,
                        std::span<const Kind> kind, const SurfaceTensionOptions& opt,
                        InterfaceGeometry& g) {
  geometry(c, ratio, phase, kind, opt, nullptr, g);
}

void interface_geometry(const Cloud& c, double ratio, std::span<const Phase> phase,
                        std::span<const Kind> kind, const SurfaceTensionOptions& opt,
                        const WallAdhesion& adhesion, InterfaceGeometry& g) {
  geometry(c, ratio, phase, kind, opt, &adhesion, g);
}

double capillary_time_step(double rho_l, double rho_v, double dr, double sigma) {
  return std::sqrt((rho_l + rho_v) * dr * dr * dr / (4.0 * std::numbers::pi * sigma));
}

}  // namespace boilcht::fluid

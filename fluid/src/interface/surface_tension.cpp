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
    g.normal_x[i] = tx * sin_t - wx * cos_t;
    g.normal_y[i] = ty * sin_t - wy * cos_t;
    g.adhered[i] = 1;
  }
}

// κ_i from a weighted least-squares parabola h = a + b s + c s² through the interface points of the
// band neighbours k within fit_radius_ratio Δr_i whose normals face the same way (n̂_k·n̂_i > ½), in
// the frame (t̂_i, n̂_i) at i's own interface point: κ_i = 2c/(1 + b²)^{3/2} (a bubble, whose centre
// lies on the −n̂ side, gets κ = −1/R). The points carry the colour's sub-particle position,
// r_k − d_k ∇C̃_k/|∇C̃_k| with d_k = (C̃_k − ½)/|∇C̃_k|, so a lattice staircase reads as the C̃ = ½
// line; weights (1 − r/r_fit)² |∇C̃_k| Δr_k. Where the wall adhesion imposed a normal m̂_k (the
// contact line), the fit also takes the slope it implies, h'(s_k) = −(m̂_k·t̂_i)/(m̂_k·n̂_i), with
// adhesion_slope_weight times the point's weight (a height-function contact angle: the positions
// alone do not know the wall's pull). Undefined where the normal matrix is near singular.
void interface_fit(const Cloud& c, const SurfaceTensionOptions& opt, InterfaceGeometry& g) {
  const std::size_t n = c.x.size();
  g.interface_x.assign(n, 0.0);
  g.interface_y.assign(n, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.band[i]) continue;
    const double gm = std::hypot(g.colour_grad_x[i], g.colour_grad_y[i]);
    const double d = std::clamp((g.colour[i] - 0.5) / gm, -c.spacing[i], c.spacing[i]);
    g.interface_x[i] = -d * g.colour_grad_x[i] / gm;  // offset from r_i
    g.interface_y[i] = -d * g.colour_grad_y[i] / gm;
  }
  auto on_band = [&](std::size_t j) { return g.band[j] != 0; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.band[i]) continue;
    const double nx = g.normal_x[i], ny = g.normal_y[i], tx = -ny, ty = nx;
    const double dr = c.spacing[i], rf = opt.fit_radius_ratio * dr;
    // Normal equations for (a/Δr, b, c Δr) of rows v·x = value with weight w.
    double M[3][3] = {}, R[3] = {};
    auto row = [&](const double v[3], double value, double w) {
      for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) M[r][k] += w * v[r] * v[k];
        R[r] += w * v[r] * value;
      }
    };
    auto add = [&](std::size_t k, double s, double h, double w) {
      const double v[3] = {1.0, s / dr, s * s / (dr * dr)};
      row(v, h / dr, w);
      if (!g.adhered[k]) return;
      const double ms = g.normal_x[k] * tx + g.normal_y[k] * ty, mh = g.normal_x[k] * nx + g.normal_y[k] * ny;
      const double slope[3] = {0.0, 1.0, 2.0 * s / dr};
      row(slope, -ms / mh, opt.adhesion_slope_weight * w);
    };
    add(i, 0.0, 0.0, std::hypot(g.colour_grad_x[i], g.colour_grad_y[i]) * dr);
    for_each_pair(c, opt.fit_radius_ratio, i, on_band, [&](const Pair& p) {
      if (g.normal_x[p.j] * nx + g.normal_y[p.j] * ny < 0.5) return;
      const double r = std::sqrt(p.r2);
      if (r >= rf) return;
      const double qx = p.dx + g.interface_x[p.j] - g.interface_x[i];
      const double qy = p.dy + g.interface_y[p.j] - g.interface_y[i];
      const double f = 1.0 - r / rf;
      add(p.j, qx * tx + qy * ty, qx * nx + qy * ny,
          f * f * std::hypot(g.colour_grad_x[p.j], g.colour_grad_y[p.j]) * c.spacing[p.j]);
    });
    auto det3 = [](const double A[3][3]) {
      return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
             A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    };
    const double det = det3(M), scale = M[0][0] * M[1][1] * M[2][2];
    if (!(scale > 0.0) || !(det > opt.min_conditioning * scale)) continue;
    double x[3];  // Cramer's rule
    for (int col = 0; col < 3; ++col) {
      double A[3][3];
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) A[r][k] = k == col ? R[r] : M[r][k];
      x[col] = det3(A) / det;
    }
    g.curvature[i] = 2.0 * x[2] / (dr * std::pow(1.0 + x[1] * x[1], 1.5));
    g.curvature_defined[i] = 1;
  }
}

void geometry(const Cloud& c, double ratio, std::span<const Phase> phase, std::span<const Kind> kind,
              const SurfaceTensionOptions& opt, const WallAdhesion* adhesion, InterfaceGeometry& g) {
  const std::size_t n = c.x.size();
  for (auto* a : {&g.colour_grad_x, &g.colour_grad_y, &g.normal_x, &g.normal_y, &g.curvature, &g.colour,
                  &g.scratch})
    a->assign(n, 0.0);
  g.band.assign(n, 0);
  g.adhered.assign(n, 0);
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
  auto on_band = [&](std::size_t j) { return g.band[j] != 0; };
  g.curvature_defined.assign(n, 0);
  {
    // κ = −∇·n̂ over band neighbours (n̂ is defined only there); defined where they span the plane.
    auto nx = [&](std::size_t j) { return g.normal_x[j]; };
    auto ny = [&](std::size_t j) { return g.normal_y[j]; };
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!g.band[i]) continue;
      double div_n = 0.0;
      const bool ok = corrected_divergence_at(c, ratio, i, g.normal_x[i], g.normal_y[i], on_band, nx, ny,
                                              opt.min_conditioning, div_n);
      g.curvature[i] = -div_n;
      g.curvature_defined[i] = ok ? 1 : 0;
    }
  }
  if (opt.curvature == Curvature::interface_fit) interface_fit(c, opt, g);  // the divergence where the fit is singular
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

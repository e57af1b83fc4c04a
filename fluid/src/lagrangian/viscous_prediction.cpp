// The prediction phase (lagrangian/viscous_prediction.hpp): u*, r*.
#include "lagrangian/viscous_prediction.hpp"

#include <cmath>

#include "particles/wall_mirror.hpp"

namespace boilcht::fluid {


// Viscous stress of two phases: ∇·[μ(∇u + ∇uᵀ)] = ∇·(μ∇u) + (∇u)ᵀ·∇μ + μ∇(∇·u), and the last
// term vanishes for an incompressible flow. The Laplacian of the predictor is the first term only;
// within one phase the second is zero, but across the interface it carries the part of the
// tangential-stress balance that the Laplacian form misses. Measured on Hysing case 1 (40 per
// unit): without it the bubble over-deforms, circularity 0.816 against 0.866 with it (the C = ½
// contour estimate that reads 0.963 on the initial lattice disc and TP2D's 0.9013 as ≈ 0.868),
// and the rise velocity at t = 0.92 is 0.255 against 0.237 with it (TP2D 0.2417).
// Gradients by the corrected operator over fluid neighbours (Khayyer & Gotoh 2011), ∇μ non-zero
// on interface particles only (same radius as the interface flag).
void ViscousPrediction::interface_stress(const ParticleSet& ps, const PredictionInputs& in) {
  const Cloud& c = in.nd;
  const double k_nd = in.k_nd;
  const std::size_t n = ps.size();
  auto& stress_x = stress_x_;
  auto& stress_y = stress_y_;
  auto fluid_only = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    stress_x[i] = stress_y[i] = 0.0;
    if (ps.kind[i] != Kind::fluid || !ps.interface[i]) continue;
    double axx = 0.0, axy = 0.0, ayy = 0.0, bu[2] = {0.0, 0.0}, bv[2] = {0.0, 0.0}, bm[2] = {0.0, 0.0};
    for_each_pair(c, k_nd, i, fluid_only, [&](const Pair& p) {
      const double f = p.w / p.r2;
      axx += f * p.dx * p.dx;
      axy += f * p.dx * p.dy;
      ayy += f * p.dy * p.dy;
      const double du_ = (ps.u[p.j] - ps.u[i]) * f, dv_ = (ps.v[p.j] - ps.v[i]) * f;
      const double dm = (ps.viscosity[p.j] - ps.viscosity[i]) * f;
      bu[0] += du_ * p.dx, bu[1] += du_ * p.dy;
      bv[0] += dv_ * p.dx, bv[1] += dv_ * p.dy;
      bm[0] += dm * p.dx, bm[1] += dm * p.dy;
    });
    const double det = axx * ayy - axy * axy;
    if (!(std::abs(det) > 1e-14 * (axx * ayy + 1e-300))) continue;
    auto solve = [&](const double* b, double& gx_, double& gy_) {
      gx_ = (ayy * b[0] - axy * b[1]) / det;
      gy_ = (axx * b[1] - axy * b[0]) / det;
    };
    double ux, uy, vx, vy, mx, my;
    solve(bu, ux, uy);
    solve(bv, vx, vy);
    solve(bm, mx, my);
    stress_x[i] = ux * mx + vx * my;
    stress_y[i] = uy * mx + vy * my;
  }
}

// ---- Phase: explicit predictor u* = u + Δt[(1/ρ)(⟨∇·(μ∇u)⟩ + (∇u)ᵀ·∇μ) + g], r* = r + Δt u* --
void ViscousPrediction::step(ParticleSet& ps, const PredictionInputs& in, double dt, std::span<double> u_star,
                             std::span<double> v_star, std::span<double> x0, std::span<double> y0) {
  const std::size_t n = ps.size();
  stress_x_.assign(n, 0.0);
  stress_y_.assign(n, 0.0);
  if (in.full_stress) interface_stress(ps, in);
  const auto& stress_x = stress_x_;
  const auto& stress_y = stress_y_;
  const Cloud& c = in.lap;
  const double k_lap = in.k_lap;
  const auto& norm = in.norm;
  const Periodicity& periodicity = c.periodicity;
  auto is_solid = [&](std::size_t j) { return ps.kind[j] != Kind::fluid; };
  auto include = [&](std::size_t j) {
    return !is_solid(j) || !in.free_slip[static_cast<std::size_t>(ps.side[j])];
  };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    x0[i] = ps.x[i];
    y0[i] = ps.y[i];
    if (ps.kind[i] != Kind::fluid) {
      u_star[i] = ps.u[i];
      v_star[i] = ps.v[i];
      continue;
    }
    const double ui = ps.u[i], vi = ps.v[i];
    double lu = 0.0, lv = 0.0;
    for_each_pair(c, k_lap, i, include, [&](const Pair& p) {
      const std::size_t j = p.j;
      double uj = ps.u[j], vj = ps.v[j];
      if (is_solid(j)) {
        const double m = wall_mirror_ratio(ps, periodicity, i, j);
        uj = ps.wall_u[j] - m * (ui - ps.wall_u[j]);
        vj = ps.wall_v[j] - m * (vi - ps.wall_v[j]);
      }
      // A solid takes the fluid partner's μ, as conduction takes its k: the mirror continues the
      // fluid (with the liquid's μ on the walls a vapour particle there saw ≈ 2 μ_v).
      const double mu_j = is_solid(j) ? ps.viscosity[i] : ps.viscosity[j];
      const double coef = harmonic_mean(ps.viscosity[i], mu_j) * 0.5 * (norm[i] + norm[j]) * p.w;
      lu += coef * (uj - ui);
      lv += coef * (vj - vi);
    });
    u_star[i] = ui + dt * ((lu + stress_x[i]) / ps.density[i] + in.gx);
    v_star[i] = vi + dt * ((lv + stress_y[i]) / ps.density[i] + in.gy);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::fluid) {
      ps.x[i] = periodicity.wrap(x0[i] + dt * u_star[i]);
      ps.y[i] = y0[i] + dt * v_star[i];
    }
}

}  // namespace boilcht::fluid

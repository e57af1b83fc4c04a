// MPS particle-interaction models (method.md §2), d = 2, each written once:
//   number density (eq. 7)  n_i = Σ_{j≠i} w(r_ij, r_e,ij),  r_e,ij = k (Δr_i + Δr_j)/2
//   λ (eq. 10)              λ_i = Σ r_ij² w_ij / Σ w_ij
//   gradient (eq. 6)        ⟨∇φ⟩_i = (d/n_i) Σ (φ_j − φ̂_i) r_ij/r_ij² w_ij, φ̂_i = φ_i, or
//                           min_j φ_j for the stabilised pressure gradient (Koshizuka et al. 1998)
//   divergence (eq. 8)      ⟨∇·u⟩_i = (d/n_i) Σ (u_j − u_i)·r_ij/r_ij² w_ij
//   Laplacian (eq. 10)      ⟨∇·(κ∇φ)⟩_i = Σ κ_ij N_ij (φ_j − φ_i) w_ij, N_ij = ½(N_i + N_j),
//                           N_i = 2d/(λ_i n_i) (the pair average keeps the pair flux antisymmetric)
//   first moment            m_i = Σ κ_ij N_ij w_ij r_ij of the Laplacian's pair weights: 0 on a
//                           full lattice, not where the spacing changes (graded clouds) or the
//                           neighbourhood is truncated. The first-moment-corrected Laplacian
//                           Σ κ_ij N_ij (φ_j − φ_i) w_ij − m_i·G_i, with G_i an estimate of ∇φ at
//                           i, reproduces 0 for a linear field whose gradient G is, on any cloud,
//                           and keeps the pair sum (hence a symmetric matrix) when G is known.
//   corrected gradient      (Khayyer & Gotoh 2011 corrective matrix) exact for linear fields on
//                           any cloud: ⟨∇φ⟩_i = C_i (1/n_i) Σ (φ_j − φ_i) r_ij/r² w_ij,
//                           C_i = [(1/n_i) Σ r_ij⊗r_ij/r² w_ij]⁻¹
// The per-pair kernels (…_at) take an `include(j)` filter and a `value(j)` accessor, so the
// solver can drop particle classes or substitute boundary values (mirrored wall velocity, dummy
// pressure) without a second copy of the formula. The loops that own threading are in
// operators.cpp and in the solver.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

#include "particles/kernel.hpp"
#include "particles/neighbour_search.hpp"

namespace boilcht::fluid {

constexpr int kDim = 2;

// What the operators read: positions, spacings, neighbour lists, kernel, periodicity; and,
// optionally, the kernel weight of each listed pair at ratio weight_ratio (laid out as the list,
// NeighbourList::first), computed at these positions by the same expression as for_each_pair's,
// so that the pair loops at that ratio read it instead of recomputing √ and the kernel.
struct Cloud {
  std::span<const double> x, y, spacing;
  const NeighbourList* neighbours = nullptr;
  Periodicity periodicity;
  Kernel kernel{Kernel::Type::seed};
  const double* weights = nullptr;
  double weight_ratio = 0.0;
};

struct Pair {
  std::size_t j;
  double dx, dy, r2, w;
};

// The pair's effective radius r_e,ij = ratio·(Δr_i + Δr_j)/2, the one expression every pair loop
// uses (the fused loop of compute_number_density must select the same pairs as for_each_pair).
inline double pair_radius(double ratio, double spacing_i, double spacing_j) {
  return ratio * 0.5 * (spacing_i + spacing_j);
}

// Calls f(Pair) for each neighbour j of i with w(r_ij, ratio·(Δr_i+Δr_j)/2) > 0 and include(j).
template <class Include, class F>
inline void for_each_pair(const Cloud& c, double ratio, std::size_t i, Include&& include, F&& f) {
  const double xi = c.x[i], yi = c.y[i], si = c.spacing[i];
  if (c.weights && ratio == c.weight_ratio) {  // every listed pair is within r_e: w is stored
    const std::span<const std::int32_t> list = c.neighbours->of(i);
    const double* const w = c.weights + c.neighbours->first(i);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto j = static_cast<std::size_t>(list[k]);
      if (!include(j)) continue;
      if (w[k] <= 0.0) continue;
      const double dx = c.periodicity.dx(xi, c.x[j]);
      const double dy = c.y[j] - yi;
      f(Pair{j, dx, dy, dx * dx + dy * dy, w[k]});
    }
    return;
  }
  // The loop specialised on the periodicity and the kernel type (tested once, not per pair).
  const auto loop = [&](auto periodic, auto type) {
    for (const auto jj : c.neighbours->of(i)) {
      const auto j = static_cast<std::size_t>(jj);
      if (!include(j)) continue;
      const double dx = decltype(periodic)::value ? c.periodicity.dx(xi, c.x[j]) : c.x[j] - xi;
      const double dy = c.y[j] - yi;
      const double r2 = dx * dx + dy * dy;
      const double re = pair_radius(ratio, si, c.spacing[j]);
      if (r2 >= re * re) continue;
      const double w = Kernel::eval<decltype(type)::value>(std::sqrt(r2), re);
      if (w <= 0.0) continue;
      f(Pair{j, dx, dy, r2, w});
    }
  };
  using Seed = std::integral_constant<Kernel::Type, Kernel::Type::seed>;
  using Wendland = std::integral_constant<Kernel::Type, Kernel::Type::wendland>;
  auto with_kernel = [&](auto periodic) {
    switch (c.kernel.type()) {
      case Kernel::Type::seed: loop(periodic, Seed{}); break;
      case Kernel::Type::wendland: loop(periodic, Wendland{}); break;
    }
  };
  if (c.periodicity.periodic_x) with_kernel(std::true_type{});
  else with_kernel(std::false_type{});
}

// Harmonic mean 2ab/(a + b) of a pair's property (conductivity, viscosity): exact within a phase,
// the series resistance across an interface; 0 when both are 0.
inline double harmonic_mean(double a, double b) { return a + b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }

inline constexpr auto all_neighbours = [](std::size_t) { return true; };

inline double number_density_at(const Cloud& c, double ratio, std::size_t i) {
  double n = 0.0;
  for_each_pair(c, ratio, i, all_neighbours, [&](const Pair& p) { n += p.w; });
  return n;
}

// λ_i (eq. 10); 0 for an isolated particle.
inline double lambda_at(const Cloud& c, double ratio, std::size_t i) {
  double num = 0.0, den = 0.0;
  for_each_pair(c, ratio, i, all_neighbours, [&](const Pair& p) {
    num += p.r2 * p.w;
    den += p.w;
  });
  return den > 0.0 ? num / den : 0.0;
}

template <class Include, class Value>
inline void gradient_at(const Cloud& c, double ratio, std::size_t i, double phi_ref, double n_i,
                        Include&& include, Value&& value, double& gx, double& gy) {
  double sx = 0.0, sy = 0.0;
  for_each_pair(c, ratio, i, include, [&](const Pair& p) {
    const double f = (value(p.j) - phi_ref) * p.w / p.r2;
    sx += f * p.dx;
    sy += f * p.dy;
  });
  const double s = n_i > 0.0 ? kDim / n_i : 0.0;
  gx = s * sx;
  gy = s * sy;
}

template <class Include, class ValueU, class ValueV>
inline double divergence_at(const Cloud& c, double ratio, std::size_t i, double ui, double vi,
                            double n_i, Include&& include, ValueU&& u, ValueV&& v) {
  double s = 0.0;
  for_each_pair(c, ratio, i, include, [&](const Pair& p) {
    s += ((u(p.j) - ui) * p.dx + (v(p.j) - vi) * p.dy) * p.w / p.r2;
  });
  return n_i > 0.0 ? kDim / n_i * s : 0.0;
}

// Σ κ_ij N_ij (φ_j − φ_i) w_ij with N_ij = ½(N_i + N_j); norm = N (2d/(λ n) per particle).
template <class Include, class Value, class Coefficient>
inline double laplacian_at(const Cloud& c, double ratio, std::size_t i, double phi_i,
                           std::span<const double> norm, Include&& include, Value&& value,
                           Coefficient&& kappa) {
  double s = 0.0;
  for_each_pair(c, ratio, i, include, [&](const Pair& p) {
    s += kappa(p.j) * 0.5 * (norm[i] + norm[p.j]) * (value(p.j) - phi_i) * p.w;
  });
  return s;
}

// m_i = Σ κ_ij N_ij w_ij r_ij over the neighbours with include(j) (the Laplacian's weights).
template <class Include, class Coefficient>
inline void laplacian_first_moment_at(const Cloud& c, double ratio, std::size_t i,
                                      std::span<const double> norm, Include&& include,
                                      Coefficient&& kappa, double& mx, double& my) {
  double sx = 0.0, sy = 0.0;
  for_each_pair(c, ratio, i, include, [&](const Pair& p) {
    const double a = kappa(p.j) * 0.5 * (norm[i] + norm[p.j]) * p.w;
    sx += a * p.dx;
    sy += a * p.dy;
  });
  mx = sx;
  my = sy;
}

// Moment matrix Σ r_ij⊗r_ij/r_ij² w_ij and sum Σ Δφ_ij r_ij/r_ij² w_ij of the corrected gradient,
// accumulated pair by pair (the pressure gradient adds its repulsion over the same loop);
// solve() gives C_i Σ …, false (and 0) where the matrix is singular. The 1/n_i factors cancel.
struct CorrectedGradientSums {
  double axx = 0.0, axy = 0.0, ayy = 0.0, bx = 0.0, by = 0.0;
  void add(const Pair& p, double dphi) {
    const double f = p.w / p.r2;
    axx += f * p.dx * p.dx;
    axy += f * p.dx * p.dy;
    ayy += f * p.dy * p.dy;
    const double g = dphi * f;
    bx += g * p.dx;
    by += g * p.dy;
  }
  // The neighbours span the plane: λ_min(A) ≥ ratio · λ_max(A) (A = [axx axy; axy ayy], positive
  // semi-definite; ratio in [0, 1]).
  bool conditioned(double ratio) const {
    const double half_trace = 0.5 * (axx + ayy);
    const double spread = std::sqrt(0.25 * (axx - ayy) * (axx - ayy) + axy * axy);
    return half_trace > 0.0 && half_trace - spread >= ratio * (half_trace + spread);
  }
  bool solve(double& gx, double& gy) const { return solve_for(bx, by, gx, gy); }
  // A⁻¹ r for another sum r = Σ Δψ_ij r_ij/r_ij² w_ij taken over the same pairs (a second field
  // on the same moment matrix).
  bool solve_for(double rx, double ry, double& gx, double& gy) const {
    const double det = axx * ayy - axy * axy;
    if (!(std::abs(det) > 1e-14 * (axx * ayy + 1e-300))) {
      gx = gy = 0.0;
      return false;
    }
    gx = (ayy * rx - axy * ry) / det;
    gy = (axx * ry - axy * rx) / det;
    return true;
  }
};

// Corrected gradient at i over the neighbours with include(j) (Khayyer & Gotoh 2011): exact for a
// linear field on any arrangement. Returns false (and 0) where the moment matrix is singular
// (fewer than two independent directions among the included neighbours).

template <class Include, class Value>
inline bool corrected_gradient_at(const Cloud& c, double ratio, std::size_t i, double phi_i,
                                  Include&& include, Value&& value, double& gx, double& gy) {
  CorrectedGradientSums sums;
  for_each_pair(c, ratio, i, include, [&](const Pair& p) { sums.add(p, value(p.j) - phi_i); });
  return sums.solve(gx, gy);
}

// Corrected divergence ∂u/∂x + ∂v/∂y at i: the trace of the corrected gradients of u and v on one
// moment matrix, exact for a linear field on any arrangement. Returns false (and 0) where the
// included neighbours do not span the plane, λ_min(A) < min_conditioning · λ_max(A)
// (CorrectedGradientSums::conditioned), or A is singular.
template <class Include, class U, class V>
inline bool corrected_divergence_at(const Cloud& c, double ratio, std::size_t i, double u_i, double v_i,
                                    Include&& include, U&& u, V&& v, double min_conditioning, double& div) {
  CorrectedGradientSums su;
  double rx = 0.0, ry = 0.0;  // Σ (v_j − v_i) r_ij/r_ij² w_ij
  for_each_pair(c, ratio, i, include, [&](const Pair& p) {
    su.add(p, u(p.j) - u_i);
    const double g = (v(p.j) - v_i) * (p.w / p.r2);  // as CorrectedGradientSums::add
    rx += g * p.dx;
    ry += g * p.dy;
  });
  double dux = 0.0, duy = 0.0, dvx = 0.0, dvy = 0.0;
  const bool ok = su.conditioned(min_conditioning) && su.solve(dux, duy) && su.solve_for(rx, ry, dvx, dvy);
  div = ok ? dux + dvy : 0.0;
  return ok;
}

// Whole-cloud versions (OpenMP loops), all neighbours included.
void number_density(const Cloud& c, double ratio, std::span<double> n);
void lambda(const Cloud& c, double ratio, std::span<double> lam);
// N_i = 2d/(λ_i n_i) from local values (0 where undefined).
void laplacian_norm_local(std::span<const double> lam, std::span<const double> n,
                          std::span<double> norm);
void gradient(const Cloud& c, double ratio, std::span<const double> phi, std::span<const double> n,
              bool stabilised_min, std::span<double> gx, std::span<double> gy);
void corrected_gradient(const Cloud& c, double ratio, std::span<const double> phi,
                        std::span<double> gx, std::span<double> gy);
void divergence(const Cloud& c, double ratio, std::span<const double> u, std::span<const double> v,
                std::span<const double> n, std::span<double> out);
void laplacian(const Cloud& c, double ratio, std::span<const double> phi,
               std::span<const double> norm, std::span<double> out);
// First-moment-corrected Laplacian Σ N_ij (φ_j − φ_i) w_ij − m_i·G_i with the gradient
// estimate (gx_i, gy_i).
void laplacian_first_moment_corrected(const Cloud& c, double ratio, std::span<const double> phi,
                                      std::span<const double> norm, std::span<const double> gx,
                                      std::span<const double> gy, std::span<double> out);

// n⁰ and λ⁰ of the kernel on an infinite square lattice of unit spacing with r_e = ratio.
struct LatticeValues {
  double n0 = 0.0, lambda0 = 0.0;
};
LatticeValues lattice_values(const Kernel& kernel, double ratio);
// n_W⁰ = Σ W(r) of the divergence potential (kernel.hpp) on the same lattice.
double lattice_divergence_potential(double ratio);

}  // namespace boilcht::fluid

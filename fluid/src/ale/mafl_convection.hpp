// MPS-MAFL convection phase (method.md §3 step C, §2, §8): Meshless Advection using a
// Flow-directional Local grid. For each computing point i with advection velocity
// u^a_i = u_i − u^c_i, the new value is the old field at the departure point,
//     f_i^{n+1} = f^n(r_i − Δt u^a_i),
// evaluated on a 1-D grid aligned with e_i = u^a_i/|u^a_i|:
//   1. nodes x_k = r_i + k Δr_i e_i, k = −2, −1, 0, +1 (upstream is k < 0); node 0 is point i, so
//      f_0 = f_i exactly;
//   2. node values f_k (k ≠ 0) from second-order, data-interpolating reconstructions: quadratic
//      Taylor expansions about same-phase particles j, f(x) ≈ f_j + ∇f_j·d + ½ dᵀH_j d,
//      d = x − r_j, with ∇f_j and H_j from a kernel-weighted least-squares fit over j's same-phase
//      neighbours (exact for quadratics on any cloud; LSMPS-like). method.md takes the expansion
//      of the particle nearest to x_k; here the node blends the expansions of the particles
//      within blend_radius·Δr_i of x_k with kernel weights: still exact for quadratics, but
//      continuous in the node position,
//      which removes an interior instability of the nearest-particle switch (growth ≈ 1.02/step
//      on a lattice in solid-body rotation, unlimited) and halves to thirds the error;
//      near the edge of a phase (one-sided fits) positive first-order weights are used instead;
//   3. cubic Lagrange interpolation through s = −2, −1, 0, 1 at s = −q, q = |u^a_i|Δt/Δr_i;
//   4. a min-max limiter: the result is clipped to [min, max] of the *particle data* f_m over the
//      same-phase particles m around the departure point (|r_m − r_dep| ≤ limiter_radius·Δr_i,
//      point i always included). Because the bounds are data values, no new extrema can appear
//      (max f^{n+1} ≤ max f^n and min f^{n+1} ≥ min f^n exactly, not only to round-off).
// Differences from the method.md reconstruction: the clip there is to [f_−1, f_0], where f_−1 is
// itself a reconstructed value that can overshoot the data; here the bound is data only, so the
// extremum guarantee is strict. MaflConvection builds the operator once per (geometry, u^a, Δt)
// and then convects any number of fields (u, v, T, colour…).
//
// Requirements on the Cloud: `neighbours` built from the same x, y with search radii of at least
// reconstruction_ratio·Δr_i (the node search reaches 2Δr_i + the distance to the nearest particle,
// so a ratio of 3.1 also covers it); the Cloud's kernel is the least-squares weight.
// Courant number q_i = |u^a_i|Δt/Δr_i must be ≤ max_courant (≤ 1: the stencil holds one upstream
// cell); build() throws std::invalid_argument otherwise (naming the point, its position and q).
// Use mafl_max_courant() to choose Δt.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "particles/operators.hpp"

namespace boilcht::fluid {

struct MaflOptions {
  // r_e/Δr of the least-squares reconstruction (r_e,ij = ratio·(Δr_i + Δr_j)/2).
  double reconstruction_ratio = 3.1;
  // Reject the step when some q_i exceeds this (must be ≤ 1).
  double max_courant = 1.0;
  // Node k from a kernel-weighted blend of the expansions of the particles within
  // blend_radius·Δr_i of it (continuous in the node position; the expansion of the nearest
  // particle alone, method.md's, where none is that close).
  double blend_radius = 1.2;
  enum class Limiter {
    none,           // unlimited (linear) scheme: the tests of its exactness for quadratics
    departure,      // clip to the data range of the particles within limiter_radius·Δr_i of the
                    // departure point, and point i
  };
  Limiter limiter = Limiter::departure;
  double limiter_radius = 1.5;
  // A point with no same-phase particle at least (q + inflow_margin)·Δr_i upstream along e_i is
  // an inflow-boundary point (its departure point lies outside the cloud): it keeps its value.
  double inflow_margin = 0.5;
  // Points whose own fit, or a node's fit, is one-sided beyond this lopsidedness
  // |Σ w d| / Σ w |d| (0 in the bulk, ≈ 0.6 at a straight edge) use positive kernel weights about
  // the departure point instead (first order, but stable) — see the report on edge modes.
  double edge_lopsidedness = 0.2;
};

// max_i |u^a_i| Δt / Δr_i.
double mafl_max_courant(std::span<const double> spacing, std::span<const double> ua,
                        std::span<const double> va, double dt);

// The convection operator for one (cloud, u^a, Δt), reusable for any number of fields. Before the
// limiter it is linear in f, but it is not stored as a matrix: a row would gather ~400 entries
// (3 nodes × ~4 blended expansions × ~30 fit neighbours) for ~40 distinct columns. build() keeps
// each point's recipe instead — the expansion centres b with their weights and basis vectors p —
// and each particle's least-squares fit (w·p per neighbour and the inverse normal matrix);
// apply() computes the fitted derivatives D_b = M_b⁻¹ Σ_e w_e p_e (f_e − f_b) once per particle and
// evaluates f_b + p·D_b at the nodes.
class MaflConvection {
 public:
  // phase: per-point phase label, or empty for a single phase. Only same-phase particles enter a
  // point's reconstruction and limiter (a point whose phase has no usable neighbour keeps its value).
  void build(const Cloud& cloud, std::span<const std::int32_t> phase, std::span<const double> ua,
             std::span<const double> va, double dt, const MaflOptions& options = {});

  // f_new_i = clip(Σ_terms w (f_b + p·D_b)). f_new must not alias f_old. Not const: it fills the
  // operator's derivative scratch.
  void apply(std::span<const double> f_old, std::span<double> f_new);

  std::size_t size() const { return term_row_.empty() ? 0 : term_row_.size() - 1; }
  // Per-point Courant number of the last build.
  std::span<const double> courant() const { return courant_; }
  double max_courant() const;

  // One term of a point's value: weight·f_b, plus weight·p·D_b for an expansion about b.
  struct Term {
    std::int32_t b;
    bool taylor;
    double weight;
    double p[5];
  };

 private:
  void fit(const Cloud& c, std::span<const std::int32_t> phase, double ratio, std::size_t j);

  MaflOptions::Limiter limiter_ = MaflOptions::Limiter::departure;
  // Least-squares fits per particle: neighbours (CSR), w·p per neighbour, M⁻¹ (5 × 5, zero where
  // the fit falls back to constant; the 2 × 2 block for a linear fit), lopsidedness.
  std::vector<std::size_t> fit_begin_, fit_count_;
  std::vector<std::int32_t> fit_index_;
  std::vector<double> fit_wp_, fit_inverse_, lopsided_;
  std::vector<char> needs_derivative_;
  std::vector<double> derivative_;  // D_b of the field being applied, 5 per particle
  // Terms per point (CSR) and the limiter sets (CSR, empty rows when the limiter is off).
  std::vector<std::size_t> term_row_;
  std::vector<Term> terms_;
  std::vector<std::size_t> lim_row_;
  std::vector<std::int32_t> lim_col_;
  std::vector<double> courant_;
  // Per-point term and limiter lists of build(), reused between builds.
  std::vector<std::vector<Term>> row_scratch_;
  std::vector<std::vector<std::int32_t>> lim_scratch_;
};

// One-shot convenience: build the operator and convect one field.
void mafl_convect(const Cloud& cloud, std::span<const std::int32_t> phase,
                  std::span<const double> ua, std::span<const double> va, double dt,
                  std::span<const double> f_old, std::span<double> f_new,
                  const MaflOptions& options = {});

}  // namespace boilcht::fluid

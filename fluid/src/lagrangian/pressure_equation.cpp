// The pressure equation phase (lagrangian/pressure_equation.hpp): assembly of A P = b, and its
// solve for P^{n+1}.
#include "lagrangian/pressure_equation.hpp"

#include <algorithm>
#include <sstream>

#include "boilcht/fluid/fluid.hpp"
#include "wall_clock.hpp"

namespace boilcht::fluid {

namespace {


// ρ_i + ρ_j of the pressure equation's coefficient 2/(ρ_i + ρ_j). A solid takes the density of
// the fluid particle it pairs with (walls carry no phase of their own): with the liquid density
// stored on walls, vapour next to a wall saw a liquid-like coefficient in the pressure equation
// but a vapour gradient, and a drop in steam blew up in two steps (measured). Symmetric in i, j,
// and exactly ρ_i + ρ_j within one phase.
double pair_density_sum(const ParticleSet& ps, std::size_t i, std::size_t j) {
  if (ps.kind[i] != Kind::fluid && ps.kind[j] == Kind::fluid) return 2.0 * ps.density[j];
  if (ps.kind[j] != Kind::fluid && ps.kind[i] == Kind::fluid) return 2.0 * ps.density[i];
  return ps.density[i] + ps.density[j];
}

// ρ_i c_i², the particle's bulk modulus: its compressibility term is V_i/(ρ_i c_i² Δt²).
double bulk_modulus(const ParticleSet& ps, std::size_t i) {
  return ps.density[i] * ps.sound_speed[i] * ps.sound_speed[i];
}

// The number-density error the γ term of the source corrects: its deviation from the particle's
// equation of state, so that a fluid compressed by its own pressure, n = n⁰(1 + P^n/(ρc²)), is not
// in error and the γ term does not pump a closed box's or a steam cushion's acoustic modes. In
// number-density units, n* − n⁰(1 + P^n/(ρc²)); the source divides by the scale, n⁰.
// With source_density = "divergence_potential" the error is d (n_W − n_W⁰)/n⁰ (scale n⁰/d): n_W sums
// the divergence potential W of kernel.hpp, whose slope −w/r is the divergence's pair weight, so
// that a displacement ξ changes it by exactly −⟨∇·ξ⟩ of eq. 8 on the lattice, at every
// wavelength. The seed kernel's n* − n⁰ answers with Σ w'(r) r̂ (ξ_j − ξ_i) instead: at 2.1 Δr
// its r = 2Δr shell (w = 0.009, w' = −0.18/Δr) gives some grid-scale ξ the opposite sign to the
// divergence's, and the resting lattice grows 1.9 % a step (test_linear_stability.cpp).
double density_error(const ParticleSet& ps, const PressureEquationInputs& in, std::size_t i) {
  return in.source_density[i] - in.n0_source - in.source_scale * ps.pressure[i] / bulk_modulus(ps, i);
}

}  // namespace

PressureEquation::PressureEquation(const FluidConfig::Pressure& options)
    : opt_(options), solver_(make_pressure_solver(options.solver, options.tolerance, options.max_iterations)) {
  solver_->set_setup_interval(options.amg_setup_interval);
}

// FluidConfig::pressure.compatibility "mean_free": removes from every row the share w_r S/Σw of the
// net source S = Σ_r (b_r − comp_r P_r^n) (w_r = 1, or the area Δr² of the "conservative" rows),
// so that Σ_r comp_r (P_r^{n+1} − P_r^n) = 0: the level no longer integrates the net source.
void PressureEquation::make_sources_mean_free(const ParticleSet& ps, double dt, bool conservative) {
  double net = 0.0, weights = 0.0;
  const std::size_t n = ps.size();
  for (std::size_t i = 0; i < n; ++i) {  // serial: the same sum for any thread count
    const std::int32_t r = unknown_[i];
    if (r < 0) continue;
    const double vol = conservative ? ps.spacing[i] * ps.spacing[i] : 1.0;
    net += rhs_[r] - vol / (bulk_modulus(ps, i) * dt * dt) * ps.pressure[i];
    weights += vol;
  }
  if (weights <= 0.0) return;
  const double per_area = net / weights;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t r = unknown_[i];
    if (r >= 0) rhs_[r] -= (conservative ? ps.spacing[i] * ps.spacing[i] : 1.0) * per_area;
  }
}

// ---- Phase: pressure Poisson equation (eq. 12 + compressibility, method.md §3) --------------
//   Σ_j a_ij (P_j − P_i) − P_i/(ρ_i c_i²Δt²) = ⟨∇·u*⟩_i/Δt − γ (n*_i − n⁰)/(n⁰Δt²) − P_i^n/(ρ_i c_i²Δt²),
//   a_ij = ½(N_i + N_j) · 2/(ρ_i + ρ_j) · w_ij over fluid and wall particles (dummies excluded:
//   the wall condition enters through the wall velocity in ⟨∇·u*⟩),
// written as the SPD system A P = b with A_ii = Σ_j a_ij + 1/(ρc²Δt²), A_ij = −a_ij.
// Graded clouds (FluidConfig::pressure.laplacian, pressure_first_moment):
// "conservative" multiplies row i by V_i = Δr_i² and takes a_ij with ½(V_i N_i + V_j N_j) (A
// stays symmetric); "hydrostatic" subtracts m_i·ρ_i g, m_i = Σ_j a_ij r_ij (the first moment of
// operators.hpp, summed here in the assembly's own pair loop), on the right-hand side; n⁰ of
// the γ term is the lattice's, of the source kernel and radius.
PressureSolveStats PressureEquation::solve(ParticleSet& ps, const PressureEquationInputs& in, double dt, double time_s) {
  PressureSolveStats st;
  double t0 = wall_clock_s();
  // At r*, where the number density was computed: its pair lists of either radius.
  const Cloud& c_nd = in.nd;
  const Cloud& c = in.lap;
  const std::size_t n = ps.size();
  unknown_.resize(n);
  div_.resize(n);
  // Rows: every fluid and wall particle, numbered in particle order. A free-surface particle's
  // row is P_i = 0 (identity, b_i = 0, no column elsewhere), so the system's size is the particle
  // count's, not the surface's: a dam break's surface count changed every 2.7 steps (measured at
  // 20k), and each change forced a new AMG hierarchy that amg_setup_interval meant to keep.
  std::int32_t m = 0;
  std::size_t interior = 0;
  bool closed = true;  // no P = 0 particle fixes the level
  for (std::size_t i = 0; i < n; ++i) {
    unknown_[i] = ps.kind[i] != Kind::dummy ? m++ : -1;
    if (unknown_[i] >= 0 && ps.free_surface[i]) closed = false;
    if (unknown_[i] >= 0 && !ps.free_surface[i]) ++interior;
  }
  auto solved = [&](std::size_t j) { return unknown_[j] >= 0 && !ps.free_surface[j]; };
  st.unknowns = interior;
  // Divergence of u* (eq. 8) at r*, over all neighbours (solids carry the wall velocity).
  auto uu = [&](std::size_t j) { return in.u_star[j]; };
  auto vv = [&](std::size_t j) { return in.v_star[j]; };
  const bool neu = opt_.wall_pressure == WallPressure::neumann;
  auto div_from = [&](std::size_t j) { return !neu || ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    div_[i] = solved(i) && !(neu && ps.kind[i] == Kind::wall)
                 ? divergence_at(c_nd, in.k_nd, i, in.u_star[i], in.v_star[i], ps.number_density[i], div_from,
                                 uu, vv)
                 : 0.0;
  auto in_ppe = [&](std::size_t j) { return neu || ps.kind[j] != Kind::dummy; };
  // Row r is written into a slot of its Laplacian pair list's length + 1 (at least its entries:
  // the list holds every pair within r_e), then the rows are packed: no counting pass over the pairs.
  row_slot_.resize(static_cast<std::size_t>(m) + 1);
  row_slot_[0] = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (unknown_[i] >= 0)
      row_slot_[static_cast<std::size_t>(unknown_[i]) + 1] =
          row_slot_[static_cast<std::size_t>(unknown_[i])] +
          (solved(i) ? static_cast<std::int64_t>(in.lap.neighbours->of(i).size()) + 1 : 1);
  slot_col_.resize(static_cast<std::size_t>(row_slot_[static_cast<std::size_t>(m)]));
  slot_val_.resize(slot_col_.size());
  row_nnz_.resize(static_cast<std::size_t>(m));
  rhs_.resize(m);
  sol_.resize(m);
  const double gamma = opt_.source_relaxation;
    const bool first_moment = opt_.first_moment == FirstMoment::hydrostatic;
  const bool conservative = opt_.laplacian == PressureLaplacian::conservative;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t r = unknown_[i];
    if (r < 0) continue;
    int* inner = slot_col_.data();
    double* val = slot_val_.data();
    if (!solved(i)) {  // free surface: P_i = 0
      const std::int64_t at = row_slot_[static_cast<std::size_t>(r)];
      inner[at] = r;
      val[at] = 1.0;
      row_nnz_[static_cast<std::size_t>(r)] = 1;
      rhs_[r] = 0.0;
      sol_[r] = 0.0;
      continue;
    }
    // "conservative": row i times V_i = Δr_i², pair weight ½(V_i N_i + V_j N_j).
    const double vol = conservative ? ps.spacing[i] * ps.spacing[i] : 1.0;
    const std::span<const double> pair_norm = conservative ? in.heat_norm
                                                           : in.norm;
    const double comp = vol / (bulk_modulus(ps, i) * dt * dt);
    const std::int64_t first = row_slot_[static_cast<std::size_t>(r)];
    std::int64_t pos = first;
    std::int64_t diag_pos = -1;
    double diag = comp, ghost = 0.0;
    for_each_pair(c, in.k_lap, i, in_ppe, [&](const Pair& p) {
      const double a = 0.5 * (pair_norm[i] + pair_norm[p.j]) * 2.0 / pair_density_sum(ps, i, p.j) * p.w;
      auto hydro = [&] { return a * ps.density[i] * (in.gx * p.dx + in.gy * p.dy); };
      // "neumann": a (P_d − P_i) = a ρ_i g·(r_d − r_i); "hydrostatic" first moment: − a r_ij·ρ_i g
      // on every pair (the dummies' two terms cancel).
      if (ps.kind[p.j] == Kind::dummy) {
        if (!first_moment) ghost += hydro();
        return;
      }
      if (first_moment) ghost -= hydro();
      diag += a;
      if (in.jump.active) ghost -= a * in.jump(i, p.j);  // 0 with one phase
      if (!solved(p.j)) return;  // P_j = 0 on the free surface
      const std::int32_t col = unknown_[p.j];
      if (diag_pos < 0 && col > r) diag_pos = pos++;
      inner[pos] = col;
      val[pos] = -a;
      ++pos;
    });
    if (diag_pos < 0) diag_pos = pos++;
    inner[diag_pos] = r;
    val[diag_pos] = diag;
    row_nnz_[static_cast<std::size_t>(r)] = static_cast<std::int32_t>(pos - first);
    const double source = in.volume_source.empty() ? 0.0 : in.volume_source[i];
    const double g = !in.source_only.empty() && in.source_only[i] ? 0.0 : gamma;
    rhs_[r] = ghost + vol * (-((div_[i] - source) / dt) +
                             g * density_error(ps, in, i) / (in.source_scale * dt * dt)) +
             comp * ps.pressure[i];
    sol_[r] = ps.pressure[i];  // warm start
  }
  matrix_.resize(m, m);
  std::int64_t nnz = 0;
  for (std::int32_t r = 0; r < m; ++r) nnz += row_nnz_[static_cast<std::size_t>(r)];
  matrix_.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  int* outer = matrix_.outerIndexPtr();
  outer[0] = 0;
  for (std::int32_t r = 0; r < m; ++r) outer[r + 1] = outer[r] + row_nnz_[static_cast<std::size_t>(r)];
  int* inner = matrix_.innerIndexPtr();
  double* val = matrix_.valuePtr();
#pragma omp parallel for schedule(static)
  for (std::int32_t r = 0; r < m; ++r) {
    const auto from = static_cast<std::ptrdiff_t>(row_slot_[static_cast<std::size_t>(r)]);
    std::copy_n(slot_col_.begin() + from, row_nnz_[static_cast<std::size_t>(r)], inner + outer[r]);
    std::copy_n(slot_val_.begin() + from, row_nnz_[static_cast<std::size_t>(r)], val + outer[r]);
  }
  if (opt_.compatibility == Compatibility::mean_free && closed) make_sources_mean_free(ps, dt, conservative);
  st.t_assembly = wall_clock_s() - t0;
  t0 = wall_clock_s();
  const LinearSolveResult res = solver_->solve(matrix_, rhs_, sol_);
  st.t_solve = wall_clock_s() - t0;
  st.iterations = res.iterations;
  st.residual = res.relative_residual;
  if (!res.converged || !sol_.allFinite()) {
    // Report the particle with the largest residual.
    const Eigen::VectorXd rr = rhs_ - matrix_ * sol_;
    Eigen::Index worst = 0;
    if (m > 0) rr.cwiseAbs().maxCoeff(&worst);
    std::ptrdiff_t pi = -1;
    for (std::size_t i = 0; i < n; ++i)
      if (unknown_[i] == worst) pi = static_cast<std::ptrdiff_t>(i);
    std::ostringstream s;
    s << "pressure solve (" << solver_->name() << ") did not converge: " << res.iterations
      << " iterations, relative residual " << res.relative_residual;
    throw FluidFailure(s.str(), pi, pi >= 0 ? ps.x[static_cast<std::size_t>(pi)] : 0.0,
                       pi >= 0 ? ps.y[static_cast<std::size_t>(pi)] : 0.0, time_s);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    ps.pressure[i] = solved(i) ? sol_[unknown_[i]] : 0.0;
  return st;
}

}  // namespace boilcht::fluid

// The pressure equation of the Lagrangian step (seed eq. 12 with the compressibility of method.md
// §3), a phase of its own: assembly of A P = b at r* and its solve for P^{n+1}
// (pressure_equation.cpp for the equation and its options).
#pragma once

#include <Eigen/Sparse>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "boilcht/fluid/fluid_config.hpp"
#include "interface/capillary_jump.hpp"
#include "lagrangian/pressure_poisson.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

// What the equation reads besides the particles (ps: positions r*, P^n, flags, properties).
struct PressureEquationInputs {
  const Cloud& nd;                          // number-density pairs at r* (the divergence)
  const Cloud& lap;                         // Laplacian pairs at r*
  double k_nd, k_lap;                       // their radius ratios
  double n0_source;                         // the γ source's lattice value (n⁰ of its kernel and radius, or n_W⁰)
  double source_scale;                      // e = (n_src − n0_source)/source_scale (n⁰, or n⁰/d for n_W)
  std::span<const double> source_density;   // n*_i of the γ source
  std::span<const double> norm, heat_norm;  // N_i = 2d/(λ n) and V_i N_i (number_density)
  std::span<const double> u_star, v_star;   // the predicted velocity
  double gx, gy;                            // gravity, m/s²
  const CapillaryJump& jump;
  // Phase change (phase_change/evaporation.hpp): the volume source S_i = (dV_i/dt)/V_i, 1/s, so that
  // ⟨∇·u⟩ = S (empty: none); on the particles marked in `source_only` the number-density error
  // is not corrected: the gap the evaporated volume opens next to them is no compression.
  std::span<const double> volume_source = {};
  std::span<const std::uint8_t> source_only = {};
};

struct PressureSolveStats {
  int iterations = 0;
  double residual = 0.0;
  std::size_t unknowns = 0;  // rows solved for (off the free surface)
  double t_assembly = 0.0, t_solve = 0.0;
};

class PressureEquation {
 public:
  explicit PressureEquation(const FluidConfig::Pressure& options);
  // P^{n+1} of every fluid and wall particle (dummies keep theirs unread). Throws FluidFailure,
  // naming the particle with the largest residual and time_s, when the solve does not converge.
  PressureSolveStats solve(ParticleSet& ps, const PressureEquationInputs& in, double dt, double time_s);
  // The linear solver and what it keeps between solves (a checkpoint carries it).
  PressureLinearSolver& linear_solver() { return *solver_; }
  const PressureLinearSolver& linear_solver() const { return *solver_; }

 private:
  void make_sources_mean_free(const ParticleSet& ps, double dt, bool conservative);

  FluidConfig::Pressure opt_;
  std::unique_ptr<PressureLinearSolver> solver_;
  std::vector<std::int32_t> unknown_;  // row of each particle, −1 for dummies
  std::vector<double> div_;            // ⟨∇·u*⟩_i
  // The rows before packing: slot start, column, value, entries per row.
  std::vector<std::int64_t> row_slot_;
  std::vector<int> slot_col_;
  std::vector<double> slot_val_;
  std::vector<std::int32_t> row_nnz_;
  Eigen::VectorXd rhs_, sol_;
  SparseMatrixR matrix_;
};

}  // namespace boilcht::fluid

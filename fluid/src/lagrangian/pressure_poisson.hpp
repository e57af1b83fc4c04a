// Linear solvers for the pressure Poisson equation A P = b (A symmetric positive definite: the
// pair-averaged MPS Laplacian, Dirichlet P = 0 on the free surface, plus the compressibility
// diagonal 1/(ρc²Δt²)), behind one interface, built once from FluidConfig::pressure.solver:
//   amg_cg   Hypre PCG, one BoomerAMG V-cycle as preconditioner, warm-started (the default:
//            fastest by measurement against Eigen's CG-Jacobi, CG-IC and BiCGSTAB, cases/README.md)
//   cholmod  SuiteSparse CHOLMOD supernodal LLᵀ (direct: the exact reference of the tests)
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <string>

#include "boilcht/fluid/schemes.hpp"

namespace boilcht::fluid {

using SparseMatrixR = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

struct LinearSolveResult {
  bool converged = false;
  int iterations = 0;
  double relative_residual = 0.0;
};

class PressureLinearSolver {
 public:
  virtual ~PressureLinearSolver() = default;
  // Solves A x = b; x holds the initial guess on entry.
  virtual LinearSolveResult solve(const SparseMatrixR& a, const Eigen::VectorXd& b,
                                  Eigen::VectorXd& x) = 0;
  virtual std::string name() const = 0;
  // "amg_cg" only (the others keep nothing between solves): one AMG hierarchy serves up to
  // `solves` solves of the same unknown count (1: a new one every solve).
  virtual void set_setup_interval(int /*solves*/) {}
  // What the solver keeps between solves (null if nothing), for a checkpoint; adopt_state(null)
  // forgets it. A restored solver that adopts its checkpoint's state repeats the step bit for bit.
  virtual std::shared_ptr<const void> kept_state() const { return nullptr; }
  virtual void adopt_state(const std::shared_ptr<const void>& /*state*/) {}
};

// BoomerAMG settings of "amg_cg" (Hypre's codes). The defaults had the lowest solve time per
// unknown on the bench_fluid dam break, 20k particles, 1 thread: 1.64 µs against 1.85 with a
// strong threshold of 0.25, 2.4 without aggressive coarsening, 2.6 with PMIS, 2.0 with l1-Jacobi.
// Smoothing: one forward Gauss-Seidel sweep going down the V-cycle and one backward sweep coming
// up (the two are each other's transpose, so the cycle stays symmetric for CG) instead of a
// symmetric (forward + backward) sweep on both legs: half the smoothing work for 11.8 PCG
// iterations instead of 10.3, solve 34.5 → 26.5 ms per step (20k, 1 thread, measured). l1
// scaling (13 / 14) was 1 ms slower; the hybrid variants are exact Gauss-Seidel on one thread
// and block-Jacobi between threads, on the same blocks on both legs.
// Defaults by measurement (dam break, 1 thread, scratch driver, solve time over the rest of the
// step, alternating runs; hierarchies kept 8 solves): no aggressive coarsening and a strong
// threshold of 0.4 take 7.0 PCG iterations a step instead of 11.9 at 23k particles and 7.2
// instead of 12.0 at 86k, solve/rest 0.97–1.00 against 1.08–1.14 (23k), 1.12–1.15 against
// 1.14–1.22 (86k), 1.02 against 1.05 (6.5k). Aggressive coarsening on one level (the former
// default) paid when the hierarchy was rebuilt every 2.7 steps (before the free-surface identity
// rows); 2 levels: 18.8 iterations; PMIS (8): 16.1; threshold 0.25 / 0.7 (with aggressive): 14.2 / 14.0.
struct AmgOptions {
  int coarsen_type = 10;          // 10 HMIS, 8 PMIS
  int aggressive_levels = 0;      // levels coarsened aggressively
  double strong_threshold = 0.4;
  int interp_type = 6;            // extended+i
  int interp_max_elements = 4;
  int relax_down_type = 3;        // hybrid Gauss-Seidel, forward
  int relax_up_type = 4;          // hybrid Gauss-Seidel, backward
  int sweeps = 1;
};

std::unique_ptr<PressureLinearSolver> make_hypre_amg_cg(double tolerance, int max_iterations,
                                                        const AmgOptions& options);

std::unique_ptr<PressureLinearSolver> make_pressure_solver(PressureSolver kind, double tolerance,
                                                           int max_iterations);

}  // namespace boilcht::fluid

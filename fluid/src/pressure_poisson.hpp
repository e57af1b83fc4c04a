// Linear solvers for the pressure Poisson equation A P = b (A symmetric positive definite: the
// pair-averaged MPS Laplacian, Dirichlet P = 0 on the free surface, plus the compressibility
// diagonal 1/(ρc²Δt²)). Swappable behind one interface, built by one factory from the scene name:
//   "cg_jacobi"  Eigen ConjugateGradient, diagonal preconditioner, warm-started
//   "cg_ic"      Eigen ConjugateGradient, IncompleteCholesky (AMD ordering), warm-started
//   "bicgstab"   Eigen BiCGSTAB, diagonal preconditioner, warm-started
//   "cholmod"    SuiteSparse CHOLMOD supernodal LLᵀ (direct; warm start irrelevant)
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <string_view>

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
};

std::unique_ptr<PressureLinearSolver> make_pressure_solver(std::string_view name, double tolerance,
                                                           int max_iterations);

}  // namespace boilcht::fluid

#include "lagrangian/pressure_poisson.hpp"

#include <Eigen/CholmodSupport>

#include "boilcht/fluid/fluid.hpp"

namespace boilcht::fluid {
namespace {

double relative_residual(const SparseMatrixR& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const double nb = b.norm();
  const Eigen::VectorXd r = b - a * x;
  return nb > 0.0 ? r.norm() / nb : r.norm();
}

class Cholmod final : public PressureLinearSolver {
 public:
  explicit Cholmod(double tol) : tol_(tol) {}
  LinearSolveResult solve(const SparseMatrixR& a, const Eigen::VectorXd& b,
                          Eigen::VectorXd& x) override {
    // A is symmetric, so its CSR arrays are also its CSC arrays.
    const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::ColMajor, int>> ac(
        a.rows(), a.cols(), a.nonZeros(), a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr());
    lower_ = ac.triangularView<Eigen::Lower>();
    solver_.compute(lower_);
    if (solver_.info() != Eigen::Success) return {false, 0, 0.0};
    x = solver_.solve(b);
    const double res = relative_residual(a, b, x);
    return {solver_.info() == Eigen::Success && res <= std::max(tol_, 1e-10), 1, res};
  }
  std::string name() const override { return "cholmod"; }

 private:
  double tol_;
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> lower_;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double, Eigen::ColMajor, int>, Eigen::Lower>
      solver_;
};

}  // namespace

std::unique_ptr<PressureLinearSolver> make_pressure_solver(PressureSolver kind, double tolerance,
                                                           int max_iterations) {
  if (kind == PressureSolver::cholmod) return std::make_unique<Cholmod>(tolerance);
  return make_hypre_amg_cg(tolerance, max_iterations, AmgOptions{});
}

}  // namespace boilcht::fluid

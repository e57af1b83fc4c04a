// "amg_cg": Hypre PCG preconditioned by one BoomerAMG V-cycle, on one MPI rank (MPI_COMM_SELF).
// Hypre is built on MPI, so the first solver of a process starts MPI (and Hypre) itself when the
// program has not, and registers their finalisation at exit.
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "lagrangian/pressure_poisson.hpp"

namespace boilcht::fluid {
namespace {

// The Eigen index arrays are handed to Hypre without conversion.
static_assert(std::is_same_v<HYPRE_Int, int> && std::is_same_v<HYPRE_BigInt, int> &&
              std::is_same_v<HYPRE_Complex, double>);

void finalize_hypre() { HYPRE_Finalize(); }

void finalize_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

// MPI may be initialised once per process and never again after MPI_Finalize; the once-flag is
// the only process-wide state here, because MPI itself is process-wide. A program that started
// MPI itself also finalises it; we then only finalise Hypre (atexit runs in reverse order, so
// Hypre always goes before MPI).
void start_mpi_and_hypre() {
  static std::once_flag once;
  std::call_once(once, [] {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized) throw ConfigError("fluid: pressure_solver amg_cg needs MPI, already finalised");
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw ConfigError("fluid: pressure_solver amg_cg could not initialise MPI");
      std::atexit(finalize_mpi);
    }
    if (HYPRE_Init() != 0) throw ConfigError("fluid: pressure_solver amg_cg could not start Hypre");
    std::atexit(finalize_hypre);
  });
}

// Owning handles for the Hypre objects (each destroyed by its own function).
template <class H, HYPRE_Int (*Destroy)(H)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(H h) : h_(h) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : h_(o.h_) { o.h_ = nullptr; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      h_ = o.h_;
      o.h_ = nullptr;
    }
    return *this;
  }
  ~Handle() { reset(); }
  void reset() {
    if (h_) Destroy(h_);
    h_ = nullptr;
  }
  H get() const { return h_; }
  explicit operator bool() const { return h_ != nullptr; }

 private:
  H h_ = nullptr;
};
using ParMatrix = Handle<HYPRE_ParCSRMatrix, HYPRE_ParCSRMatrixDestroy>;
using ParVector = Handle<HYPRE_ParVector, HYPRE_ParVectorDestroy>;
using PcgSolver = Handle<HYPRE_Solver, HYPRE_ParCSRPCGDestroy>;
using AmgSolver = Handle<HYPRE_Solver, HYPRE_BoomerAMGDestroy>;


// An AMG hierarchy with the matrix it was set up from (kept alive with it), and the number of
// solves it has preconditioned. Shared, immutable between solves, by the solver and the
// checkpoints that saved it (BoomerAMGSolve overwrites only the finest level's matrix and
// vectors, and its work vectors, at the start of each solve).
struct Hierarchy {
  ParMatrix matrix;
  AmgSolver amg;
  int size = 0;
};
struct KeptHierarchy {
  std::shared_ptr<Hierarchy> hierarchy;
  int solves = 0;
};

// The preconditioner's set-up is done by us (explicitly, or not at all when the hierarchy is
// kept), not by PCG's set-up.
HYPRE_Int keep_hierarchy(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector) {
  return 0;
}

class HypreAmgCg final : public PressureLinearSolver {
 public:
  HypreAmgCg(double tol, int maxit, const AmgOptions& opt) : tol_(tol), maxit_(maxit), opt_(opt) {
    start_mpi_and_hypre();
  }

  LinearSolveResult solve(const SparseMatrixR& a, const Eigen::VectorXd& b,
                          Eigen::VectorXd& x) override {
    const int m = static_cast<int>(a.rows());
    const double nb = b.norm();
    if (m == 0 || nb == 0.0) {  // the exact solution; Hypre would divide by |b| = 0
      x.setZero(m);
      return {true, 0, 0.0};
    }
    if (!a.isCompressed()) throw ConfigError("fluid: amg_cg needs a compressed matrix");
    // Like the Eigen solvers, an initial guess that already meets the tolerance is kept (Hypre's
    // PCG would always do one iteration).
    r_ = b;  // b − A x in a kept vector, not a temporary per solve
    r_.noalias() -= a * x;
    const double res0 = r_.norm() / nb;
    if (res0 <= tol_) return {true, 0, res0};
    if (m != size_) resize(m);
    ParMatrix mat = assemble(a);
    HYPRE_ParCSRMatrix par_a = mat.get();
    set_vector(b_, b.data());
    set_vector(x_, x.data());
    HYPRE_ParVector par_b = b_.get(), par_x = x_.get();

    // amg_setup_interval = 1: a new hierarchy every solve, so that the result depends on this
    // matrix only. Above 1 a hierarchy serves up to that many solves of the same unknown count:
    // the V-cycle of a nearby matrix (its finest level smooths with this one) is still an SPD
    // preconditioner, so PCG meets the same tolerance, in a few more iterations.
    const bool fresh = !kept_.hierarchy || kept_.hierarchy->size != m || kept_.solves >= interval_;
    if (fresh) kept_ = {set_up(std::move(mat), par_b, par_x), 0};
    const Eigen::VectorXd x0 = fresh ? Eigen::VectorXd() : x;
    LinearSolveResult r = pcg(par_a, par_b, par_x, x);
    if (!r.converged && !fresh) {  // an old hierarchy is no excuse: retry with a new one
      x = x0;
      set_vector(x_, x.data());
      kept_ = {set_up(std::move(mat), par_b, par_x), 0};
      r = pcg(par_a, par_b, par_x, x);
    }
    ++kept_.solves;
    if (interval_ == 1) kept_ = {};  // nothing kept: the next solve starts afresh anyway
    return r;
  }
  std::string name() const override { return "amg_cg"; }
  void set_setup_interval(int solves) override { interval_ = solves; }
  std::shared_ptr<const void> kept_state() const override {
    return kept_.hierarchy ? std::make_shared<const KeptHierarchy>(kept_) : nullptr;
  }
  void adopt_state(const std::shared_ptr<const void>& state) override {
    kept_ = state ? *static_cast<const KeptHierarchy*>(state.get()) : KeptHierarchy{};
  }

 private:
  LinearSolveResult pcg(HYPRE_ParCSRMatrix par_a, HYPRE_ParVector par_b, HYPRE_ParVector par_x,
                        Eigen::VectorXd& x) {
    const PcgSolver pcg = make_pcg(kept_.hierarchy->amg.get());
    HYPRE_ClearAllErrors();  // Hypre's error flag is process-wide and sticky
    HYPRE_ParCSRPCGSetup(pcg.get(), par_a, par_b, par_x);
    // Converged and residual as the Eigen CG reports them: PCG's own test on its recurred
    // |r|/|b|. Testing the true residual instead failed on the shear channel, where it stays at
    // 1.7e-8 for a tolerance of 1e-8 (round-off floor) through 2000 iterations.
    const HYPRE_Int err = HYPRE_ParCSRPCGSolve(pcg.get(), par_a, par_b, par_x);
    HYPRE_ClearAllErrors();
    HYPRE_Int iterations = 0;
    double res = 0.0;
    HYPRE_ParCSRPCGGetNumIterations(pcg.get(), &iterations);
    HYPRE_ParCSRPCGGetFinalRelativeResidualNorm(pcg.get(), &res);
    const double* xs = hypre_VectorData(hypre_ParVectorLocalVector(x_.get()));
    std::copy_n(xs, size_, x.data());
    return {err == 0 && res <= tol_ && x.allFinite(), iterations, res};
  }

  // The vectors follow the unknown count.
  void resize(int m) {
    size_ = m;
    b_ = make_vector(m);
    x_ = make_vector(m);
  }

  static ParVector make_vector(int m) {
    HYPRE_BigInt starts[2] = {0, m};
    HYPRE_ParVector v = nullptr;
    HYPRE_ParVectorCreate(MPI_COMM_SELF, m, starts, &v);
    HYPRE_ParVectorInitialize(v);
    return ParVector(v);
  }

  // Copied into the vector's own storage (one rank: the local vector is the whole vector).
  void set_vector(const ParVector& v, const double* values) const {
    std::copy_n(values, size_, hypre_VectorData(hypre_ParVectorLocalVector(v.get())));
  }

  // The matrix as a ParCSR matrix of one rank, its arrays written directly (an IJ matrix's
  // SetValues and Assemble cost ~1.5 ms a step at 20k unknowns, 1 thread), in the layout IJ
  // assembly gives them: each row's diagonal entry swapped to the front (Hypre's smoothers read
  // it there), no off-diagonal block. The same arrays, so the same solve, bit for bit.
  ParMatrix assemble(const SparseMatrixR& a) const {
    const int m = size_;
    const int nnz = static_cast<int>(a.nonZeros());
    HYPRE_BigInt starts[2] = {0, m};
    HYPRE_ParCSRMatrix h = nullptr;
    HYPRE_ParCSRMatrixCreate(MPI_COMM_SELF, m, m, starts, starts, 0, nnz, 0, &h);
    ParMatrix par(h);
    HYPRE_ParCSRMatrixInitialize(h);
    hypre_CSRMatrix* diag = hypre_ParCSRMatrixDiag(h);
    int* ia = hypre_CSRMatrixI(diag);
    int* ja = hypre_CSRMatrixJ(diag);
    double* va = hypre_CSRMatrixData(diag);
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    const double* val = a.valuePtr();
    std::copy_n(outer, m + 1, ia);
    std::copy_n(inner, nnz, ja);
    std::copy_n(val, nnz, va);
    for (int r = 0; r < m; ++r) {
      int k = outer[r];
      while (k < outer[r + 1] - 1 && ja[k] != r) ++k;
      std::swap(ja[outer[r]], ja[k]);
      std::swap(va[outer[r]], va[k]);
    }
    hypre_CSRMatrixNumRownnz(hypre_ParCSRMatrixOffd(h)) = 0;
    return par;
  }

  // The hierarchy of the matrix mat, which it keeps (the coarse levels were built from it).
  std::shared_ptr<Hierarchy> set_up(ParMatrix mat, HYPRE_ParVector par_b, HYPRE_ParVector par_x) const {
    auto h = std::make_shared<Hierarchy>();
    h->matrix = std::move(mat);
    h->size = size_;
    HYPRE_Solver amg = nullptr;
    HYPRE_BoomerAMGCreate(&amg);
    h->amg = AmgSolver(amg);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);  // one V-cycle per preconditioner application
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_BoomerAMGSetCoarsenType(amg, opt_.coarsen_type);
    HYPRE_BoomerAMGSetAggNumLevels(amg, opt_.aggressive_levels);
    HYPRE_BoomerAMGSetStrongThreshold(amg, opt_.strong_threshold);
    HYPRE_BoomerAMGSetInterpType(amg, opt_.interp_type);
    HYPRE_BoomerAMGSetPMaxElmts(amg, opt_.interp_max_elements);
    HYPRE_BoomerAMGSetCycleRelaxType(amg, opt_.relax_down_type, 1);
    HYPRE_BoomerAMGSetCycleRelaxType(amg, opt_.relax_up_type, 2);
    HYPRE_BoomerAMGSetNumSweeps(amg, opt_.sweeps);
    HYPRE_BoomerAMGSetCycleRelaxType(amg, 9, 3);  // Gaussian elimination on the coarsest level
    HYPRE_BoomerAMGSetRelaxOrder(amg, 0);  // lexicographic: keeps the V-cycle symmetric for CG
    HYPRE_ClearAllErrors();
    HYPRE_BoomerAMGSetup(amg, h->matrix.get(), par_b, par_x);
    HYPRE_ClearAllErrors();
    return h;
  }

  PcgSolver make_pcg(HYPRE_Solver amg) const {
    HYPRE_Solver pcg = nullptr;
    HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg);
    PcgSolver sv(pcg);
    HYPRE_PCGSetTwoNorm(pcg, 1);  // stop on |r|/|b| (2-norms) like the Eigen solvers
    HYPRE_PCGSetTol(pcg, tol_);
    HYPRE_PCGSetAbsoluteTol(pcg, 0.0);
    HYPRE_PCGSetMaxIter(pcg, maxit_);
    HYPRE_PCGSetPrintLevel(pcg, 0);
    HYPRE_ParCSRPCGSetPrecond(pcg, HYPRE_BoomerAMGSolve, keep_hierarchy, amg);
    return sv;
  }

  double tol_;
  int maxit_;
  AmgOptions opt_;
  int interval_ = 1;
  int size_ = -1;
  ParVector b_, x_;
  Eigen::VectorXd r_;
  KeptHierarchy kept_;
};

}  // namespace

std::unique_ptr<PressureLinearSolver> make_hypre_amg_cg(double tolerance, int max_iterations,
                                                        const AmgOptions& options) {
  return std::make_unique<HypreAmgCg>(tolerance, max_iterations, options);
}

}  // namespace boilcht::fluid

// CVODE (BDF, Newton) driver for the heater: owns the SUNContext, vectors, matrix and linear
// solver; static trampolines forward CVODE's C callbacks to the conduction operator.
#include "cvode_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "config_checks.hpp"

namespace boilcht::heater {
namespace {

CvodeIntegrator* me(void* p) { return static_cast<CvodeIntegrator*>(p); }

// CVODE's default of 500 steps per CVode call is far too few for a fine grid over many
// periods; a hard cap still catches a run-away integration.
constexpr long kMaxStepsPerCall = 2000000;
// SPGMR Krylov dimension: the line preconditioner leaves only the weak x coupling to GMRES.
constexpr int kKrylovDimension = 20;
// SPGMR linear tolerance = eplifac x the Newton tolerance (see CVodeSetEpsLin below).
constexpr double kLinearToleranceFactor = 0.01;

}  // namespace

void CvodeIntegrator::Free::operator()(std::remove_pointer_t<SUNContext>* p) const {
  SUNContext c = p;
  SUNContext_Free(&c);
}
void CvodeIntegrator::Free::operator()(std::remove_pointer_t<N_Vector>* p) const { N_VDestroy(p); }
void CvodeIntegrator::Free::operator()(std::remove_pointer_t<SUNMatrix>* p) const { SUNMatDestroy(p); }
void CvodeIntegrator::Free::operator()(std::remove_pointer_t<SUNLinearSolver>* p) const {
  SUNLinSolFree(p);
}
void CvodeIntegrator::CvodeMemFree::operator()(void* p) const { CVodeFree(&p); }

void CvodeIntegrator::check(int flag, const char* call) const {
  if (flag >= 0) return;  // CV_SUCCESS, CV_TSTOP_RETURN and warnings are >= 0
  char* name = CVodeGetReturnFlagName(flag);
  std::string what = std::string(call) + " failed (" + (name ? name : "?") + ") at t = " +
                     format_number(t_) + " s";
  std::free(name);
  if (!last_message_.empty()) what += ": " + last_message_;
  double t_now = t_;
  if (cvode_) CVodeGetCurrentTime(cvode_.get(), &t_now);
  throw SolverFailure(what, t_now);
}

void CvodeIntegrator::check_ls(int flag, const char* call) const {
  if (flag != 0)
    throw SolverFailure(std::string(call) + " failed with code " + std::to_string(flag) +
                            " at t = " + format_number(t_) + " s",
                        t_);
}

template <class T>
T* CvodeIntegrator::check_ptr(T* p, const char* call) const {
  if (p == nullptr) throw SolverFailure(std::string(call) + " returned NULL (out of memory?)", t_);
  return p;
}

CvodeIntegrator::CvodeIntegrator(ConductionOperator& op, const PowerRamp& ramp,
                                 const SolverConfig& solver, double t_min, double t_max,
                                 const std::vector<double>& theta0)
    : op_(&op), ramp_(&ramp), kind_(solver.linear_solver), t_min_(t_min), t_max_(t_max) {
  SUNContext ctx = nullptr;
  check_ls(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  context_.reset(ctx);

  const StateLayout& L = op.layout();
  const sunindextype n = L.size();
  y_.reset(check_ptr(N_VNew_Serial(n, ctx), "N_VNew_Serial"));
  atol_.reset(check_ptr(N_VNew_Serial(n, ctx), "N_VNew_Serial"));
  N_VConst(0.0, y_.get());  // no energy crossed or generated at t = 0
  for (int c = 0; c < L.cells; ++c) N_VGetArrayPointer(y_.get())[L.theta(c)] = theta0[static_cast<std::size_t>(c)];

  // Absolute tolerances: atol_K on every temperature rise; on the energy components the
  // energy that would raise the mean temperature of their share of the heater by atol_K.
  double* a = N_VGetArrayPointer(atol_.get());
  const double e_scale = solver.atol_K * op.total_capacity();
  for (int i = 0; i < L.nx; ++i) {
    a[L.bottom_energy(i)] = e_scale / L.nx;
    a[L.top_energy(i)] = e_scale / L.nx;
  }
  for (int c = 0; c < L.cells; ++c) a[L.theta(c)] = solver.atol_K;
  a[L.generated()] = e_scale;

  void* mem = check_ptr(CVodeCreate(CV_BDF, ctx), "CVodeCreate");
  cvode_.reset(mem);
  check(CVodeSetErrHandlerFn(mem, &CvodeIntegrator::error_handler, this), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem, &CvodeIntegrator::rhs, 0.0, y_.get()), "CVodeInit");
  check(CVodeSVtolerances(mem, solver.rtol, atol_.get()), "CVodeSVtolerances");
  check(CVodeSetUserData(mem, this), "CVodeSetUserData");
  check(CVodeSetMaxNumSteps(mem, kMaxStepsPerCall), "CVodeSetMaxNumSteps");
  if (solver.max_step_s > 0.0) check(CVodeSetMaxStep(mem, solver.max_step_s), "CVodeSetMaxStep");

  const CscMatrix& J = op.jacobian();
  switch (kind_) {
    case LinearSolver::klu:
      matrix_.reset(check_ptr(SUNSparseMatrix(n, n, J.nnz(), CSC_MAT, ctx), "SUNSparseMatrix"));
      linear_solver_.reset(check_ptr(SUNLinSol_KLU(y_.get(), matrix_.get(), ctx), "SUNLinSol_KLU"));
      // I - gamma J is structurally symmetric but for the energy rows: AMD (0) orders it for
      // less fill than SUNDIALS' default COLAMD.
      check_ls(SUNLinSol_KLUSetOrdering(linear_solver_.get(), 0), "SUNLinSol_KLUSetOrdering");
      break;
    case LinearSolver::band: {
      const sunindextype mu = J.upper_bandwidth();
      const sunindextype ml = J.lower_bandwidth();
      matrix_.reset(check_ptr(SUNBandMatrix(n, mu, ml, ctx), "SUNBandMatrix"));
      linear_solver_.reset(check_ptr(SUNLinSol_Band(y_.get(), matrix_.get(), ctx), "SUNLinSol_Band"));
      break;
    }
    case LinearSolver::dense:
      matrix_.reset(check_ptr(SUNDenseMatrix(n, n, ctx), "SUNDenseMatrix"));
      linear_solver_.reset(check_ptr(SUNLinSol_Dense(y_.get(), matrix_.get(), ctx), "SUNLinSol_Dense"));
      break;
    case LinearSolver::spgmr:
      preconditioner_ = std::make_unique<LinePreconditioner>(J, L);
      linear_solver_.reset(check_ptr(
          SUNLinSol_SPGMR(y_.get(), SUN_PREC_LEFT, kKrylovDimension, ctx), "SUNLinSol_SPGMR"));
      break;
  }
  check(CVodeSetLinearSolver(mem, linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
  if (kind_ == LinearSolver::spgmr) {
    check(CVodeSetPreconditioner(mem, &CvodeIntegrator::prec_setup, &CvodeIntegrator::prec_solve),
          "CVodeSetPreconditioner");
    // Exact J v from the assembled Jacobian: no difference-quotient RHS evaluations.
    check(CVodeSetJacTimes(mem, nullptr, &CvodeIntegrator::jac_times), "CVodeSetJacTimes");
    // The energy invariant is kept only as well as each Newton system is solved (w^T residual
    // per iteration). Measured on the 64 x 64 benchmark: eplifac 0.05 (default) gives
    // balance_rel 1.8e-7 in 226 steps, 0.01 gives 3.3e-8 in 185 steps at the same wall time.
    check(CVodeSetEpsLin(mem, kLinearToleranceFactor), "CVodeSetEpsLin");
  } else {
    check(CVodeSetJacFn(mem, &CvodeIntegrator::jacobian), "CVodeSetJacFn");
    // J is constant: recomputing it on a schedule is pointless (CVLS still does on a
    // convergence failure); the iteration matrix I - gamma J is refactored when gamma moves.
    // A face law makes it state-dependent: then it is re-evaluated at every matrix setup
    // (its few entries are cheap; a stale dq/dT across a boiling regime costs Newton failures).
    const bool law = op.face_law_top();
    check(CVodeSetJacEvalFrequency(mem, law ? 1 : std::numeric_limits<long>::max() / 4),
          "CVodeSetJacEvalFrequency");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

const double* CvodeIntegrator::state() const { return N_VGetArrayPointer(y_.get()); }

void CvodeIntegrator::integrate_to(double t_stop) {
  void* mem = cvode_.get();
  check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime");
  double t_ret = t_;
  last_message_.clear();
  const int flag = CVode(mem, t_stop, y_.get(), &t_ret, CV_NORMAL);
  stepped_since_reinit_ = true;
  if (pending_) {
    std::exception_ptr e = pending_;
    pending_ = nullptr;
    std::rethrow_exception(e);
  }
  check(flag, "CVode");
  // CVODE returns the solution interpolated at t_stop and t_ret == t_stop; set it exactly.
  t_ = t_stop;
  const double* y = state();
  for (int k = 0; k < op_->layout().size(); ++k)
    if (!std::isfinite(y[k]))
      throw SolverFailure("CVode returned a non-finite heater state at t = " + format_number(t_) + " s",
                          t_);
}

void CvodeIntegrator::reinit() {
  accumulate_statistics(base_);
  base_.reinits += 1;
  check(CVodeReInit(cvode_.get(), t_, y_.get()), "CVodeReInit");
  stepped_since_reinit_ = false;
}

void CvodeIntegrator::restart_from(double t, const std::vector<double>& state) {
  if (static_cast<int>(state.size()) != op_->layout().size())
    throw SolverFailure("restart_from: the saved heater state has the wrong size", t_);
  accumulate_statistics(base_);
  base_.reinits += 1;
  std::copy(state.begin(), state.end(), N_VGetArrayPointer(y_.get()));
  t_ = t;
  check(CVodeReInit(cvode_.get(), t_, y_.get()), "CVodeReInit");
  stepped_since_reinit_ = false;
}

void CvodeIntegrator::accumulate_statistics(SolverStatistics& s) const {
  // After CVodeReInit and before the next CVode call the counters are either already zero
  // (core) or still the old ones (linear solver interface): count nothing then.
  if (!stepped_since_reinit_) return;
  void* mem = cvode_.get();
  long v = 0;
  check(CVodeGetNumSteps(mem, &v), "CVodeGetNumSteps");
  s.steps += v;
  check(CVodeGetNumRhsEvals(mem, &v), "CVodeGetNumRhsEvals");
  s.rhs_evaluations += v;
  check(CVodeGetNumLinRhsEvals(mem, &v), "CVodeGetNumLinRhsEvals");
  s.rhs_evaluations += v;
  check(CVodeGetNumLinSolvSetups(mem, &v), "CVodeGetNumLinSolvSetups");
  s.linear_setups += v;
  check(CVodeGetNumErrTestFails(mem, &v), "CVodeGetNumErrTestFails");
  s.error_test_failures += v;
  check(CVodeGetNumNonlinSolvIters(mem, &v), "CVodeGetNumNonlinSolvIters");
  s.nonlinear_iterations += v;
  check(CVodeGetNumNonlinSolvConvFails(mem, &v), "CVodeGetNumNonlinSolvConvFails");
  s.nonlinear_convergence_failures += v;
  if (kind_ == LinearSolver::spgmr) {
    // Matrix-free: a "Jacobian evaluation" is a preconditioner setup.
    check(CVodeGetNumPrecEvals(mem, &v), "CVodeGetNumPrecEvals");
    s.jacobian_evaluations += v;
    check(CVodeGetNumLinIters(mem, &v), "CVodeGetNumLinIters");
    s.linear_iterations += v;
  } else {
    check(CVodeGetNumJacEvals(mem, &v), "CVodeGetNumJacEvals");
    s.jacobian_evaluations += v;
  }
}

SolverStatistics CvodeIntegrator::statistics() const {
  SolverStatistics s = base_;
  accumulate_statistics(s);
  if (stepped_since_reinit_) check(CVodeGetLastStep(cvode_.get(), &s.last_step_s), "CVodeGetLastStep");
  return s;
}

// ---- callbacks: never let a C++ exception cross CVODE's C frames ----

int CvodeIntegrator::rhs(double t, N_Vector y, N_Vector ydot, void* self) {
  CvodeIntegrator* s = me(self);
  try {
    // Round-off at a table's ends must not turn into an out-of-range error: advance_to has
    // already checked the requested interval lies inside the table.
    const double tc = t < s->t_min_ ? s->t_min_ : (t > s->t_max_ ? s->t_max_ : t);
    // A face law that cannot be evaluated at this trial state: recoverable, CVODE cuts the step.
    if (!s->op_->rates(t, s->ramp_->power_density(tc), N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)))
      return 1;
    // A NaN/inf anywhere (overflowing power or temperatures) makes the sum non-finite. CVODE
    // does not reliably stop on non-finite values (NaN step sizes can loop), so stop it here.
    const double* f = N_VGetArrayPointer(ydot);
    double sum = 0.0;
    for (sunindextype k = 0, n = N_VGetLength(ydot); k < n; ++k) sum += f[k];
    if (!std::isfinite(sum))
      throw SolverFailure("CVode right-hand side: heater rates not finite at t = " + format_number(t) +
                              " s (temperature or power overflow)",
                          t);
    return 0;
  } catch (...) {
    s->pending_ = std::current_exception();
    return -1;  // unrecoverable
  }
}

void CvodeIntegrator::fill_matrix(SUNMatrix M) const {
  const CscMatrix& J = op_->jacobian();
  switch (kind_) {
    case LinearSolver::klu: {
      // Same pattern every time: copy the assembled arrays.
      sunindextype* ptr = SUNSparseMatrix_IndexPointers(M);
      sunindextype* idx = SUNSparseMatrix_IndexValues(M);
      double* val = SUNSparseMatrix_Data(M);
      std::copy(J.col_ptr.begin(), J.col_ptr.end(), ptr);
      std::copy(J.row_idx.begin(), J.row_idx.end(), idx);
      std::copy(J.values.begin(), J.values.end(), val);
      break;
    }
    case LinearSolver::band:
    case LinearSolver::dense: {
      // Scatter the CSC entries into the band or dense storage.
      SUNMatZero(M);
      const bool band = kind_ == LinearSolver::band;
      for (std::int64_t c = 0; c < J.n; ++c)
        for (std::int64_t k = J.col_ptr[c]; k < J.col_ptr[c + 1]; ++k)
          (band ? SM_ELEMENT_B(M, J.row_idx[k], c) : SM_ELEMENT_D(M, J.row_idx[k], c)) = J.values[k];
      break;
    }
    case LinearSolver::spgmr:
      break;
  }
}

int CvodeIntegrator::jacobian(double t, N_Vector y, N_Vector, SUNMatrix J, void* self, N_Vector,
                              N_Vector, N_Vector) {
  CvodeIntegrator* s = me(self);
  if (!s->op_->refresh_face_law_jacobian(t, N_VGetArrayPointer(y))) return 1;  // recoverable
  s->fill_matrix(J);
  return 0;
}

int CvodeIntegrator::jac_times(N_Vector v, N_Vector Jv, double, N_Vector, N_Vector, void* self,
                               N_Vector) {
  me(self)->op_->jacobian().multiply(N_VGetArrayPointer(v), N_VGetArrayPointer(Jv));
  return 0;
}

int CvodeIntegrator::prec_setup(double, N_Vector, N_Vector, int, int* jcur, double gamma,
                                void* self) {
  me(self)->preconditioner_->setup(gamma);
  *jcur = SUNTRUE;  // J~ is exact and constant: always current
  return 0;
}

int CvodeIntegrator::prec_solve(double, N_Vector, N_Vector, N_Vector r, N_Vector z, double, double,
                                int, void* self) {
  me(self)->preconditioner_->solve(N_VGetArrayPointer(r), N_VGetArrayPointer(z));
  return 0;
}

void CvodeIntegrator::error_handler(int code, const char* module, const char* function, char* msg,
                                    void* self) {
  // Keep CVODE quiet on stderr; the message goes into the SolverFailure text instead.
  if (code < 0)
    me(self)->last_message_ = std::string(module ? module : "") + "::" +
                              (function ? function : "") + ": " + (msg ? msg : "");
}

}  // namespace boilcht::heater

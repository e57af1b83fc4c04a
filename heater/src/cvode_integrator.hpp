// Internal: RAII owner of one CVODE (BDF) integration of the conduction operator.
#pragma once

#include <exception>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "boilcht/heater/heater.hpp"
#include "conduction_operator.hpp"
#include "line_preconditioner.hpp"

namespace boilcht::heater {

class CvodeIntegrator {
 public:
  // t_min/t_max: the times at which the power may be evaluated (table range; +-inf otherwise).
  // theta0: initial temperature rise per cell (energy integrals start at zero).
  CvodeIntegrator(ConductionOperator& op, const PowerRamp& ramp, const SolverConfig& solver,
                  double t_min, double t_max, const std::vector<double>& theta0);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Integrate from time() to exactly t_stop (> time()) with CVodeSetStopTime, so the step
  // sequence never crosses t_stop and the returned state is at t_stop itself. throws SolverFailure.
  void integrate_to(double t_stop);
  // Restart the BDF history at time() (order 1, fresh step size): done where the right-hand
  // side has a derivative discontinuity (table corner) or a jump (new coupled flux).
  void reinit();
  bool has_history() const { return stepped_since_reinit_; }
  // Go back to a saved state (coupling iterations): copy it in and restart BDF at t.
  void restart_from(double t, const std::vector<double>& state);

  double time() const { return t_; }
  const double* state() const;
  SolverStatistics statistics() const;

 private:
  struct Free {
    void operator()(std::remove_pointer_t<SUNContext>* p) const;
    void operator()(std::remove_pointer_t<N_Vector>* p) const;
    void operator()(std::remove_pointer_t<SUNMatrix>* p) const;
    void operator()(std::remove_pointer_t<SUNLinearSolver>* p) const;
  };
  struct CvodeMemFree {
    void operator()(void* p) const;
  };

  static int rhs(double t, N_Vector y, N_Vector ydot, void* self);
  static int jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* self, N_Vector,
                      N_Vector, N_Vector);
  static int jac_times(N_Vector v, N_Vector Jv, double t, N_Vector y, N_Vector fy, void* self,
                       N_Vector tmp);
  static int prec_setup(double t, N_Vector y, N_Vector fy, int jok, int* jcur, double gamma,
                        void* self);
  static int prec_solve(double t, N_Vector y, N_Vector fy, N_Vector r, N_Vector z, double gamma,
                        double delta, int lr, void* self);
  static void error_handler(int code, const char* module, const char* function, char* msg,
                            void* self);

  void check(int flag, const char* call) const;  // CVODE return values: throws SolverFailure
  void check_ls(int flag, const char* call) const;  // SUNLinSol/SUNMatrix return values
  template <class T>
  T* check_ptr(T* p, const char* call) const;
  void fill_matrix(SUNMatrix J) const;
  void accumulate_statistics(SolverStatistics& s) const;

  ConductionOperator* op_;  // non-const: a face law rewrites its Jacobian entries
  const PowerRamp* ramp_;
  LinearSolver kind_;
  double t_min_, t_max_;
  double t_ = 0.0;
  bool stepped_since_reinit_ = false;
  SolverStatistics base_;  // counters of finished segments (CVodeReInit zeroes CVODE's)
  std::exception_ptr pending_;  // exception raised inside a callback, rethrown after CVode
  std::string last_message_;
  std::unique_ptr<LinePreconditioner> preconditioner_;

  // Declared in creation order: destroyed in reverse (CVODE memory first, context last).
  std::unique_ptr<std::remove_pointer_t<SUNContext>, Free> context_;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, Free> y_;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, Free> atol_;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, Free> matrix_;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, Free> linear_solver_;
  std::unique_ptr<void, CvodeMemFree> cvode_;
};

}  // namespace boilcht::heater

#include "run_log.hpp"

#include <fmt/format.h>

#include <sys/resource.h>

#include "output/atomic_file.hpp"

namespace boilcht {

double process_cpu_s() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

void RunLog::statistics(const heater::SolverStatistics& s) {
  line(fmt::format("heater CVODE: steps {}, rhs evaluations {}, jacobian evaluations {}, linear setups {}, "
                   "linear iterations {}, nonlinear iterations {}, error-test failures {}, "
                   "nonlinear convergence failures {}, re-initialisations {}",
                   s.steps, s.rhs_evaluations, s.jacobian_evaluations, s.linear_setups, s.linear_iterations,
                   s.nonlinear_iterations, s.error_test_failures, s.nonlinear_convergence_failures, s.reinits));
}

void RunLog::flush() { output::write_file_atomically(file_, text_); }

}  // namespace boilcht

// Accuracy against cost for the heater: the slab of verification.md §5.1 (Bi = 1, exponential
// power, Fo = 1) over a grid of cells × rtol: face-flux and mean-rise errors against the closed
// form, CVODE steps and wall time. Prints one table (the heater's speed/accuracy trade).
#include <boilcht/heater/heater.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "../heater_test_support.hpp"
#include "../slab_exact.hpp"

int main() {
  using namespace boilcht::heater;
  using namespace boilcht::heater::slab;
  const double bi = 1.0;
  const Exact ex = slab_exact(bi, kTEnd);
  std::printf("| cells | rtol | mean-rise error | face-flux error | CVODE steps | RHS | wall ms |\n|---|---|---|---|---|---|---|\n");
  for (int cells : {10, 20, 40, 80}) {
    for (double rtol : {1e-3, 1e-4, 1e-6, 1e-8}) {
      HeaterConfig c;
      c.width_m = 1e-3;
      c.initial_temperature_K = kTinf;
      c.layers = {boilcht::heater::testing::layer("slab", kL, cells, kRho, kCp, kK, true)};
      c.power.shape = PowerShape::exponential;
      c.power.power_density_W_m3 = kQ0;
      c.power.period_s = kTau;
      c.top = boilcht::heater::testing::face_convection(bi * kK / kL, kTinf);
      c.solver.rtol = rtol;
      c.solver.atol_K = rtol * 1e-2;
      const auto t0 = std::chrono::steady_clock::now();
      HeaterSolver h(c);
      h.advance_to(kTEnd);
      const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const SolverStatistics s = h.statistics();
      std::printf("| %d | %.0e | %.2e | %.2e | %ld | %ld | %.2f |\n", cells, rtol,
                  std::abs((h.mean_temperature() - kTinf) / ex.mean_rise - 1.0),
                  std::abs(h.wall_heat_flux_W_m2() / ex.face_flux - 1.0), s.steps, s.rhs_evaluations, ms);
    }
  }
}

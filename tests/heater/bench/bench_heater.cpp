// Benchmark: 64 x 64 heater (film on substrate, as the default scene), exponential ramp over
// 5 periods, for each linear solver. Counters: CVODE steps, RHS evaluations, Jacobian
// evaluations (preconditioner setups for spgmr), linear setups, linear iterations.
#include <benchmark/benchmark.h>

#include "boilcht/heater/heater.hpp"

namespace {

using namespace boilcht::heater;

HeaterConfig config(LinearSolver s) {
  HeaterConfig c;
  c.width_m = 2e-3;
  c.cells_x = 64;
  Layer foil{"foil", 1e-4, 16, 21450.0, 133.0, 71.6, true, 1.1};
  Layer sub{"substrate", 5e-4, 48, 3980.0, 750.0, 35.0, false, 1.05};
  c.layers = {foil, sub};
  c.power.shape = PowerShape::exponential;
  c.power.power_density_W_m3 = 1e9;
  c.power.period_s = 5e-3;
  c.top.bc = FaceBc::temperature;
  c.top.temperature_K = 300.0;
  c.bottom.bc = FaceBc::adiabatic;
  c.solver.linear_solver = s;
  return c;
}

void bench(benchmark::State& state, LinearSolver s) {
  SolverStatistics stats;
  double balance = 0.0;
  for (auto _ : state) {
    HeaterSolver h(config(s));
    for (int k = 1; k <= 25; ++k) h.advance_to(1e-3 * k);  // output every 1 ms, 5 periods
    stats = h.statistics();
    balance = h.energy().balance_rel();
    benchmark::DoNotOptimize(h.max_temperature());
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["jac"] = static_cast<double>(stats.jacobian_evaluations);
  state.counters["setups"] = static_cast<double>(stats.linear_setups);
  state.counters["lin_iters"] = static_cast<double>(stats.linear_iterations);
  state.counters["balance"] = balance;
}

BENCHMARK_CAPTURE(bench, klu, LinearSolver::klu)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bench, band, LinearSolver::band)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bench, spgmr, LinearSolver::spgmr)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bench, dense, LinearSolver::dense)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

// Cost of the boiling-curve rung (physics.fluid = "boiling_curve"), as a user runs it: the default
// scene cases/power_excursion_boiling_curve.toml end to end (outputs written), and a sweep of 100
// exponential periods, log-spaced from 0.1 ms to 50 s, each run to burnout (12 periods; the
// platinum's melting point stops it). Targets (issue [wall-model]): the scene under 0.5 s, the
// sweep under a minute on this 2-core machine. Not a timed test: label "bench".
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <unistd.h>

#include <cmath>

#include "errors.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace {

const std::filesystem::path scene_file = std::filesystem::path(CASES_DIR) / "power_excursion_boiling_curve.toml";

// One run as `boilcht run --quiet` would do it; true when it ended at burnout (exit 3).
bool run(const std::vector<std::string>& overrides, const std::filesystem::path& out) {
  const boilcht::Scene scene = boilcht::load_scene(scene_file, overrides);
  boilcht::RunOptions options;
  options.out_dir = out;
  options.quiet = true;
  options.overwrite = true;  // each iteration replaces the last one's outputs
  try {
    boilcht::run_simulation(scene, options);
  } catch (const boilcht::RunFailure&) {
    return true;
  }
  return false;
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / fmt::format("boilcht_bench_{}_{}", name, ::getpid());
}

void BM_DefaultScene(benchmark::State& state) {
  for (auto _ : state) run({}, scratch("curve_default"));
}
BENCHMARK(BM_DefaultScene)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_PeriodSweep(benchmark::State& state) {
  const int periods = static_cast<int>(state.range(0));
  int burnt = 0;
  for (auto _ : state) {
    burnt = 0;
    for (int k = 0; k < periods; ++k) {
      const double tau = 1e-4 * std::pow(50.0 / 1e-4, k / (periods - 1.0));
      burnt += run({fmt::format("heater.power.period_s={}", tau), fmt::format("run.end_time_s={}", 12 * tau),
                    fmt::format("run.output_interval_s={}", 12 * tau / 40)},
                   scratch(fmt::format("curve_sweep{}", k)))
                   ? 1
                   : 0;
    }
  }
  state.counters["runs_to_burnout"] = burnt;
}
BENCHMARK(BM_PeriodSweep)->Arg(100)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

// Cost of the exchanger per coupling window against a fluid step, and of whole windows with both
// schemes (coupling iterations per window as a counter), on cases/conjugate_contact.toml and on
// the thin-film configuration of test_coupling_stability.cpp.
#include <benchmark/benchmark.h>

#include <boilcht/coupling/coupling_scheme.hpp>
#include <boilcht/coupling/wall_exchanger.hpp>
#include <boilcht/fluid/fluid.hpp>
#include <boilcht/heater/heater.hpp>

#include <fmt/format.h>

#include <memory>

#include "scene.hpp"

namespace {

struct Coupled {
  explicit Coupled(const std::vector<std::string>& overrides)
      : scene(boilcht::load_scene(std::filesystem::path(CASES_DIR) / "conjugate_contact.toml", overrides)),
        heater(*scene.heater),
        fluid(*scene.fluid),
        exchanger(heater, fluid),
        scheme(boilcht::coupling::make_coupling_scheme(scene.coupling, heater, fluid, exchanger)) {}
  boilcht::Scene scene;
  boilcht::heater::HeaterSolver heater;
  boilcht::fluid::FluidSolver fluid;
  boilcht::coupling::WallExchanger exchanger;
  std::unique_ptr<boilcht::coupling::CouplingScheme> scheme;
};

void BM_ExchangerMapping(benchmark::State& state) {
  Coupled c({fmt::format("heater.cells_x={}", state.range(0))});
  const std::vector<double> wall = c.heater.top_face_temperature();
  for (auto _ : state) {
    c.exchanger.send_wall_temperature(wall, c.fluid);
    benchmark::DoNotOptimize(c.exchanger.heat_to_heater(c.fluid));
  }
  state.counters["coupled_particles"] = static_cast<double>(c.exchanger.particles().size());
}
BENCHMARK(BM_ExchangerMapping)->Arg(3)->Arg(10)->Arg(27)->Unit(benchmark::kMicrosecond);

void BM_FluidStep(benchmark::State& state) {
  Coupled c({});
  const double dt = c.fluid.max_dt();
  for (auto _ : state) c.fluid.step(dt);
  state.counters["particles"] = static_cast<double>(c.fluid.particles().size());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(c.fluid.particles().size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FluidStep)->Unit(benchmark::kMicrosecond);

void BM_CoupledWindow(benchmark::State& state) {
  const bool implicit = state.range(0) == 1;
  Coupled c({std::string("coupling.scheme=\"") + (implicit ? "serial-implicit" : "serial-explicit") + "\""});
  double t = 0.0;
  long iterations = 0, windows = 0;
  for (auto _ : state) {
    t += c.fluid.max_dt();
    iterations += c.scheme->advance(t).iterations;
    ++windows;
  }
  state.SetLabel(implicit ? "serial-implicit" : "serial-explicit");
  state.counters["iterations_per_window"] = static_cast<double>(iterations) / static_cast<double>(windows);
}
BENCHMARK(BM_CoupledWindow)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

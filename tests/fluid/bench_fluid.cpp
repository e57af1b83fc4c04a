// Throughput of the whole MPS step (neighbours, operators, assembly, pressure solve) on a
// periodic body-force channel with no-slip walls (the dam break is not stable yet; see the
// fluid report). Counters: particle-steps/s (all particles, walls included), fluid particles,
// pressure iterations per step, time split.
#include <benchmark/benchmark.h>

#include <string>

#include "boilcht/fluid/fluid.hpp"
#include "periodic_channel.hpp"

using namespace boilcht::fluid;

static FluidConfig channel(int nx, int ny, const std::string& solver) {
  FluidConfig c = boilcht::fluid::testing::periodic_channel(1.0e-3, nx, ny);
  c.gravity_x_m_s2 = 0.5;
  c.gravity_y_m_s2 = -9.80665;
  c.pressure_solver = solver;
  return c;
}

static void BM_ChannelStep(benchmark::State& state, std::string solver) {
  const int n = static_cast<int>(state.range(0));  // fluid particles ≈ n × n
  FluidSolver s(channel(n, n, solver));
  for (int k = 0; k < 3; ++k) s.step(s.max_dt());  // warm start history
  long iters = 0, steps = 0;
  double t_nb = 0, t_op = 0, t_as = 0, t_so = 0;
  for (auto _ : state) {
    s.step(s.max_dt());
    const StepStats& st = s.last_step();
    iters += st.pressure_iterations;
    t_nb += st.t_neighbours;
    t_op += st.t_operators;
    t_as += st.t_assembly;
    t_so += st.t_solve;
    ++steps;
  }
  const double np = static_cast<double>(s.particles().size());
  state.counters["particles"] = np;
  state.counters["fluid"] = static_cast<double>(s.fluid_particle_count());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(np * static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["pressure_iter_per_step"] = static_cast<double>(iters) / static_cast<double>(steps);
  const double tot = t_nb + t_op + t_as + t_so;
  state.counters["frac_neighbours"] = t_nb / tot;
  state.counters["frac_operators"] = t_op / tot;
  state.counters["frac_assembly"] = t_as / tot;
  state.counters["frac_solve"] = t_so / tot;
}
BENCHMARK_CAPTURE(BM_ChannelStep, cg_ic, std::string("cg_ic"))->Arg(70)->Arg(140)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ChannelStep, cholmod, std::string("cholmod"))->Arg(70)->Arg(140)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ChannelStep, cg_jacobi, std::string("cg_jacobi"))->Arg(70)->Arg(140)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ChannelStep, bicgstab, std::string("bicgstab"))->Arg(70)->Arg(140)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();

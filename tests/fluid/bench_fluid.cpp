// Throughput of the whole MPS step (neighbours, operators, assembly, pressure solve) on the
// dam break of issue [mps-core]: a column a wide and 2a high collapsing in a tank 4a × 3a with
// bottom and side walls, at about 5k, 20k and 80k fluid particles. Every run starts from the
// same state, a fixed number of steps into the collapse (so the warm start of the iterative
// solvers is that of a running simulation), and times the same number of steps.
// Counters: particle-steps/s (all particles, walls included) per wall-clock and per process CPU
// second, fluid particles, pressure iterations per step, solve time per unknown and step, and the
// split of the step time. amg_cg with the default amg_setup_interval (one AMG hierarchy kept over
// up to 8 solves of the same unknown count) and as "amg_cg_setup_interval:1" (a new hierarchy
// every solve). Also the two-phase step against the single-phase one (static bubble).
#include <benchmark/benchmark.h>

#include <ctime>
#include <map>
#include <memory>
#include <string>

#include "boilcht/fluid/fluid.hpp"
#include "dam_break_front.hpp"
#include "two_phase_blocks.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double column_width_m = 0.05;  // a
constexpr int warm_up_steps = 10;
// amg_cg is timed with the default amg_setup_interval and with a new hierarchy every solve.
const int kDefaultAmgSetupInterval = FluidConfig{}.pressure.amg_setup_interval;

FluidConfig dam_break(int per_a, PressureSolver solver, int threads, int setup_interval) {
  FluidConfig c = boilcht::fluid::testing::dam_break_tank(column_width_m, per_a);
  c.pressure.solver = solver;
  c.threads = threads;
  c.pressure.amg_setup_interval = setup_interval;
  return c;
}

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The warmed-up state of each resolution, computed once (PCG-AMG, 2 threads) for all runs.
using WarmStates = std::map<int, FluidCheckpoint>;

const FluidCheckpoint& warm_state(WarmStates& cache, int per_a) {
  auto it = cache.find(per_a);
  if (it != cache.end()) return it->second;
  FluidSolver s(dam_break(per_a, PressureSolver::amg_cg, 2, 1));
  for (int k = 0; k < warm_up_steps; ++k) s.step(s.max_dt());
  return cache.emplace(per_a, s.checkpoint()).first->second;
}

void dam_break_step(benchmark::State& state, WarmStates& cache, int per_a,
                    PressureSolver solver, int threads, int setup_interval) {
  FluidSolver s(dam_break(per_a, solver, threads, setup_interval));
  s.restore(warm_state(cache, per_a));
  long iters = 0, steps = 0;
  const double cpu0 = process_cpu_s();
  double unknowns = 0, t_nb = 0, t_op = 0, t_as = 0, t_so = 0;
  for (auto _ : state) {
    s.step(s.max_dt());
    const StepStats& st = s.last_step();
    iters += st.pressure_iterations;
    unknowns += static_cast<double>(st.pressure_unknowns);
    t_nb += st.t_neighbours;
    t_op += st.t_operators;
    t_as += st.t_assembly;
    t_so += st.t_solve;
    ++steps;
  }
  const double cpu = process_cpu_s() - cpu0;
  const double np = static_cast<double>(s.particles().size());
  const double ns = static_cast<double>(steps);
  state.counters["particles"] = np;
  state.counters["fluid"] = static_cast<double>(s.fluid_particle_count());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(np * ns, benchmark::Counter::kIsRate);
  // Per CPU second of the process (all threads): with one thread, the cost of the step without
  // the time a shared machine gave to other processes.
  state.counters["particle_steps_per_cpu_s"] = np * ns / cpu;
  state.counters["pressure_iter_per_step"] = static_cast<double>(iters) / ns;
  state.counters["solve_ns_per_unknown"] = 1e9 * t_so / unknowns;
  const double tot = t_nb + t_op + t_as + t_so;
  state.counters["frac_neighbours"] = t_nb / tot;
  state.counters["frac_operators"] = t_op / tot;
  state.counters["frac_assembly"] = t_as / tot;
  state.counters["frac_solve"] = t_so / tot;
}

// Two-phase against single-phase cost (issue [two-phase]): the static-bubble box (R = 0.5 mm,
// Δr = R/10, 2116 particles, closed, gravity off) at liquid/vapour density ratios 10, 1000 and
// 1604, and the same box all liquid; Δt = 1e-5 s for every case (below the capillary limit).
// Motion "lagrangian" (the static-bubble test's) or "ale" without point population (the rising
// bubble scenes'): the latter adds the re-configuration and MAFL convection phases.
void static_bubble_step(benchmark::State& state, double density_ratio, Motion motion) {
  const double radius = 0.5e-3, side = 4.0 * radius;
  FluidConfig c;
  c.domain = {0.0, 0.0, side, side};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.gravity_y_m_s2 = 0.0;
  c.free_surface.detect = false;
  c.threads = 1;
  c.spacing_m = radius / 10.0;
  c.motion = motion;
  if (motion == Motion::ale) c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;
  c.liquid = water::kSaturation1atm.liquid;
  if (density_ratio > 0.0) {
    c.vapour.density_kg_m3 = c.liquid.density_kg_m3 / density_ratio;
    c.blocks = boilcht::fluid::testing::disc_in_box(Phase::vapour, 0.5 * side, 0.5 * side, radius, c.domain, 293.15);
  } else {
    FluidBlock pool;
    pool.region = c.domain;
    c.blocks = {pool};
  }
  FluidSolver s(c);
  for (int k = 0; k < warm_up_steps; ++k) s.step(1.0e-5);
  long iters = 0, steps = 0;
  double t_lagrangian = 0.0, t_reconfiguration = 0.0, t_convection = 0.0;
  for (auto _ : state) {
    s.step(1.0e-5);
    const StepStats& st = s.last_step();
    iters += st.pressure_iterations;
    t_lagrangian += st.t_neighbours + st.t_operators + st.t_assembly + st.t_solve;
    t_reconfiguration += st.t_reconfiguration;
    t_convection += st.t_convection;
    ++steps;
  }
  const double np = static_cast<double>(s.particles().size());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(np * static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["pressure_iter_per_step"] = static_cast<double>(iters) / static_cast<double>(steps);
  // MPS-MAFL phases R and C against the Lagrangian phase (0 in "lagrangian" motion).
  state.counters["reconfiguration_over_lagrangian"] = t_reconfiguration / t_lagrangian;
  state.counters["convection_over_lagrangian"] = t_convection / t_lagrangian;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const auto cache = std::make_shared<WarmStates>();
  // per_a → 2 per_a² fluid particles; fewer timed steps on the larger sets keep the run short,
  // but always a whole number of AMG setup intervals (8), so that every size pays the same share
  // of hierarchy set-ups per step (with 6 steps the 80k runs paid one set-up per 6 steps, the 20k
  // runs one per 8).
  const std::map<int, int> timed_steps = {{50, 40}, {100, 16}, {200, 8}};
  for (const auto& [per_a, steps] : timed_steps) {
    for (const PressureSolver solver : {PressureSolver::amg_cg, PressureSolver::cholmod}) {
      const std::string sv(name_of(solver));
      const bool secondary = solver == PressureSolver::cholmod;
      if (per_a == 200 && secondary) continue;  // too slow
      for (const int interval : {kDefaultAmgSetupInterval, 1}) {
        if (interval != kDefaultAmgSetupInterval && solver != PressureSolver::amg_cg) continue;
        for (const int threads : {1, 2}) {
          if (secondary && threads == 2) continue;  // keeps the run short
          const std::string name = "DamBreakStep/" + sv +
                                   (interval != kDefaultAmgSetupInterval ? "_setup_interval:" + std::to_string(interval) : "") +
                                   "/fluid:" + std::to_string(2 * per_a * per_a) +
                                   "/threads:" + std::to_string(threads);
          benchmark::RegisterBenchmark(name.c_str(),
                                       [cache, per_a, solver, threads, interval](benchmark::State& st) {
                                         dam_break_step(st, *cache, per_a, solver, threads, interval);
                                       })
              ->Iterations(steps)
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime();
        }
      }
    }
  }
  for (const Motion motion : {Motion::lagrangian, Motion::ale})
    for (const double ratio : {0.0, 10.0, 1000.0, 1604.0}) {
      const std::string name = "StaticBubbleStep/" + std::string(name_of(motion)) +
                               (ratio > 0.0 ? "/density_ratio:" + std::to_string(static_cast<int>(ratio))
                                            : std::string("/single_phase"));
      benchmark::RegisterBenchmark(name.c_str(), [ratio, motion](benchmark::State& st) { static_bubble_step(st, ratio, motion); })
          ->Iterations(200)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

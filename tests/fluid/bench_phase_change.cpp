// Benchmark (label bench): the cost of a fluid step with phase change against the same step
// without, at about 20,000 fluid particles on one thread ([phase-change] Performance). A Stefan
// vapour layer (ΔT = 10 K, Δr = 20 µm) 160 columns wide, 25 vapour rows under 100 liquid rows;
// 5 steps to settle, then 60 timed. Prints ms a step, particle-steps per second and the time split
// of the last step (figures in cases/README.md, [fluid.phase_change]).
#include <chrono>
#include <cstdio>

#include "boilcht/fluid/fluid.hpp"
#include "stefan_problem.hpp"

using namespace boilcht::fluid;

int main() {
  const testing::StefanVapourLayer stefan(10.0);
  for (const bool phase_change : {true, false}) {
    FluidConfig c = stefan.config(2.0e-5, 160, 25, 100, 10);
    c.threads = 1;
    c.phase_change.enabled = phase_change;
    FluidSolver f(c);
    const double dt = f.max_dt();
    for (int k = 0; k < 5; ++k) f.step(dt);
    constexpr int steps = 60;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) f.step(dt);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const StepStats& st = f.last_step();
    const double n = static_cast<double>(f.fluid_particle_count());
    std::printf("phase change %-3s: %.0f fluid particles, %.3f ms a step, %.3g particle-steps/s (1 thread); last step: "
                "neighbours %.1f, operators %.1f, assembly %.1f, solve %.1f ms, %d iterations\n",
                phase_change ? "on" : "off", n, 1e3 * s / steps, n * steps / s, 1e3 * st.t_neighbours,
                1e3 * st.t_operators, 1e3 * st.t_assembly, 1e3 * st.t_solve, st.pressure_iterations);
  }
  return 0;
}

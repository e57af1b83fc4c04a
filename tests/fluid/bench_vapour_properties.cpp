// Benchmark (label bench): the cost of vapour properties that follow temperature ([fluid.vapour]
// properties = "iapws") against constant ones, one thread: (1) the 20,000-particle Stefan layer of
// bench_phase_change (ΔT = 100 K so the vapour spans 373–473 K; 4,000 vapour particles, phase
// change on), (2) a film of 20,000 steam particles between walls at T_sat + 300 K and T_sat, every
// particle vapour (the most the table look-ups and the enthalpy update can cost). Each case runs
// constant / iapws three times over (5 steps to settle, 40 timed) so that a loaded machine shows in
// the spread; prints the process CPU time a step (one thread: the step's own cost, less disturbed
// by other work on the machine than the wall clock) and the stable Δt of each (figures in
// cases/README.md, [fluid.vapour] properties).
#include <cstdio>
#include <ctime>

#include "boilcht/fluid/fluid.hpp"
#include "periodic_channel.hpp"
#include "stefan_problem.hpp"

using namespace boilcht::fluid;

namespace {

double ms_a_step(const FluidConfig& c, double& dt_out, std::size_t& count) {
  FluidSolver f(c);
  count = f.fluid_particle_count();
  const double dt = f.max_dt();
  dt_out = dt;
  for (int k = 0; k < 5; ++k) f.step(dt);
  constexpr int steps = 40;
  const std::clock_t t0 = std::clock();
  for (int k = 0; k < steps; ++k) f.step(dt);
  return 1e3 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC / steps;
}

FluidConfig steam_film() {
  FluidConfig c = testing::periodic_channel(1.0e-4, 160, 125);
  c.blocks.front().phase = Phase::vapour;
  c.free_surface.detect = false;
  c.bottom.thermal = c.top.thermal = WallThermal::temperature;
  c.top.temperature_K = water::kSaturation1atm.temperature_K;
  c.bottom.temperature_K = c.top.temperature_K + 300.0;
  // Linear start between the walls: every particle's properties differ.
  c.blocks.clear();
  for (int k = 0; k < 125; ++k) {
    FluidBlock b;
    b.region = {c.domain.x_min, k * 1.0e-4, c.domain.x_max, (k + 1) * 1.0e-4};
    b.phase = Phase::vapour;
    b.temperature_K = c.bottom.temperature_K - 300.0 * (k + 0.5) / 125.0;
    c.blocks.push_back(b);
  }
  return c;
}

}  // namespace

int main() {
  const testing::StefanVapourLayer stefan(100.0);
  FluidConfig layer = stefan.config(2.0e-5, 160, 25, 100, 10);
  FluidConfig film = steam_film();
  for (FluidConfig* c : {&layer, &film}) {
    c->threads = 1;
    const char* name = c == &layer ? "Stefan layer, dT = 100 K" : "steam film 373-673 K";
    for (int round = 0; round < 3; ++round)
      for (const VapourProperties model : {VapourProperties::constant, VapourProperties::iapws}) {
        c->vapour_properties = model;
        double dt = 0.0;
        std::size_t count = 0;
        const double ms = ms_a_step(*c, dt, count);
        std::printf("%s, %-8s: %.3f ms CPU a step, %zu fluid particles (dt %.3g s)\n", name,
                    model == VapourProperties::iapws ? "iapws" : "constant", ms, count, dt);
      }
  }
  return 0;
}

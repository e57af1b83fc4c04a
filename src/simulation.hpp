// The one time loop: advances every module the scene switches on to each output time and writes
// the outputs (interface.md). A heater-only scene builds no fluid at all.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "resource_estimate.hpp"
#include "scene.hpp"
#include "stop_signal.hpp"

namespace boilcht {

struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  bool quiet = false;
  bool overwrite = false;   // --overwrite: clear an earlier run in out_dir first
  std::string command_line;
  double max_steps = default_max_steps;  // --max-steps: refused (exit 2) or stopped (exit 3) beyond it
  bool restart = false;    // --restart: continue from out_dir/checkpoint.bin
  const StopSignal* stop = nullptr;  // SIGINT / SIGTERM received: stop after the current step (none: never)
  // When boilcht started: the wall time in run.log and the summary line counts the set-up too.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

// Throws InputError (before any computation) or RunFailure (exit 3; outputs so far stay valid).
// Returns 0, or the signal (SIGINT, SIGTERM) that stopped the run after its current step.
int run_simulation(const Scene& scene, const RunOptions& options);

// What the built modules know before the first step (for `check`'s cost estimate).
struct ModuleFacts {
  std::size_t fluid_particles = 0;  // kind fluid
  std::size_t all_particles = 0;    // with the wall and dummy layers
  double fluid_first_dt_s = 0.0;    // the fluid's stable step at t = 0 (every limit but the flow's CFL)
};

// Builds every module the scene switches on, as `run` does before it computes, and nothing else:
// `check` refuses what `run` would. Throws InputError.
ModuleFacts check_modules(const Scene& scene);

}  // namespace boilcht

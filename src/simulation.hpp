// The one time loop: advances every module the scene switches on to each output time and writes
// the outputs (interface.md). A heater-only scene builds no fluid at all.
#pragma once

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
  std::string command_line;
  double max_steps = default_max_steps;  // --max-steps: refused (exit 2) or stopped (exit 3) beyond it
  bool restart = false;    // --restart: continue from out_dir/checkpoint.bin
  const StopSignal* stop = nullptr;  // SIGINT / SIGTERM received: stop after the current step (none: never)

};

// Throws InputError (before any computation) or RunFailure (exit 3; outputs so far stay valid).
// Returns 0, or the signal (SIGINT, SIGTERM) that stopped the run after its current step.
int run_simulation(const Scene& scene, const RunOptions& options);

}  // namespace boilcht

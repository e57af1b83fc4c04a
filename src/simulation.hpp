// The one time loop: advances every module the scene switches on to each output time and writes
// the outputs (interface.md). A heater-only scene builds no fluid at all.
#pragma once

#include <filesystem>
#include <string>

#include "scene.hpp"

namespace boilcht {

struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  bool quiet = false;
  bool overwrite = false;   // --overwrite: clear an earlier run in out_dir first
  std::string command_line;
};

// Throws InputError (before any computation) or RunFailure (exit 3; outputs so far stay valid).
void run_simulation(const Scene& scene, const RunOptions& options);

// Builds every module the scene switches on, as `run` does before it computes, and nothing else:
// `check` refuses what `run` would. Throws InputError.
void check_modules(const Scene& scene);

}  // namespace boilcht

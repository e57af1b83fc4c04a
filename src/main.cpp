// boilcht command line (interface.md): run | check | plot | --version; exit 0/1/2/3.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <malloc.h>
#include <iostream>

#include "cost_estimate.hpp"
#include "errors.hpp"
#include "plot/plot_run.hpp"
#include "resource_estimate.hpp"
#include "scene.hpp"
#include "simulation.hpp"
#include "stop_signal.hpp"

namespace {

std::string joined_command_line(int argc, char** argv) {
  std::string s;
  for (int k = 0; k < argc; ++k) s += (k ? " " : "") + std::string(argv[k]);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace boilcht;
  const auto started = std::chrono::steady_clock::now();
  // Output frames are small: VTK's threaded (TBB) back end only spins idle workers on them
  // (measured: most of a heater run's system time went to their sched_yield). A user's own
  // choice of back end is kept.
  ::setenv("VTK_SMP_BACKEND_IN_USE", "Sequential", 0);
  // Each frame allocates and frees a few large zeroed buffers (VTK writer, zlib); by default
  // glibc returns them to the kernel every time and re-faults them in (measured: ~half of a
  // heater run's wall time). Keep up to 64 MiB of freed memory instead.
  ::mallopt(M_TRIM_THRESHOLD, 64 << 20);
  ::mallopt(M_TOP_PAD, 16 << 20);
  CLI::App app{"boilcht: boiling on a heated solid (CVODE heater + MPS-MAFL fluid)", "boilcht"};
  app.set_version_flag("--version", std::string("boilcht ") + BOILCHT_VERSION);
  app.require_subcommand(1);

  std::string scene_file;
  std::vector<std::string> overrides;
  std::string out_dir;
  std::string restart_dir;
  int threads = 1;
  bool quiet = false;
  bool overwrite = false;
  double max_memory_GB = machine_memory_bytes() / 1e9;
  double max_steps = default_max_steps;
  const std::string steps_help = "refuse a run that would take more time steps than this (fluid steps, or "
                                 "end_time_s / heater.solver.max_step_s)";
  const std::string memory_help =
      fmt::format("refuse a scene whose estimated peak memory exceeds this (default: this machine's {:.3g} GB)",
                  max_memory_GB);

  CLI::App* run = app.add_subcommand("run", "simulate a scene and write its outputs");
  run->add_option("scene", scene_file, "scene file (TOML)")->required();
  run->add_option("--out", out_dir, "output folder (default: out/<scene file stem>)");
  run->add_option("--restart", restart_dir,
                  "continue the run in this output folder from its last checkpoint, appending to its outputs");
  run->add_option("--set", overrides, "override one scene key: KEY=VALUE (TOML syntax)");
  run->add_option("--threads", threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  run->add_flag("--quiet", quiet, "no progress on the terminal and no summary line");
  run->add_flag("--overwrite", overwrite, "clear an earlier run in the output folder first");
    run->add_option("--max-memory-GB", max_memory_GB, memory_help)->check(CLI::PositiveNumber);
  run->add_option("--max-steps", max_steps, steps_help)->capture_default_str()->check(CLI::PositiveNumber);

  CLI::App* check = app.add_subcommand("check", "validate a scene, print it resolved and its cost; run nothing");
  check->add_option("scene", scene_file, "scene file (TOML)")->required();
  check->add_option("--set", overrides, "override one scene key: KEY=VALUE (TOML syntax)");
  check->add_option("--max-memory-GB", max_memory_GB, memory_help)->check(CLI::PositiveNumber);
  check->add_option("--max-steps", max_steps, steps_help)->capture_default_str()->check(CLI::PositiveNumber);

  std::string plot_dir;
  CLI::App* plot = app.add_subcommand("plot", "PNG plots of a run's time series into OUT_DIR/plots/ (matplotlib)");
  plot->add_option("out_dir", plot_dir, "output folder of a run")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_input;
  }

  // `run`: from here on SIGINT / SIGTERM ask for a clean stop (exit 130 / 143).
  std::optional<StopSignal> stop;
  if (run->parsed()) stop.emplace();
  try {
    if (plot->parsed()) return plot_run(plot_dir);
    const Scene scene = load_scene(scene_file, overrides);
    const ResourceEstimate resources = estimate_resources(scene);
    refuse_beyond_limits(scene, resources, max_memory_GB * 1e9, max_steps);
    if (check->parsed()) {
      const ModuleFacts facts = check_modules(scene);
      std::cout << "# boilcht " << BOILCHT_VERSION << ": " << scene_file << " resolved\n"
                << scene.resolved << "\n\n"
                << cost_estimate(scene, facts)
                << fmt::format("#   particles: at most about {:.0f} ({:.0f} fluid, {:.0f} wall and dummy)\n"
                               "#   peak memory: about {:.3g} GB (limit {:.3g} GB, --max-memory-GB)\n",
                               resources.fluid_particles + resources.solid_particles, resources.fluid_particles,
                               resources.solid_particles, resources.peak_memory_bytes / 1e9, max_memory_GB);
      return exit_ok;
    }
    RunOptions options;
    if (!restart_dir.empty() && !out_dir.empty() &&
        std::filesystem::weakly_canonical(restart_dir) != std::filesystem::weakly_canonical(out_dir)) {
      throw InputError(fmt::format("--restart {} --out {}: a restart writes into the folder it continues", restart_dir,
                                   out_dir));
    }
    if (!restart_dir.empty()) out_dir = restart_dir;
    options.out_dir = out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(scene_file).stem()
                                      : std::filesystem::path(out_dir);
    options.restart = !restart_dir.empty();
    options.threads = threads;
    options.quiet = quiet;
    options.overwrite = overwrite;
    options.max_steps = max_steps;
    options.command_line = joined_command_line(argc, argv);
    options.stop = &*stop;
    options.started = started;
    omp_set_num_threads(threads);
    if (const int early = stop->received()) return 128 + early;  // stopped before the run began
    const int signal = run_simulation(scene, options);
    return signal ? 128 + signal : exit_ok;
  } catch (const InputError& e) {
    fmt::print(stderr, "boilcht: error: {}\n", e.what());
    return exit_input;
  } catch (const RunFailure& e) {
    fmt::print(stderr, "boilcht: run failed: {}\n", e.what());
    return exit_failure;
  } catch (const std::exception& e) {
    fmt::print(stderr, "boilcht: {}\n", e.what());
    return exit_other;
  }
}

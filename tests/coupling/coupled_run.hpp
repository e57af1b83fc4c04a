// Test support: run a scene in-process (as `boilcht run --quiet` would) and read its timeseries.
#pragma once

#include <fmt/format.h>

#include <unistd.h>

#include "scene.hpp"
#include "simulation.hpp"
#include "timeseries_reader.hpp"

namespace boilcht::testing {

inline TimeseriesTable run_scene(const std::string& scene_name, const std::vector<std::string>& overrides,
                                 const std::string& tag) {
  const Scene scene = load_scene(std::filesystem::path(CASES_DIR) / scene_name, overrides);
  RunOptions options;
  options.out_dir = std::filesystem::temp_directory_path() / fmt::format("boilcht_{}_{}", tag, ::getpid());
  std::filesystem::remove_all(options.out_dir);
  options.quiet = true;
  run_simulation(scene, options);
  return read_timeseries(options.out_dir / "timeseries.csv");
}

}  // namespace boilcht::testing

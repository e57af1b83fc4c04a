// A scene file turned into typed, validated configurations for each module (interface.md).
#pragma once

#include <boilcht/heater/heater.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace boilcht {

struct RunConfig {
  double end_time_s = 0.0;
  double output_interval_s = 0.0;
};

struct PhysicsConfig {
  bool heater = true;
  std::string fluid = "none";
};

struct Scene {
  std::filesystem::path file;
  RunConfig run;
  PhysicsConfig physics;
  std::optional<heater::HeaterConfig> heater;
  toml::table resolved;   // every key as run, defaults included
};

// Loads, validates and resolves a scene. Throws InputError (file, line, key, reason).
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides);

// Reads a power table CSV (columns time_s,power_density_W_m3). Throws InputError.
void read_power_table(const std::filesystem::path& file, std::vector<double>& time_s,
                      std::vector<double>& power_density_W_m3);

}  // namespace boilcht

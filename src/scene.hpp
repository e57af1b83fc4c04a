// A scene file turned into typed, validated configurations for each module (interface.md).
#pragma once

#include <boilcht/coupling/boiling_curve.hpp>
#include <boilcht/coupling/coupling_scheme.hpp>
#include <boilcht/coupling/nucleation_sites.hpp>
#include <boilcht/fluid/fluid.hpp>
#include <boilcht/heater/heater.hpp>

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace boilcht {

struct RunConfig {
  double end_time_s = 0.0;
  double output_interval_s = 0.0;
  double checkpoint_interval_s = 0.0;  // 0: none (a stop by signal still writes one)
};

// What stands on the heater's wetted face: nothing (its own face conditions), the MPS-MAFL
// particle fluid, or the boiling-curve wall model.
enum class FluidModel { none, mps, boiling_curve };

struct PhysicsConfig {
  bool heater = true;
  std::string fluid = "none";     // as written (run.log)
  FluidModel model = FluidModel::none;
};

using coupling::CouplingConfig;

struct Scene {
  std::filesystem::path file;
  RunConfig run;
  PhysicsConfig physics;
  std::optional<heater::HeaterConfig> heater;
  std::optional<fluid::FluidConfig> fluid;
  CouplingConfig coupling;          // used when both a heater and a fluid are present
  std::optional<coupling::BoilingCurveConfig> boiling_curve;  // physics.fluid = "boiling_curve"
  std::optional<coupling::NucleationConfig> nucleation;       // [fluid.nucleation] enabled
  // heater.melting_temperature_K: the run stops (exit 3) when any heater cell reaches it.
  double heater_melting_K = std::numeric_limits<double>::infinity();
  // [[heater.layers]] melting_temperature_K, per layer (NaN: not given): a warning, not a stop,
  // when the layer passes it (heater.melting_temperature_K stops the run).
  std::vector<double> layer_melting_K;
  // fluid.time_step.min_ratio: the run stops (exit 3) when the fluid's stable step falls below
  // this fraction of its first step (a collapsing step would otherwise never reach the end).
  double fluid_dt_floor_ratio = 1e-6;
  toml::table resolved;   // every key as run, defaults included
};

// Loads, validates and resolves a scene. Throws InputError (file, line, key, reason).
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides);

class SceneTable;
// [fluid] and [coupling] (scene_fluid.cpp). heater_width_m: the heater's, when there is one (the
// coupled fluid's default width). bottom_coupled: the fluid's bottom wall is the heater's wetted face.
fluid::FluidConfig read_fluid(const SceneTable& t, std::optional<double> heater_width_m, bool& bottom_coupled);
CouplingConfig read_coupling(const SceneTable& t);
// [fluid.nucleation] (scene_nucleation.cpp): nullopt unless enabled.
std::optional<coupling::NucleationConfig> read_nucleation(const SceneTable& t, const fluid::FluidConfig& f);
// [boiling_curve] (scene_boiling_curve.cpp), for the heater it stands on.
coupling::BoilingCurveConfig read_boiling_curve(const SceneTable& t, const heater::HeaterConfig& heater);

// Reads a power table CSV (columns time_s,power_density_W_m3). Throws InputError.
void read_power_table(const std::filesystem::path& file, std::vector<double>& time_s,
                      std::vector<double>& power_density_W_m3);
// Reads a radial profile CSV (radius_m,temperature_K[,radial_velocity_m_s]). Throws InputError.
void read_radial_profile(const std::filesystem::path& file, fluid::FluidBlock::RadialProfile& profile);

}  // namespace boilcht

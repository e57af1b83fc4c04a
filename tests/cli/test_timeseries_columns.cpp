// timeseries.csv carries the contract's always-present columns (interface.md) in every scene and
// the columns of optional physics only where the scene has that physics; in a fluid-only scene the
// heater's wall columns describe the fluid's own bottom wall (cases/README.md, "Heater columns in
// a fluid-only scene"), checked against the exact conduction into a semi-infinite liquid.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"

namespace {

using boilcht::testing::read_timeseries;
using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;

const std::vector<std::string> always_present = {
    "time_s",          "power_density_W_m3", "heater_T_max_K",      "heater_T_mean_K",
    "wall_T_mean_K",   "wall_T_max_K",       "wall_heat_flux_W_m2", "energy_generated_J_m",
    "energy_stored_J_m", "energy_out_J_m",   "energy_balance_rel"};

// The header a scene's physics calls for, in the documented order (cases/README.md, "Outputs
// added by the fluid and the coupling" and "Outputs of the boiling curve").
std::vector<std::string> expected_columns(const toml::table& scene) {
  const bool heater = scene["physics"]["heater"].value_or(true);
  const std::string fluid = scene["physics"]["fluid"].value_or(std::string("none"));
  bool vapour = false;
  if (const auto* blocks = scene["fluid"]["blocks"].as_array()) {
    for (const auto& b : *blocks)
      vapour = vapour || (*b.as_table())["phase"].value_or(std::string("liquid")) == "vapour";
  }
  // Nucleation sites seed vapour: the vapour's columns from the first row, the sites' at the end.
  const bool nucleation = scene["fluid"]["nucleation"]["enabled"].value_or(false);
  vapour = vapour || nucleation;
  std::vector<std::string> c = always_present;
  const auto add = [&c](std::initializer_list<const char*> names) { c.insert(c.end(), names.begin(), names.end()); };
  if (heater) add({"heater_cvode_steps"});
  if (fluid == "mps") {
    add({"fluid_particles", "dt_s", "pressure_iterations", "fluid_kinetic_energy_J_m", "fluid_energy_J_m",
         "fluid_energy_balance_rel", "particles_inserted", "particles_merged", "max_courant"});
  }
  if (vapour) {
    add({"vapour_area_m2", "vapour_centroid_x_m", "vapour_centroid_y_m", "vapour_mean_u_m_s",
         "vapour_rise_velocity_m_s"});
  }
  if (vapour && scene["fluid"]["phase_change"]["enabled"].value_or(false))
    add({"evaporation_rate_kg_ms", "vapour_mass_kg_m", "liquid_mass_kg_m", "latent_heat_J_m"});
  // A fluid alone on a bottom wall held at a temperature: its flux over the output interval; over
  // saturation, with phase change, gravity along −y and surface tension, film boiling's columns.
  const bool held_bottom = !heater && fluid == "mps" && scene["fluid"]["bottom"]["bc"].value_or(std::string()) == "temperature";
  if (held_bottom) add({"fluid_wall_heat_flux_W_m2"});
  const double t_sat = scene["fluid"]["phase_change"]["saturation_temperature_K"].value_or(373.12429603877786);
  if (held_bottom && vapour && scene["fluid"]["phase_change"]["enabled"].value_or(false) &&
      scene["fluid"]["bottom"]["temperature_K"].value_or(0.0) > t_sat &&
      scene["fluid"]["gravity_y_m_s2"].value_or(-9.80665) < 0.0 && scene["fluid"]["gravity_x_m_s2"].value_or(0.0) == 0.0 &&
      scene["fluid"]["surface_tension_N_m"].value_or(0.0589) > 0.0)
    add({"nusselt_number", "film_vapour_area_m2"});
  if (heater && fluid == "mps") {
    add({"fluid_wall_heat_flux_W_m2", "interface_energy_mismatch_J_m", "coupling_iterations",
         "system_energy_balance_rel", "wall_superheat_K", "thermal_layer_thickness_m", "onset_superheat_hsu_K",
         "onset_superheat_davis_anderson_K"});
  }
  if (fluid == "boiling_curve") add({"wall_superheat_K", "wall_htc_W_m2K", "onset_superheat_K", "boiling_mode"});
  if (nucleation) {
    if (!heater) add({"wall_superheat_K"});  // a coupled scene has it among the coupling's
    add({"wall_superheat_max_K", "wall_void_fraction", "bubble_count", "bubbles_on_wall", "bubble_radius_max_m",
         "bubble_radius_mean_m", "nucleation_events", "bubble_departures", "bubble_collapses", "last_departure_time_s",
         "last_collapse_time_s", "nucleation_mass_kg_m", "nucleation_energy_J_m", "fluid_mass_balance_rel",
         "boiling_mode"});
  }
  return c;
}

class ColumnsOf : public ::testing::TestWithParam<std::string> {};

// One step of every shipped scene (1 µs, one row after t = 0): the header is the scene's.
TEST_P(ColumnsOf, OnlyThePhysicsTheSceneHas) {
  const std::string file = fmt::format("{}/{}.toml", CASES_DIR, GetParam());
  const auto out = scratch_dir("columns_" + GetParam()) / "out";
  const auto r = run_boilcht(fmt::format("run '{}' --quiet --out '{}' --set run.end_time_s=1e-6 "
                                         "--set run.output_interval_s=1e-6",
                                         file, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto csv = read_timeseries(out / "timeseries.csv");
  EXPECT_EQ(csv.names, expected_columns(toml::parse_file(file)));
  ASSERT_EQ(csv.rows.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Cases, ColumnsOf, ::testing::ValuesIn(boilcht::testing::shipped_scenes()),
                         [](const auto& p) { return p.param; });

// Water at 300 K on a bottom wall held at 310 K, gravity off, periodic in x: conduction into a
// semi-infinite liquid (penetration 4 sqrt(alpha t) = 68 um = 14 spacings at 2 ms, in a 400 um
// column). Exact: q = k dT / sqrt(pi alpha t), heat Q = 2 k dT sqrt(t / (pi alpha)) per area.
constexpr const char* hot_bottom_scene = R"([run]
end_time_s = 2.0e-3
output_interval_s = 5.0e-4

[physics]
heater = false
fluid = "mps"

[fluid]
spacing_m = 5.0e-6
periodic_x = true
gravity_y_m_s2 = 0.0

[fluid.domain]
x_min_m = 0.0
x_max_m = 5.0e-5
y_min_m = 0.0
y_max_m = 4.0e-4

[fluid.bottom]
bc = "temperature"
temperature_K = 310.0

[fluid.top]
bc = "none"

[[fluid.blocks]]
temperature_K = 300.0

[fluid.liquid]
density_kg_m3 = 996.516958272649
viscosity_Pa_s = 8.509056005156765e-4
conductivity_W_mK = 0.6097396362519268
specific_heat_J_kgK = 4181.038206710754
)";

TEST(HeaterColumnsOfAFluidAlone, DescribeItsHeatedBottomWall) {
  const auto dir = scratch_dir("hot_bottom");
  boilcht::testing::write_text(dir / "hot_bottom.toml", hot_bottom_scene);
  const auto r = run_boilcht(fmt::format("run '{}/hot_bottom.toml' --quiet --out '{}/out'", dir.string(), dir.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto csv = read_timeseries(dir / "out" / "timeseries.csv");
  const double k = 0.6097396362519268, alpha = k / (996.516958272649 * 4181.038206710754), dT = 10.0, width = 5e-5;
  const auto time = csv.column("time_s"), out = csv.column("energy_out_J_m"), flux = csv.column("wall_heat_flux_W_m2");
  const auto gained = csv.column("fluid_energy_J_m");
  const auto interval_flux = csv.column("fluid_wall_heat_flux_W_m2");
  ASSERT_EQ(time.size(), 5u);
  double previous_error = 1.0, previous_interval_error = 1.0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    EXPECT_EQ(csv.column("wall_T_mean_K")[i], 310.0);
    EXPECT_EQ(csv.column("wall_T_max_K")[i], 310.0);
    EXPECT_TRUE(std::isnan(csv.column("heater_T_max_K")[i]));
    EXPECT_TRUE(std::isnan(csv.column("heater_T_mean_K")[i]));
    EXPECT_EQ(csv.column("power_density_W_m3")[i], 0.0);
    EXPECT_EQ(csv.column("energy_generated_J_m")[i], 0.0);
    EXPECT_EQ(csv.column("energy_stored_J_m")[i], -out[i]);
    EXPECT_EQ(csv.column("energy_balance_rel")[i], 0.0);
    // The bottom is the only heated wall: the fluid gained what it gave.
    EXPECT_NEAR(out[i], gained[i], 1e-9 * std::abs(gained[i])) << "t = " << time[i];
    if (i == 0) {
      EXPECT_EQ(out[i], 0.0);
      EXPECT_EQ(flux[i], 0.0);
      continue;
    }
    const double exact_heat = 2.0 * k * dT * std::sqrt(time[i] / (std::numbers::pi * alpha)) * width;
    const double exact_flux = k * dT / std::sqrt(std::numbers::pi * alpha * time[i]);
    // Measured: heat -3.1, -1.5, -1.0, -0.76 %, flux +3.7, +1.8, +1.2, +0.88 % at 0.5 ... 2 ms:
    // the error falls as the layer spans more spacings.
    const double error = std::abs(out[i] / exact_heat - 1.0);
    EXPECT_LT(error, time[i] >= 1e-3 ? 0.02 : 0.04) << "t = " << time[i];
    EXPECT_LT(error, previous_error) << "t = " << time[i];
    previous_error = error;
    EXPECT_NEAR(flux[i] / exact_flux, 1.0, time[i] >= 1e-3 ? 0.02 : 0.04) << "t = " << time[i];
    // fluid_wall_heat_flux_W_m2: the same wall's mean over the output interval, against the exact
    // heat that entered in it, 2 k ΔT (√t_i − √t_{i−1})/√(πα) per area. Measured −3.1 / +2.2 / +1.3 /
    // +0.89 % over the intervals ending at 0.5 … 2 ms, falling as the layer spans more spacings.
    const double exact_mean = 2.0 * k * dT * (std::sqrt(time[i]) - std::sqrt(time[i - 1])) /
                              (std::sqrt(std::numbers::pi * alpha) * (time[i] - time[i - 1]));
    const double interval_error = std::abs(interval_flux[i] / exact_mean - 1.0);
    EXPECT_LT(interval_error, time[i - 1] >= 1e-3 ? 0.02 : 0.04) << "t = " << time[i];
    EXPECT_LT(interval_error, previous_interval_error) << "t = " << time[i];
    previous_interval_error = interval_error;
    std::printf("[interval flux] t = %.4g s: %.6g W/m2, exact %.6g (%+.3f %%)\n", time[i], interval_flux[i], exact_mean,
                100.0 * (interval_flux[i] / exact_mean - 1.0));
  }
}

// An adiabatic bottom wall passes no heat; its particles take no part in conduction, so it has
// no temperature of its own.
TEST(HeaterColumnsOfAFluidAlone, AdiabaticBottomWallPassesNoHeat) {
  const auto out = scratch_dir("adiabatic_bottom") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/dam_break.toml' --quiet --out '{}' --set run.end_time_s=0.01",
                                         CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto csv = read_timeseries(out / "timeseries.csv");
  ASSERT_GE(csv.rows.size(), 2u);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.column("wall_heat_flux_W_m2")[i], 0.0);
    EXPECT_TRUE(std::isnan(csv.column("wall_T_mean_K")[i]));
    EXPECT_TRUE(std::isnan(csv.column("wall_T_max_K")[i]));
    for (const char* energy : {"energy_generated_J_m", "energy_stored_J_m", "energy_out_J_m", "energy_balance_rel"})
      EXPECT_EQ(csv.column(energy)[i], 0.0) << energy;
  }
}

}  // namespace

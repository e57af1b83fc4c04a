// A film-boiling scene's outputs (cases/README.md, "Film boiling"), from a few steps of
// cases/film_boiling_300K.toml: the wall flux over each output interval, positive into the fluid,
// with the cumulative wall heat it comes from; Nu = q l₀/(k_v ΔT); summary.json's correlations at
// ΔT = 300 K (verification.md §1: Berenson 57.57 kW/m², Klimenko 49.0 kW/m²; the scene's g =
// 9.80665 m/s² moves Berenson by −8e-5 from the document's g = 9.81) and no release cycle yet.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"

namespace {

std::string json_entry(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex entry("\"" + key + "\": ([^,\n]+)");
  if (!std::regex_search(json, m, entry)) ADD_FAILURE() << "summary.json lacks " << key << ":\n" << json;
  return m.empty() ? std::string() : std::string(m[1]);
}
double json_number(const std::string& json, const std::string& key) {
  const std::string v = json_entry(json, key);
  return v.empty() || v == "null" ? std::nan("") : std::stod(v);
}

TEST(FilmBoilingOutputs, FluxNusseltAndTheCorrelations) {
  const auto out = boilcht::testing::scratch_dir("film_boiling_outputs") / "out";
  const auto r = boilcht::testing::run_boilcht(
      fmt::format("run '{}/film_boiling_300K.toml' --quiet --out '{}' --set run.end_time_s=2e-4 "
                  "--set run.output_interval_s=5e-5",
                  CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto csv = boilcht::testing::read_timeseries(out / "timeseries.csv");
  std::ifstream in(out / "summary.json");
  std::stringstream s;
  s << in.rdbuf();
  const std::string json = s.str();

  const double width = 15.7e-3, superheat = 300.0;
  const double berenson = json_number(json, "berenson_heat_flux_W_m2");
  EXPECT_NEAR(berenson / 1e3, 57.57, 0.005) << json;
  EXPECT_NEAR(json_number(json, "klimenko_heat_flux_W_m2") / 1e3, 49.0, 0.05) << json;
  EXPECT_NEAR(json_number(json, "wall_superheat_K"), superheat, 1e-6);
  EXPECT_NEAR(json_number(json, "film_temperature_K"), 373.124296 + 150.0, 1e-5);
  // verification.md §0's 2.504 mm at g = 9.81, as l₀ ∝ g^{-1/2} at the scene's g.
  EXPECT_NEAR(json_number(json, "berenson_length_m"), 2.504e-3 * std::sqrt(9.81 / 9.80665), 0.0005e-3);
  // Nu of Berenson's flux on l₀ (film_boiling_correlations_water_1atm.csv: 12.534).
  const double nu_per_flux = json_number(json, "nusselt_number_berenson") / berenson;
  EXPECT_NEAR(nu_per_flux * berenson, 12.534, 2e-3);

  const auto time = csv.column("time_s"), flux = csv.column("fluid_wall_heat_flux_W_m2");
  const auto heat = csv.column("energy_out_J_m"), nu = csv.column("nusselt_number");
  const auto film = csv.column("film_vapour_area_m2"), vapour = csv.column("vapour_area_m2");
  ASSERT_EQ(time.size(), 5u);
  EXPECT_EQ(flux[0], 0.0);
  for (std::size_t k = 1; k < time.size(); ++k) {
    // The wall is 150 K above the film: heat flows into the fluid.
    EXPECT_GT(flux[k], 0.0) << k;
    EXPECT_NEAR(flux[k], (heat[k] - heat[k - 1]) / (width * (time[k] - time[k - 1])), 1e-9 * flux[k]) << k;
    EXPECT_NEAR(nu[k], nu_per_flux * flux[k], 1e-9 * nu[k]) << k;
    // All the vapour is still the film on the wall.
    EXPECT_NEAR(film[k], vapour[k], 1e-12 * vapour[k]) << k;
  }
  // No bubble has left: no release, no cycle, no cycle mean; the whole run's mean is given.
  EXPECT_EQ(json_entry(json, "film_release_times_s"), "[]");
  EXPECT_EQ(json_number(json, "film_release_count"), 0.0);
  EXPECT_EQ(json_entry(json, "fluid_wall_heat_flux_cycle_mean_W_m2"), "null");
  EXPECT_EQ(json_entry(json, "heat_flux_to_berenson"), "null");
  EXPECT_NEAR(json_number(json, "fluid_wall_heat_flux_run_mean_W_m2"), heat.back() / (width * time.back()),
              1e-9 * heat.back() / (width * time.back()));
}

}  // namespace

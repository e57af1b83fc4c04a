// physics.fluid = "boiling_curve" from the command line: bad [boiling_curve] input exits 2 naming
// the key before anything runs; a run to burnout exits 3 naming the melting time, and what it
// wrote before stays valid (every timeseries row complete, the summary with the times reached).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"

namespace {

using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;

const std::string scene = std::string(CASES_DIR) + "/power_excursion_boiling_curve.toml";

using boilcht::testing::BadSet;

class BadBoilingCurve : public ::testing::TestWithParam<BadSet> {};

TEST_P(BadBoilingCurve, ExitsTwoNamingTheKey) { boilcht::testing::expect_rejected(scene, GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Scenes, BadBoilingCurve,
    ::testing::Values(
        BadSet{"liquid_above_saturation", "boiling_curve.liquid_temperature_K=380", {"boiling_curve.liquid_temperature_K"}},
        BadSet{"liquid_frozen", "boiling_curve.liquid_temperature_K=260", {"boiling_curve.liquid_temperature_K"}},
        BadSet{"unknown_onset", "boiling_curve.onset=\"hsu\"", {"boiling_curve.onset", "davis_anderson"}},
        BadSet{"unknown_chf", "boiling_curve.critical_heat_flux=\"kutateladze\"",
               {"boiling_curve.critical_heat_flux", "lienhard_dhir"}},
        BadSet{"unknown_subcooling", "boiling_curve.subcooling_factor=\"zuber\"", {"boiling_curve.subcooling_factor"}},
        BadSet{"negative_surface_constant", "boiling_curve.rohsenow_surface_constant=-0.01",
               {"boiling_curve.rohsenow_surface_constant"}},
        BadSet{"misspelt_key", "boiling_curve.onset_criterion=\"davis_anderson\"", {"boiling_curve.onset_criterion"}},
        BadSet{"wrong_type", "boiling_curve.liquid_temperature_K=\"warm\"", {"boiling_curve.liquid_temperature_K"}},
        BadSet{"spgmr", "heater.solver.linear_solver=\"spgmr\"", {"heater.solver.linear_solver", "klu"}},
        BadSet{"wetted_face_not_coupled", "heater.top.bc=\"adiabatic\"", {"heater.top.bc", "coupled"}},
        BadSet{"melting_below_start", "heater.melting_temperature_K=250", {"heater.melting_temperature_K"}},
        BadSet{"no_heater", "physics.heater=false", {"physics.heater"}}),
    [](const ::testing::TestParamInfo<BadSet>& p) { return p.param.name; });

TEST(BoilingCurveRun, BurnoutExitsThreeNamingTheTimeAndKeepsTheOutputsValid) {
  const auto out = scratch_dir("curve_burnout") / "out";
  const auto r = run_boilcht(fmt::format("run '{}' --quiet --out '{}' --set run.end_time_s=0.04", scene, out.string()));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("melting temperature 2041.3 K"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at t = 0.0327"), std::string::npos) << r.output;
  const auto ts = boilcht::testing::read_timeseries(out / "timeseries.csv");
  ASSERT_GE(ts.rows.size(), 60u);  // every 0.5 ms up to the burnout at 32.7 ms
  for (const auto& row : ts.cells) EXPECT_EQ(row.size(), ts.names.size());
  EXPECT_EQ(ts.text_column("boiling_mode").back(), "film");
  std::ifstream in(out / "summary.json");
  std::stringstream summary;
  summary << in.rdbuf();
  EXPECT_NE(summary.str().find("\"film_boiling_time_s\": 0.0236"), std::string::npos) << summary.str();
}

}  // namespace

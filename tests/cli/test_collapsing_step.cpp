// A fluid step that collapses stops the run (exit 3) at fluid.time_step.min_ratio of the first
// step, saying what limits it, instead of creeping on forever. The dam break's step falls as the
// front accelerates (CFL), so a floor of half its first step is reached within a few frames.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"

namespace {

using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;

TEST(CollapsingStep, StopsWithExitThreeNamingTheLimit) {
  const auto out = scratch_dir("collapsing_step") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/dam_break.toml' --quiet --out '{}' --set fluid.time_step.min_ratio=0.5",
                                         CASES_DIR, out.string()));
  EXPECT_EQ(r.status, 3) << r.output;
  for (const char* fragment : {"time step collapsed", "fluid.time_step.min_ratio = 0.5", "t = ", "CFL", "m/s"})
    EXPECT_NE(r.output.find(fragment), std::string::npos) << fragment << ":\n" << r.output;
  // The frames written before the stop stay complete, and the run ended before its end time.
  const auto csv = boilcht::testing::read_timeseries(out / "timeseries.csv");
  ASSERT_GE(csv.rows.size(), 1u);
  EXPECT_LT(csv.column("time_s").back(), 0.1617);
  std::ifstream log(out / "run.log");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("FAILED: fluid: the time step collapsed"), std::string::npos) << text.str();
}

// The default floor (1e-6 of the first step) lets the shipped dam break run to its end.
TEST(CollapsingStep, DefaultFloorLetsAShippedSceneRun) {
  const auto out = scratch_dir("collapsing_default") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/dam_break.toml' --quiet --out '{}' --set run.end_time_s=0.05",
                                         CASES_DIR, out.string()));
  EXPECT_EQ(r.status, 0) << r.output;
}

}  // namespace

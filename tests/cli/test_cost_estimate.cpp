// `check`'s cost estimate against the runs: for every shipped scene the estimated steps lie
// within a factor of two of the steps its full run took (measured_cost.csv; the dam break is
// rerun here so that the table is seen to hold), and the estimate warns of runs that would write
// more than 10,000 frames or 10 GB; its wall time (that of a core to itself) is within a factor of
// two of the CPU time of the fast scenes' runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"

namespace {

using boilcht::testing::run_boilcht;

struct Measured {
  std::string steps_of;  // "fluid" or "cvode" (or "stopped": not a full run)
  double steps = 0.0, frames = 0.0, wall_s = 0.0;
};

std::map<std::string, Measured> measured() {
  std::ifstream in(std::string(CLI_TEST_DIR) + "/measured_cost.csv");
  std::map<std::string, Measured> out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream row(line);
    std::string scene, of, steps, frames, wall;
    std::getline(row, scene, ',');
    std::getline(row, of, ',');
    std::getline(row, steps, ',');
    std::getline(row, frames, ',');
    std::getline(row, wall, ',');
    out[scene] = {of, std::stod(steps), std::stod(frames), std::stod(wall)};
  }
  return out;
}

double estimated(const std::string& check_output, const std::string& steps_of) {
  const std::regex line(steps_of == "fluid" ? "fluid steps: about ([0-9]+)" : "CVODE steps \\(rough estimate\\): ([0-9]+)");
  std::smatch m;
  if (!std::regex_search(check_output, m, line)) return -1.0;
  return std::stod(m[1]);
}


class CostEstimate : public ::testing::TestWithParam<std::string> {};

TEST_P(CostEstimate, StepsWithinTwiceTheRun) {
  const auto table = measured();
  const auto it = table.find(GetParam());
  if (it == table.end()) GTEST_SKIP() << GetParam() << " has no measured full run in measured_cost.csv";
  if (it->second.steps_of == "stopped") GTEST_SKIP() << GetParam() << "'s run stops before its end (exit 3): no full run";
  const auto r = run_boilcht(fmt::format("check '{}/{}.toml'", CASES_DIR, GetParam()));
  ASSERT_EQ(r.status, 0) << r.output;
  const double estimate = estimated(r.output, it->second.steps_of);
  ASSERT_GT(estimate, 0.0) << r.output;
  EXPECT_LE(estimate, 2.0 * it->second.steps) << r.output;
  EXPECT_GE(estimate, 0.5 * it->second.steps) << r.output;
  EXPECT_NE(r.output.find(fmt::format("output frames: {:.0f}", it->second.frames)), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wall time: about"), std::string::npos) << r.output;
}

// The particles `check` counts are the run's (before, a vapour disc counted as "about 0").
TEST_P(CostEstimate, ParticlesAreTheRuns) {
  const std::string file = fmt::format("{}/{}.toml", CASES_DIR, GetParam());
  const auto c = run_boilcht(fmt::format("check '{}'", file));
  ASSERT_EQ(c.status, 0) << c.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(c.output, m, std::regex("fluid particles: ([0-9]+)"))) << c.output;
  const double counted = std::stod(m[1]);
  const auto out = boilcht::testing::scratch_dir("particles_" + GetParam()) / "out";
  const auto r = run_boilcht(fmt::format("run '{}' --quiet --out '{}' --set run.end_time_s=1e-6 "
                                         "--set run.output_interval_s=1e-6",
                                         file, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto csv = boilcht::testing::read_timeseries(out / "timeseries.csv");
  const double run = std::find(csv.names.begin(), csv.names.end(), "fluid_particles") == csv.names.end()
                         ? 0.0
                         : csv.column("fluid_particles").front();
  EXPECT_EQ(counted, run) << c.output;
}

INSTANTIATE_TEST_SUITE_P(Cases, CostEstimate, ::testing::ValuesIn(boilcht::testing::shipped_scenes()),
                         [](const auto& p) { return p.param; });

// The table is what the code does: the dam break (2 s) rerun takes the steps recorded.
TEST(CostEstimateTable, DamBreakStepsAreCurrent) {
  const auto out = boilcht::testing::scratch_dir("cost_dam_break") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/dam_break.toml' --quiet --out '{}'", CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream log(out / "run.log");
  std::stringstream text;
  text << log.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  ASSERT_TRUE(std::regex_search(s, m, std::regex("fluid: ([0-9]+) steps"))) << s;
  EXPECT_EQ(std::stod(m[1]), measured().at("dam_break").steps);
}

// `check`'s wall time is that of a run with a core to itself: its CPU time. The fast scenes' full
// runs hold it within a factor of two of the CPU time the run reports (run.log). Their wall time
// on a shared machine depends on the load (2-3x the CPU time at a load of 6 on the 2-core VM), so
// it is printed, not compared.
double number_after(const std::string& text, const std::string& label) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(label + " ([0-9.e+-]+) s"))) return -1.0;
  return std::stod(m[1]);
}

class WallTimeEstimate : public ::testing::TestWithParam<std::string> {};

TEST_P(WallTimeEstimate, WithinTwiceTheRunsCpuTime) {
  const std::string file = fmt::format("{}/{}.toml", CASES_DIR, GetParam());
  const auto c = run_boilcht(fmt::format("check '{}'", file));
  ASSERT_EQ(c.status, 0) << c.output;
  const double estimate = number_after(c.output, "wall time: about");
  ASSERT_GT(estimate, 0.0) << c.output;
  const auto out = boilcht::testing::scratch_dir("wall_estimate_" + GetParam()) / "out";
  const auto r = run_boilcht(fmt::format("run '{}' --quiet --out '{}'", file, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string log = boilcht::testing::read_text(out / "run.log");
  const double cpu = number_after(log, "cpu time:"), wall = number_after(log, "wall time:");
  ASSERT_GT(cpu, 0.0) << log;
  EXPECT_LE(estimate, 2.0 * cpu) << log;
  EXPECT_GE(estimate, 0.5 * cpu) << log;
  std::cout << fmt::format("{}: estimate {:.3g} s, CPU {:.3g} s, wall {:.3g} s\n", GetParam(), estimate, cpu, wall);
}

INSTANTIATE_TEST_SUITE_P(FastScenes, WallTimeEstimate,
                         ::testing::Values("heater_exponential_ramp", "heater_step_power", "heater_pulse_table",
                                           "power_excursion_boiling_curve", "hydrostatic", "dam_break"),
                         [](const auto& p) { return p.param; });

TEST(CostEstimateWarnings, TooManyFrames) {
  const auto r = run_boilcht(fmt::format("check '{}/heater_exponential_ramp.toml' --set run.output_interval_s=1e-6",
                                         CASES_DIR));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("WARNING: 20001 output frames (more than 10000)"), std::string::npos) << r.output;
}

// 6001 frames of 14,276 particles: about 13.7 GB.
TEST(CostEstimateWarnings, TooManyBytes) {
  const auto r = run_boilcht(fmt::format("check '{}/rising_bubble_hysing1.toml' --set run.output_interval_s=5e-4",
                                         CASES_DIR));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("GB (more than 10 GB)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("output frames (more than"), std::string::npos) << r.output;
}

TEST(CostEstimateWarnings, ShippedSceneHasNone) {
  const auto r = run_boilcht(fmt::format("check '{}/heater_exponential_ramp.toml'", CASES_DIR));
  EXPECT_EQ(r.output.find("WARNING"), std::string::npos) << r.output;
}

}  // namespace

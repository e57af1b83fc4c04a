// What a run tells its user: one summary line at the end (also off a terminal, not with
// --quiet), a progress line on a terminal that ends at 100 % and shows the scene's physics, and
// a refusal to write into an earlier run's folder unless --overwrite, which clears it first.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"

namespace {

using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;
using boilcht::testing::read_text;


TEST(RunMessages, SummaryLineOffATerminal) {
  const auto out = scratch_dir("summary_line") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/heater_exponential_ramp.toml' --out '{}'", CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  // One line, naming the wall time, steps, frames (41 rows: 0 to 20 ms every 0.5 ms), the folder
  // and the headline result.
  const std::regex line("boilcht: done: 0.02 s simulated in [0-9.]+ s wall time, [0-9]+ CVODE steps, 41 frames; outputs in "
                        "[^ ]+ \\(timeseries.csv, heater.pvd\\); heater_T_max_K [0-9.]+\n");
  EXPECT_TRUE(std::regex_match(r.output, line)) << r.output;
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
  const auto csv = boilcht::testing::read_timeseries(out / "timeseries.csv");
  EXPECT_EQ(csv.rows.size(), 41u);
}

// The last state of the progress line of a run on a pseudo-terminal (script(1)), and whether the
// summary line followed it.
std::pair<std::string, bool> final_progress_line(const std::string& name, const std::string& arguments) {
  const auto out = scratch_dir(name) / "out";
  const auto log = out.parent_path() / "terminal.txt";
  const std::string command = fmt::format("'{}' run {} --out '{}'", BOILCHT_EXE, arguments, out.string());
  const std::string wrapped = fmt::format("script -qec \"{}\" /dev/null > '{}' 2>&1 < /dev/null", command, log.string());
  EXPECT_EQ(std::system(wrapped.c_str()), 0) << read_text(log);
  const std::string text = read_text(log);
  // The last rewrite of the line (a terminal also turns each newline into "\r\n").
  const auto last = text.rfind("\r  t = ");
  if (last == std::string::npos) return {"no progress line in: " + text, false};
  return {text.substr(last + 1, text.find('\n', last) - last - 1), text.find("boilcht: done:") != std::string::npos};
}

TEST(RunMessages, ProgressLineEndsAtOneHundredPercentWithThePhysics) {
  const auto [line, summary] = final_progress_line(
      "progress", fmt::format("'{}/conjugate_contact.toml' --set run.end_time_s=2e-3", CASES_DIR));
  EXPECT_NE(line.find("(100.0%)"), std::string::npos) << line;
  EXPECT_NE(line.find("wall superheat"), std::string::npos) << line;
  EXPECT_NE(line.find("q_wall"), std::string::npos) << line;
  EXPECT_TRUE(summary);
}

// A fluid alone shows its largest speed.
TEST(RunMessages, ProgressLineOfAFluidShowsItsLargestSpeed) {
  const auto [line, summary] =
      final_progress_line("progress_fluid", fmt::format("'{}/dam_break.toml' --set run.end_time_s=0.01", CASES_DIR));
  EXPECT_NE(line.find("(100.0%)"), std::string::npos) << line;
  EXPECT_NE(line.find("|u| max"), std::string::npos) << line;
  EXPECT_TRUE(summary);
}

// A film-boiling scene shows the wall's running mean flux against Berenson's.
TEST(RunMessages, ProgressLineOfFilmBoilingShowsTheMeanFlux) {
  const auto [line, summary] = final_progress_line(
      "progress_film", fmt::format("'{}/film_boiling_300K.toml' --set run.end_time_s=1e-4 --set run.output_interval_s=5e-5", CASES_DIR));
  EXPECT_NE(line.find("(100.0%)"), std::string::npos) << line;
  EXPECT_TRUE(std::regex_search(line, std::regex("q_wall mean [0-9.e+]+ W/m2 \\([0-9.]+ of Berenson\\)"))) << line;
  EXPECT_TRUE(summary);
}

TEST(RunMessages, QuietRunPrintsNothing) {
  const auto out = scratch_dir("quiet") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/heater_step_power.toml' --quiet --out '{}'", CASES_DIR, out.string()));
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(r.output.empty()) << r.output;
}

// run.log counts the fluid steps each time-step limit set: the Stefan layer's step is the
// cross-phase viscous limit on the vapour (tests/fluid/test_time_step_limits.cpp), every step.
TEST(RunMessages, RunLogNamesTheTimeStepLimitOfEveryStep) {
  const auto out = scratch_dir("step_limits") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/stefan_vapour_layer.toml' --quiet --set run.end_time_s=3e-4 --set run.output_interval_s=1e-4 --out '{}'",
                                         CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string log = read_text(out / "run.log");
  const std::regex line(R"(fluid: (\d+) steps[^\n]*\n(?:[^\n]*\n)*fluid time-step limits \(steps each set, this invocation\): viscous (\d+)\n)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, line)) << log;
  EXPECT_EQ(m[1].str(), m[2].str());
}

// Sanity warnings (not errors): the run goes on to exit 0, and says so on stderr and in run.log.
// The default scene's film peaks at 443.7 K; a melting point of 400 K given on its layer is
// passed at 18.5 ms (the first frame above it).
TEST(SanityWarnings, LayerAboveItsMeltingTemperature) {
  const auto out = scratch_dir("melting_warning") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/heater_exponential_ramp.toml' --quiet --out '{}' "
                                         "--set 'heater.layers[0].melting_temperature_K=400'",
                                         CASES_DIR, out.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string expected = "heater.layers[0] (\"platinum_film\") is at 406.135 K at t = 0.0185 s, above its "
                               "melting_temperature_K = 400 K";
  EXPECT_NE(r.output.find("boilcht: warning: " + expected), std::string::npos) << r.output;
  EXPECT_NE(read_text(out / "run.log").find("WARNING: " + expected), std::string::npos);
}

// The shipped default gives platinum's melting point (2041.4 K) and is never near it.
TEST(SanityWarnings, ShippedDefaultSceneIsQuiet) {
  const auto out = scratch_dir("quiet_default") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/heater_exponential_ramp.toml' --out '{}'", CASES_DIR, out.string()));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output.find("boilcht: warning"), std::string::npos) << r.output;
  EXPECT_NE(read_text(out / "scene.resolved.toml").find("melting_temperature_K = 2041.4"), std::string::npos);
}

// Steel at 400 K meets water at 300 K: within 1 ms the liquid next to the wall passes
// saturation (373.124 K), the end of the liquid water table.
TEST(SanityWarnings, LiquidLeavesItsPropertyTable) {
  const auto out = scratch_dir("liquid_warning") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/conjugate_contact.toml' --quiet --out '{}' --set run.end_time_s=1e-3",
                                         CASES_DIR, out.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("boilcht: warning: liquid particles span 300–"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("outside the liquid water table (280 K to saturation, 373.124 K"), std::string::npos)
      << r.output;
}

TEST(OutputFolder, EarlierRunIsRefusedWithoutOverwrite) {
  const auto out = scratch_dir("earlier_run") / "out";
  const std::string scene = fmt::format("'{}/heater_exponential_ramp.toml'", CASES_DIR);
  ASSERT_EQ(run_boilcht(fmt::format("run {} --quiet --out '{}'", scene, out.string())).status, 0);
  const std::string before = read_text(out / "timeseries.csv");
  const auto again = run_boilcht(fmt::format("run {} --quiet --out '{}' --set run.end_time_s=5e-3", scene, out.string()));
  EXPECT_EQ(again.status, 2) << again.output;
  for (const char* fragment : {"holds an earlier run", "--overwrite", "timeseries.csv"})
    EXPECT_NE(again.output.find(fragment), std::string::npos) << fragment << ": " << again.output;
  EXPECT_EQ(read_text(out / "timeseries.csv"), before) << "the refused run touched the outputs";
}

// --overwrite clears the earlier outputs: a shorter run leaves only its own frames, every one
// listed in the .pvd (before, 41 .vtr files stayed on disk with 11 listed).
TEST(OutputFolder, OverwriteLeavesOnlyTheNewFrames) {
  const auto out = scratch_dir("overwrite") / "out";
  const std::string scene = fmt::format("'{}/heater_exponential_ramp.toml'", CASES_DIR);
  ASSERT_EQ(run_boilcht(fmt::format("run {} --quiet --out '{}'", scene, out.string())).status, 0);
  boilcht::testing::write_text(out / "notes.txt", "the user's own file");
  const auto r = run_boilcht(fmt::format("run {} --quiet --overwrite --out '{}' --set run.end_time_s=5e-3", scene,
                                         out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  long frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out / "heater")) frames += entry.path().extension() == ".vtr";
  EXPECT_EQ(frames, 11);
  const std::string pvd = read_text(out / "heater.pvd");
  long listed = 0;
  for (auto at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1)) ++listed;
  EXPECT_EQ(listed, 11);
  EXPECT_EQ(read_text(out / "notes.txt"), "the user's own file");
}

}  // namespace

namespace {

// Coarsening a coupled scene is one change on the heater: the fluid's width follows it. (Before,
// `--set fluid.spacing_m=1e-5` passed check and failed in run; it needed three keys changed.)
TEST(DerivedKeys, CoarsenedCoupledSceneChecksAndRuns) {
  const auto out = boilcht::testing::scratch_dir("coarsened") / "out";
  const std::string sets = "--set heater.width_m=1e-4 --set heater.cells_x=20 --set fluid.spacing_m=1e-5";
  const auto c = boilcht::testing::run_boilcht(fmt::format("check '{}/conjugate_contact.toml' {}", CASES_DIR, sets));
  ASSERT_EQ(c.status, 0) << c.output;
  const auto r = boilcht::testing::run_boilcht(fmt::format(
      "run '{}/conjugate_contact.toml' {} --quiet --out '{}' --set run.end_time_s=1e-4 --set run.output_interval_s=1e-4",
      CASES_DIR, sets, out.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  const auto csv = boilcht::testing::read_timeseries(out / "timeseries.csv");
  // 10 x 40 particles of 10 um in a 100 um x 400 um column.
  EXPECT_EQ(csv.column("fluid_particles").back(), 400.0);
}

}  // namespace

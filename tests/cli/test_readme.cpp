// The README's figures against the code: every shipped scene is in its table and nothing else,
// each wall time (one thread and two) is the measured one (tests/cli/measured_cost.csv, two
// significant figures), the default scene's power is the file's, and the first command can be run
// again (--overwrite).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "cli_harness.hpp"

namespace {

using boilcht::testing::read_text;


std::string two_figures(double v) {
  // 0.12, 4.2, 20, 232: two significant figures, whole seconds above 100 s.
  if (v >= 100.0) return fmt::format("{:.0f}", v);
  const int digits = std::max(0, 1 - static_cast<int>(std::floor(std::log10(v))));
  return fmt::format("{:.{}f}", v, digits);
}

// Wall times of the full runs as the README writes them: one thread (the default) and
// --threads 2 ("not run" where measured_cost.csv has none).
std::map<std::string, std::pair<std::string, std::string>> measured_wall_s() {
  std::map<std::string, std::pair<std::string, std::string>> out;
  std::stringstream in(read_text(std::string(CLI_TEST_DIR) + "/measured_cost.csv"));
  std::string line;
  const std::regex row("^([A-Za-z0-9_]+),[a-z]+,[0-9]+,[0-9]+,([0-9.]+),([0-9.]*),.*$");
  std::smatch m;
  while (std::getline(in, line)) {
    if (!std::regex_match(line, m, row)) continue;
    out[m[1]] = {two_figures(std::stod(m[2])) + " s", m[3].length() ? two_figures(std::stod(m[3])) + " s" : "not run"};
  }
  return out;
}


TEST(Readme, SceneTableIsCompleteAndItsWallTimesAreMeasured) {
  const std::string readme = read_text(README_PATH);
  const std::regex row("\\| `cases/([A-Za-z0-9_]+)\\.toml` \\|[^|]*\\|[^|]*\\| ([0-9.]+ s) \\| ([0-9.]+ s|not run) \\|");
  std::set<std::string> listed;
  const auto wall = measured_wall_s();
  for (auto it = std::sregex_iterator(readme.begin(), readme.end(), row); it != std::sregex_iterator(); ++it) {
    const std::string scene = (*it)[1];
    listed.insert(scene);
    ASSERT_TRUE(wall.count(scene)) << scene << " is not in measured_cost.csv";
    EXPECT_EQ((*it)[2].str(), wall.at(scene).first) << scene;
    EXPECT_EQ((*it)[3].str(), wall.at(scene).second) << scene << ", --threads 2";
  }
  for (const auto& entry : std::filesystem::directory_iterator(CASES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_TRUE(listed.count(entry.path().stem().string())) << entry.path().stem() << " is missing from the table";
  }
  for (const auto& scene : listed) EXPECT_TRUE(std::filesystem::exists(std::string(CASES_DIR) + "/" + scene + ".toml"));
}

TEST(Readme, DefaultScenePowerIsTheFiles) {
  const std::string readme = read_text(README_PATH);
  const std::string scene = read_text(std::string(CASES_DIR) + "/heater_exponential_ramp.toml");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(readme, m, std::regex("([0-9.]+e[0-9]+)·exp\\(t/([0-9.]+) ms\\)"))) << "no power in the README";
  const double power = std::stod(m[1]), period_s = std::stod(m[2]) * 1e-3;
  std::smatch p, t;
  ASSERT_TRUE(std::regex_search(scene, p, std::regex("power_density_W_m3 = ([0-9.e+-]+)")));
  ASSERT_TRUE(std::regex_search(scene, t, std::regex("period_s = ([0-9.e+-]+)")));
  EXPECT_EQ(power, std::stod(p[1]));
  EXPECT_DOUBLE_EQ(period_s, std::stod(t[1]));
}

// The README's first two ```sh blocks are what a user pastes and what .ci/run executes; the first
// must be repeatable, so its run overwrites the previous one.
TEST(Readme, FirstCommandRunsAgain) {
  const std::string readme = read_text(README_PATH);
  const auto first = readme.find("```sh\n");
  ASSERT_NE(first, std::string::npos);
  ASSERT_LT(first, 1200u) << "the commands must be at the top";
  const auto end = readme.find("```", first + 6);
  const std::string command = readme.substr(first + 6, end - first - 6);
  EXPECT_NE(command.find("./build/src/boilcht run cases/heater_exponential_ramp.toml --overwrite"), std::string::npos)
      << command;
  EXPECT_NE(command.find("python3-matplotlib"), std::string::npos) << command;
  EXPECT_NE(readme.find("```sh\n", end), std::string::npos) << "the second command";
}

}  // namespace

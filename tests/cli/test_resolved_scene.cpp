// scene.resolved.toml is a scene: for every shipped scene, the resolved scene of a (short) run
// runs again and gives the same time series, bit for bit, and resolves to itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "cli_harness.hpp"

namespace {

using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;
using boilcht::testing::read_text;


// The resolved text without its first line (a comment naming the file it came from).
std::string body(const std::string& text) { return text.substr(text.find('\n') + 1); }


class ResolvedScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ResolvedScene, RunsAgainToTheSameResult) {
  const auto dir = scratch_dir("resolved_" + GetParam());
  // One output interval of 1e-4 s: a few steps of every scene (the CFL and capillary steps of the
  // shipped scenes are 1e-5 to 1e-3 s).
  const std::string shorter = "--set run.end_time_s=1e-4 --set run.output_interval_s=1e-4 --threads 1 --quiet";
  const auto first = run_boilcht(fmt::format("run '{}/{}.toml' --out '{}' {}", CASES_DIR, GetParam(),
                                             (dir / "first").string(), shorter));
  ASSERT_EQ(first.status, 0) << first.output;
  const auto again = run_boilcht(fmt::format("run '{}' --out '{}' --threads 1 --quiet",
                                             (dir / "first" / "scene.resolved.toml").string(),
                                             (dir / "again").string()));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(read_text(dir / "again" / "timeseries.csv"), read_text(dir / "first" / "timeseries.csv"));
  EXPECT_EQ(body(read_text(dir / "again" / "scene.resolved.toml")),
            body(read_text(dir / "first" / "scene.resolved.toml")));
}

INSTANTIATE_TEST_SUITE_P(Cases, ResolvedScene, ::testing::ValuesIn(boilcht::testing::shipped_scenes()),
                         [](const auto& p) { return p.param; });

}  // namespace

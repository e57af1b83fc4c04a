// The static bubble's key result is an output: summary.json carries the Laplace jump against
// σ/R (verification.md §4.2: 117.8 Pa for water/steam at 1 atm, R = 0.5 mm, 2-D) and the
// parasitic capillary number. The shipped scene (density ratio 1604, R/Δr = 10, 1016 steps)
// measures −2.07 %; the bound here is 3 % (the fluid library's own test holds 2 % on its set-up,
// tests/fluid/test_static_bubble.cpp), with Ca below that test's 1e-3.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "cli_harness.hpp"

namespace {

double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex entry("\"" + key + "\": ([-+0-9.eE]+)");
  if (!std::regex_search(json, m, entry)) ADD_FAILURE() << "summary.json lacks " << key << ":\n" << json;
  return m.empty() ? std::nan("") : std::stod(m[1]);
}

TEST(LaplaceJumpSummary, StaticBubbleHoldsTheJump) {
  const auto out = boilcht::testing::scratch_dir("laplace_jump") / "out";
  const auto r = boilcht::testing::run_boilcht(
      fmt::format("run '{}/static_bubble.toml' --quiet --out '{}'", CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out / "summary.json");
  std::stringstream s;
  s << in.rdbuf();
  const std::string json = s.str();
  const double expected = json_number(json, "laplace_jump_expected_Pa");
  EXPECT_NEAR(expected, 117.8, 0.05);
  const double jump = json_number(json, "laplace_jump_Pa");
  EXPECT_NEAR(json_number(json, "laplace_jump_rel_error"), jump / expected - 1.0, 1e-9);
  EXPECT_LT(std::abs(jump / expected - 1.0), 0.03) << json;
  EXPECT_LT(json_number(json, "parasitic_capillary_number"), 1e-3) << json;
  EXPECT_GE(json_number(json, "parasitic_capillary_number_max"), json_number(json, "parasitic_capillary_number"));
}

}  // namespace

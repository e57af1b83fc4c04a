// `boilcht plot OUT_DIR` writes the PNG plots of a run's time series: the ones the scene's
// physics has, each a non-empty PNG (its 8-byte signature), and refuses a folder with no run;
// cases/view_standard.py draws the standard view of heater and fluid together.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"

namespace {

using boilcht::testing::run_boilcht;
using boilcht::testing::scratch_dir;

bool is_png(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[8] = {};
  in.read(head, 8);
  return in.gcount() == 8 && std::string(head, 8) == "\x89PNG\r\n\x1a\n";
}

TEST(Plot, CoupledSceneGivesItsFourPlots) {
  const auto out = scratch_dir("plot_coupled") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/conjugate_contact.toml' --quiet --out '{}' --set run.end_time_s=2e-3",
                                         CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto p = run_boilcht(fmt::format("plot '{}'", out.string()));
  ASSERT_EQ(p.status, 0) << p.output;
  for (const char* name : {"power_and_wall_temperature.png", "heat_flux_vs_superheat.png", "energy_balance.png",
                           "fluid.png"}) {
    const auto png = out / "plots" / name;
    ASSERT_TRUE(std::filesystem::exists(png)) << png << "\n" << p.output;
    EXPECT_GT(std::filesystem::file_size(png), 1000u) << png;
    EXPECT_TRUE(is_png(png)) << png;
    EXPECT_NE(p.output.find(png.string()), std::string::npos) << "the path is printed: " << p.output;
  }
}

// A fluid alone has no heater: no heater plot, the fluid's own columns only.
TEST(Plot, FluidSceneGivesNoHeaterPlot) {
  const auto out = scratch_dir("plot_fluid") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/dam_break.toml' --quiet --out '{}' --set run.end_time_s=0.02",
                                         CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto p = run_boilcht(fmt::format("plot '{}'", out.string()));
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_TRUE(is_png(out / "plots" / "fluid.png"));
  EXPECT_FALSE(std::filesystem::exists(out / "plots" / "power_and_wall_temperature.png"));
}

// cases/view_standard.py: the standard view (heater and fluid at their last frame, one
// temperature scale) without ParaView or a display. At 2 ms neither body has felt the contact at
// its far end (penetration 4 sqrt(alpha t): 68 um of 400 um of water, 0.36 mm of 2 mm of steel),
// so the scale runs from the water's 300 K to the steel's 400 K; only the fluid particles, the
// vertex cells of the .vtp, are drawn, not its wall and dummy points.
TEST(Plot, StandardViewOfACoupledRun) {
  const auto out = scratch_dir("view_coupled") / "out";
  const auto r = run_boilcht(fmt::format("run '{}/conjugate_contact.toml' --quiet --out '{}' --set run.end_time_s=2e-3",
                                         CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto v = boilcht::testing::run_command(
      fmt::format("/usr/bin/python3 '{}/view_standard.py' '{}'", CASES_DIR, out.string()));
  ASSERT_EQ(v.status, 0) << v.output;
  EXPECT_TRUE(is_png(out / "view.png")) << v.output;
  EXPECT_GT(std::filesystem::file_size(out / "view.png"), 10000u);
  EXPECT_NE(v.output.find("heater: 120 cells"), std::string::npos) << v.output;  // 2 x 60
  const auto csv = boilcht::testing::read_timeseries(out / "timeseries.csv");
  const std::string drawn = fmt::format("fluid: {:.0f} particles drawn of ", csv.column("fluid_particles").back());
  EXPECT_NE(v.output.find(drawn), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("kinds drawn: 0\n"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("temperature scale: 300 K to 400 K"), std::string::npos) << v.output;
}

TEST(Plot, FolderWithoutARunExitsTwo) {
  const auto dir = scratch_dir("plot_empty");
  const auto p = run_boilcht(fmt::format("plot '{}'", dir.string()));
  EXPECT_EQ(p.status, 2) << p.output;
  EXPECT_NE(p.output.find("no timeseries.csv"), std::string::npos) << p.output;
}

}  // namespace

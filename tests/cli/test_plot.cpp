// `boilcht plot OUT_DIR` writes the PNG plots of a run's time series: the ones the scene's
// physics has, each a non-empty PNG (its 8-byte signature), and refuses a folder with no run.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_harness.hpp"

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

TEST(Plot, FolderWithoutARunExitsTwo) {
  const auto dir = scratch_dir("plot_empty");
  const auto p = run_boilcht(fmt::format("plot '{}'", dir.string()));
  EXPECT_EQ(p.status, 2) << p.output;
  EXPECT_NE(p.output.find("no timeseries.csv"), std::string::npos) << p.output;
}

}  // namespace

// cases/subcooled_ramp.toml: an exponential power ramp (τ = 5 ms) in a 5 µm platinum film on
// quartz, water at 27 °C above, run past saturation. While conduction dominates (no boiling model
// yet) the wall must follow the lumped-film solution on two semi-infinite media (lumped_film.hpp)
// within 3 %, converging with the particle spacing; the onset indicators land in summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "coupled_run.hpp"
#include "lumped_film.hpp"

namespace {

using namespace boilcht::testing;

const double film_capacity = 21450.0 * 133.0 * 5e-6;
const double effusivities = effusivity(0.6097396362519268, 996.516958272649, 4181.038206710754) +
                            effusivity(1.38, 2200.0, 740.0);

// Largest relative error of the wall-temperature rise for t >= τ, on a strip of 7 particles.
double worst_error(double spacing, const std::string& tag) {
  const double width = 7 * spacing;
  const auto ts = run_scene("subcooled_ramp.toml",
                            {fmt::format("fluid.spacing_m={}", spacing), fmt::format("heater.width_m={}", width),
                             fmt::format("fluid.domain.x_max_m={}", width), "fluid.domain.y_max_m=4e-4"},
                            tag);
  const auto time = ts.column("time_s");
  const auto wall = ts.column("wall_T_mean_K");
  double worst = 0.0;
  for (std::size_t k = 1; k < time.size(); ++k) {
    if (time[k] < 5e-3) continue;
    const double exact = lumped_film_rise(time[k], 1.25e10 * 5e-6, film_capacity, effusivities, 5e-3);
    worst = std::max(worst, std::abs((wall[k] - 300.15) / exact - 1.0));
  }
  return worst;
}

TEST(SubcooledRamp, WallFollowsTheConductionSolutionAndConverges) {
  const double coarse = worst_error(8e-6, "subcooled8");
  const double fine = worst_error(5.6e-6, "subcooled56");
  std::printf("[subcooled] worst wall-rise error for t >= tau: dr = 8 um %.4f, dr = 5.6 um %.4f, order %.2f\n",
              coarse, fine, std::log(coarse / fine) / std::log(8.0 / 5.6));
  EXPECT_LE(coarse, 0.03);
  EXPECT_LE(fine, 0.03);
  EXPECT_LT(fine, coarse);
}

TEST(SubcooledRamp, SummaryReportsSaturationBeforeOnsetAndNullsWhenNever) {
  run_scene("subcooled_ramp.toml",
            {"fluid.spacing_m=8e-6", "heater.width_m=5.6e-5", "fluid.domain.x_max_m=5.6e-5", "fluid.domain.y_max_m=4e-4"},
            "subcooled_summary");
  std::ifstream in(std::filesystem::temp_directory_path() / fmt::format("boilcht_subcooled_summary_{}", ::getpid()) /
                   "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  auto value = [&](const std::string& key) {
    std::smatch m;
    const std::string s = text.str();
    EXPECT_TRUE(std::regex_search(s, m, std::regex("\"" + key + "\": ([^,\\n]+)"))) << key;
    return m[1].str();
  };
  const double saturation = std::stod(value("wall_saturation_time_s"));
  const double hsu = std::stod(value("onset_hsu_time_s"));
  const double da = std::stod(value("onset_davis_anderson_time_s"));
  // The wall reaches saturation (exact: 20.0 ms for this film), then the onset superheats.
  EXPECT_NEAR(saturation, 0.0200, 0.0005);
  EXPECT_GT(hsu, saturation);
  EXPECT_GT(da, saturation);
  EXPECT_LT(std::abs(std::stod(value("interface_energy_mismatch_J_m"))), 1e-12);

  // Ended before saturation: every onset time is null.
  run_scene("subcooled_ramp.toml",
            {"fluid.spacing_m=8e-6", "heater.width_m=5.6e-5", "fluid.domain.x_max_m=5.6e-5", "fluid.domain.y_max_m=4e-4",
             "run.end_time_s=0.01"},
            "subcooled_summary");
  std::ifstream again(std::filesystem::temp_directory_path() /
                      fmt::format("boilcht_subcooled_summary_{}", ::getpid()) / "summary.json");
  text.str("");
  text << again.rdbuf();
  EXPECT_EQ(value("wall_saturation_time_s"), "null");
  EXPECT_EQ(value("onset_hsu_time_s"), "null");
}

}  // namespace

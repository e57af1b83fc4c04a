// Where the explicit scheme fails and the implicit one holds: a 50 nm platinum film on a nearly
// insulating substrate (heat capacity 0.14 J/m²K) under an exponential ramp, against a fluid
// step whose wall conductance per step is ~20 times that capacity. serial-explicit must stop
// with a coupling failure (exit 3 from the command line); serial-implicit must converge in a
// bounded number of iterations per window and follow the lumped-film solution.
#include <gtest/gtest.h>

#include <cmath>

#include "coupled_run.hpp"
#include "errors.hpp"
#include "lumped_film.hpp"

namespace {

using namespace boilcht::testing;

std::vector<std::string> thin_film(const std::string& scheme) {
  return {"fluid.spacing_m=8e-6",
          "heater.width_m=5.6e-5",
          "fluid.domain.x_max_m=5.6e-5",
          "fluid.domain.y_max_m=4e-4",
          "heater.layers[0].thickness_m=5e-8",
          "heater.layers[1].conductivity_W_mK=1e-3",
          "heater.power.power_density_W_m3=1e12",
          "run.end_time_s=0.01",
          "run.output_interval_s=1e-3",
          "coupling.scheme=\"" + scheme + "\"",
          "coupling.max_iterations=20"};
}

TEST(CouplingStability, ExplicitSchemeFailsOnALowCapacityFilm) {
  std::vector<std::string> s = thin_film("serial-explicit");
  s.pop_back();  // max_iterations belongs to the implicit scheme only
  try {
    run_scene("subcooled_ramp.toml", s, "explicit_thin");
    FAIL() << "serial-explicit ran through on a 50 nm film";
  } catch (const boilcht::RunFailure& e) {
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos) << e.what();
  }
}

TEST(CouplingStability, ImplicitSchemeConvergesAndIsAccurate) {
  const auto ts = run_scene("subcooled_ramp.toml", thin_film("serial-implicit"), "implicit_thin");
  const auto time = ts.column("time_s");
  const auto wall = ts.column("wall_T_mean_K");
  const auto iterations = ts.column("coupling_iterations");
  const double C = 21450.0 * 133.0 * 5e-8;
  const double E = effusivity(0.6097396362519268, 996.516958272649, 4181.038206710754) +
                   effusivity(1e-3, 2200.0, 740.0);
  double worst = 0.0, most = 0.0;
  for (std::size_t k = 1; k < time.size(); ++k) {
    most = std::max(most, iterations[k]);
    if (time[k] < 2e-3) continue;
    const double exact = lumped_film_rise(time[k], 1e12 * 5e-8, C, E, 5e-3);
    worst = std::max(worst, std::abs((wall[k] - 300.15) / exact - 1.0));
  }
  std::printf("[stability] implicit: worst wall-rise error %.4f for t >= 2 ms, iterations per window <= %.0f\n",
              worst, most);
  EXPECT_LE(most, 10.0);
  EXPECT_LE(worst, 0.05);
}

}  // namespace

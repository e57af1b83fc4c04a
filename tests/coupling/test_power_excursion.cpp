// cases/power_excursion_boiling_curve.toml: a 5 µm platinum film on quartz, 1.25e10·exp(t/τ)
// W/m³ under water at 27 °C, on the boiling curve (physics.fluid = "boiling_curve").
//  - before boiling the wall follows the lumped film on two semi-infinite media (liquid and
//    substrate, lumped_film.hpp; verification.md §5.2), as the resolved fluid's wall does;
//  - the run passes onset, CHF and film boiling in that order, with its timeseries and summary;
//  - the onset and CHF times converge at second order as the heater's grid is refined;
//  - extremes: τ = 0.1 ms to 50 s, each to burnout (the platinum's melting point stops the run,
//    exit 3, naming the time), without a CVODE failure and with the energy ledger at round-off;
//  - a wall that reaches the limit of superheat before onset stops the run, naming the time.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "errors.hpp"
#include "lumped_film.hpp"
#include "scene.hpp"
#include "simulation.hpp"
#include "timeseries_reader.hpp"

namespace {

using namespace boilcht;
using namespace boilcht::testing;

constexpr double t_sat = 373.12429603877786;

struct Outcome {
  std::filesystem::path dir;
  std::string failure;  // empty: the run finished
  TimeseriesTable series;
  std::string summary;
};

Outcome run(const std::vector<std::string>& overrides, const std::string& tag) {
  const Scene scene = load_scene(std::filesystem::path(CASES_DIR) / "power_excursion_boiling_curve.toml", overrides);
  RunOptions options;
  options.out_dir = std::filesystem::temp_directory_path() / fmt::format("boilcht_{}_{}", tag, ::getpid());
  std::filesystem::remove_all(options.out_dir);
  options.quiet = true;
  Outcome o;
  o.dir = options.out_dir;
  try {
    run_simulation(scene, options);
  } catch (const RunFailure& e) {
    o.failure = e.what();
  }
  o.series = read_timeseries(options.out_dir / "timeseries.csv");
  std::ifstream in(options.out_dir / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  o.summary = text.str();
  return o;
}

// A number of summary.json; NaN for null.
double summary_value(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([^,\\n]+)"))) throw std::out_of_range(key);
  return m[1] == "null" ? std::nan("") : std::stod(m[1]);
}

TEST(PowerExcursion, BeforeBoilingTheWallFollowsTheLumpedFilmOnTwoSemiInfiniteMedia) {
  const Outcome o = run({"run.end_time_s=0.02", "run.output_interval_s=5e-4"}, "excursion_conduction");
  ASSERT_TRUE(o.failure.empty()) << o.failure;
  const double film_capacity = 21450.0 * 133.0 * 5e-6;
  const double effusivities = effusivity(0.6097396362519268, 996.516958272649, 4181.038206710754) +
                              effusivity(1.38, 2200.0, 740.0);
  const auto time = o.series.column("time_s");
  const auto wall = o.series.column("wall_T_mean_K");
  const auto mode = o.series.text_column("boiling_mode");
  double worst = 0.0;
  for (std::size_t k = 1; k < time.size(); ++k) {
    if (time[k] < 5e-3) continue;
    ASSERT_EQ(mode[k], "conduction") << time[k];
    const double exact = lumped_film_rise(time[k], 1.25e10 * 5e-6, film_capacity, effusivities, 5e-3);
    worst = std::max(worst, std::abs((wall[k] - 300.15) / exact - 1.0));
  }
  std::printf("[power excursion] worst wall-rise error against the lumped film for 5 ms <= t <= 20 ms: %.4f\n", worst);
  // The curve's liquid side is the exponential-flux solution of the semi-infinite liquid
  // (exact once the wall flux grows as e^{t/τ}); the early flux is not yet exponential.
  EXPECT_LE(worst, 0.03);
}

TEST(PowerExcursion, PassesOnsetCriticalHeatFluxAndFilmBoilingInOrder) {
  const Outcome o = run({}, "excursion_default");
  ASSERT_TRUE(o.failure.empty()) << o.failure;
  const auto mode = o.series.text_column("boiling_mode");
  const auto htc = o.series.column("wall_htc_W_m2K");
  const auto balance = o.series.column("energy_balance_rel");
  const std::vector<std::string> order = {"conduction", "natural_convection", "nucleate", "transition", "film"};
  std::size_t last = 0;
  bool film = false;
  for (std::size_t k = 0; k < mode.size(); ++k) {
    const auto at = std::find(order.begin(), order.end(), mode[k]);
    ASSERT_NE(at, order.end()) << mode[k];
    const auto rank = static_cast<std::size_t>(at - order.begin());
    EXPECT_GE(rank, last) << "row " << k << ": the regime went back from " << order[last] << " to " << mode[k];
    last = rank;
    film |= mode[k] == "film";
    EXPECT_LE(balance[k], 1e-9) << k;
    if (k > 0) {
      EXPECT_GT(htc[k], 0.0) << k;
    }
  }
  EXPECT_TRUE(film);
  const double onset = summary_value(o.summary, "onset_time_s");
  const double chf = summary_value(o.summary, "critical_heat_flux_time_s");
  const double film_t = summary_value(o.summary, "film_boiling_time_s");
  std::printf("[power excursion] onset %.6f s, CHF %.6f s, film %.6f s, peak wall %.1f K\n", onset, chf, film_t,
              summary_value(o.summary, "wall_T_max_K"));
  EXPECT_LT(onset, chf);
  EXPECT_LT(chf, film_t);
  EXPECT_LE(summary_value(o.summary, "energy_balance_rel"), 1e-9);
  // The onset lies where the rows change regime (rows every 0.5 ms).
  const auto time = o.series.column("time_s");
  for (std::size_t k = 1; k < time.size(); ++k) {
    if (mode[k] == "nucleate" && mode[k - 1] == "conduction") {
      EXPECT_GT(onset, time[k - 1]);
      EXPECT_LE(onset, time[k]);
    }
  }
}

TEST(PowerExcursion, OnsetAndCriticalHeatFluxTimesConvergeAtSecondOrderInTheHeaterGrid) {
  // Cells through film and substrate ×1, ×2, ×4 (the substrate's grading kept per unit length).
  std::vector<double> onset, chf;
  for (int f : {1, 2, 4}) {
    const Outcome o = run({fmt::format("heater.layers[0].cells={}", 4 * f), fmt::format("heater.layers[1].cells={}", 50 * f),
                           fmt::format("heater.layers[1].grading_ratio={}", std::pow(1.12, 1.0 / f)),
                           "run.end_time_s=0.025"},
                          fmt::format("excursion_grid{}", f));
    ASSERT_TRUE(o.failure.empty()) << o.failure;
    onset.push_back(summary_value(o.summary, "onset_time_s"));
    chf.push_back(summary_value(o.summary, "critical_heat_flux_time_s"));
  }
  const double onset_order = std::log2((onset[1] - onset[0]) / (onset[2] - onset[1]));
  const double chf_order = std::log2((chf[1] - chf[0]) / (chf[2] - chf[1]));
  std::printf("[power excursion] onset %.9f / %.9f / %.9f s (order %.2f), CHF %.9f / %.9f / %.9f s (order %.2f)\n",
              onset[0], onset[1], onset[2], onset_order, chf[0], chf[1], chf[2], chf_order);
  EXPECT_GT(onset_order, 1.7);
  EXPECT_GT(chf_order, 1.7);
  // The default grid's onset time is within 1e-4 of the converged one.
  EXPECT_LT(std::abs(onset[0] - onset[2]) / onset[2], 1e-4);
}

TEST(PowerExcursion, PeriodsFromATenthOfAMillisecondToFiftySecondsRunToBurnout) {
  std::printf("| period (s) | onset (s) | CHF (s) | film (s) | burnout (s) | CVODE steps | error-test failures | "
              "convergence failures | energy balance |\n|---|---|---|---|---|---|---|---|---|\n");
  for (double tau : {1e-4, 1e-3, 5e-3, 5e-2, 0.5, 5.0, 50.0}) {
    const Outcome o = run({fmt::format("heater.power.period_s={}", tau), fmt::format("run.end_time_s={}", 12 * tau),
                           fmt::format("run.output_interval_s={}", 12 * tau / 40)},
                          fmt::format("excursion_tau{}", tau));
    // Burnout: the melting point stops the run with the time; never a solver failure.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(o.failure, m, std::regex("melting temperature 2041.3 K .* at t = ([0-9.e+-]+) s")))
        << "tau " << tau << ": " << o.failure;
    const double burnout = std::stod(m[1]);
    const double onset = summary_value(o.summary, "onset_time_s");
    const double chf = summary_value(o.summary, "critical_heat_flux_time_s");
    const double film = summary_value(o.summary, "film_boiling_time_s");
    const double balance = summary_value(o.summary, "energy_balance_rel");
    std::printf("| %g | %.7g | %.7g | %.7g | %.7g | %.0f | %.0f | %.0f | %.1e |\n", tau, onset, chf, film, burnout,
                summary_value(o.summary, "heater_cvode_steps"), summary_value(o.summary, "heater_cvode_error_test_failures"),
                summary_value(o.summary, "heater_cvode_convergence_failures"), balance);
    EXPECT_LE(onset, chf) << tau;
    EXPECT_LE(chf, film) << tau;  // slow ramps cross transition within the dating resolution
    EXPECT_LT(film, burnout) << tau;
    EXPECT_LE(balance, 1e-9) << tau;
    EXPECT_NEAR(summary_value(o.summary, "heater_T_max_K"), 2041.3, 1.0) << tau;
  }
}

TEST(PowerExcursion, TheLimitOfSuperheatBeforeOnsetStopsTheRunNamingTheTime) {
  // τ = 0.5 µs: transient conduction keeps the thermal layer so thin that onset would need more
  // than the 213 K of superheat at which water nucleates homogeneously (Lienhard 1976).
  const Outcome o = run({"heater.power.period_s=5e-7", "run.end_time_s=2e-5", "run.output_interval_s=1e-6"},
                        "excursion_superheat");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(o.failure, m, std::regex("limit of superheat of water, 586.37 K .* at t = ([0-9.e+-]+) s")))
      << o.failure;
  const double t = std::stod(m[1]);
  EXPECT_GT(t, 5e-6);  // the last complete row (5 µs) is below the limit
  EXPECT_LT(t, 6e-6);
  EXPECT_NEAR(summary_value(o.summary, "wall_T_max_K"), 586.37, 0.05);
  EXPECT_TRUE(std::isnan(summary_value(o.summary, "onset_time_s")));
}

}  // namespace

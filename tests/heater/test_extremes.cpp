// Verification 6 (+5): extreme ramps. Each must finish without a SolverFailure and with
// energy_balance_rel <= 1e-6 at every output; the CVODE statistics are printed for the record.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "heater_test_support.hpp"

namespace boilcht::heater {
namespace {

using testing::layer;

HeaterConfig film_on_substrate() {
  HeaterConfig c;
  c.width_m = 8e-3;
  c.cells_x = 8;  // dx = 1 mm over a 1 um film cell: aspect ratio 1000
  c.layers = {layer("platinum film", 1e-6, 1, 21450, 133, 71.6, true),
              layer("quartz substrate", 1e-3, 40, 2200, 740, 1.4, false, 1.2)};
  c.top = testing::face_convection(1e4, 300);
  c.bottom = testing::face_temperature(300);
  return c;
}

void run(const char* label, const HeaterConfig& c, double t_end, int outputs) {
  const auto t0 = std::chrono::steady_clock::now();
  HeaterSolver h(c);
  double peak = 0.0;
  ASSERT_NO_THROW(peak = testing::run_checking_balance(h, t_end, outputs));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[test6] %-38s t_end %.3g s  peak T_max %.6g K  wall %.3f s\n", label, t_end, peak,
              wall);
  testing::print_statistics(label, h);
  EXPECT_GT(h.max_temperature(), c.initial_temperature_K);
}

TEST(Extremes, Period0p1msAt1e10OnAFilmWithAspectRatio1000) {
  HeaterConfig c = film_on_substrate();
  c.power.shape = PowerShape::exponential;
  c.power.power_density_W_m3 = 1e10;
  c.power.period_s = 1e-4;
  run("period 0.1 ms, 1e10 W/m3, 5 periods", c, 5e-4, 50);
}

TEST(Extremes, Period10sTo50s) {
  HeaterConfig c = film_on_substrate();
  c.power.shape = PowerShape::exponential;
  c.power.power_density_W_m3 = 1e9;
  c.power.period_s = 10.0;
  run("period 10 s to 50 s", c, 50.0, 50);
}

TEST(Extremes, TablePulseWith50usRise) {
  HeaterConfig c = film_on_substrate();
  c.power.shape = PowerShape::table;
  c.power.table_time_s = {0.0, 1e-3, 1.05e-3, 1.2e-3, 2e-3, 5e-3};
  c.power.table_power_density_W_m3 = {1e8, 1e8, 5e11, 5e11, 1e8, 1e8};
  run("table pulse, 50 us rise", c, 5e-3, 50);
}

}  // namespace
}  // namespace boilcht::heater

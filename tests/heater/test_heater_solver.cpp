// Unit: HeaterSolver behaviour: exact landing, table corners, linear solvers, coupling hooks,
// configuration errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "heater_test_support.hpp"

namespace boilcht::heater {
namespace {

using testing::layer;

HeaterConfig film_on_substrate() {
  HeaterConfig c;
  c.width_m = 1e-3;
  c.cells_x = 6;
  c.layers = {layer("film", 2e-5, 4, 8000, 500, 70, true, 1.2),
              layer("substrate", 5e-4, 8, 3000, 800, 1.5, false, 1.3)};
  c.power.shape = PowerShape::exponential;
  c.power.power_density_W_m3 = 1e9;
  c.power.period_s = 2e-3;
  c.top = testing::face_convection(5e4, 300);
  c.bottom = testing::face_temperature(300);
  c.periodic_sides = true;
  c.solver.rtol = 1e-8;
  c.solver.atol_K = 1e-9;
  return c;
}

TEST(HeaterSolver, AdvanceToLandsExactlyOnTheRequestedTime) {
  HeaterSolver h(film_on_substrate());
  for (double t : {1e-4, 0.3e-3, 0.7e-3, 1.1e-3, 1.1e-3, 2.9e-3, 1e-2 / 3.0}) {
    h.advance_to(t);
    EXPECT_EQ(h.time(), t);  // bit for bit
  }
  EXPECT_THROW(h.advance_to(1e-3), SolverFailure);  // backwards
  EXPECT_LE(h.energy().balance_rel(), testing::kBalanceTolerance);
}

TEST(HeaterSolver, AllFourLinearSolversAgree) {
  HeaterConfig c = film_on_substrate();
  c.top.bc = FaceBc::coupled;  // a 2-D field: cosine flux on the top face
  std::vector<double> flux(c.cells_x);
  for (int i = 0; i < c.cells_x; ++i) flux[i] = 2e4 * std::cos(2 * std::numbers::pi * (i + 0.5) / c.cells_x);
  std::vector<double> reference;
  double rise = 0.0;
  for (LinearSolver s : {LinearSolver::klu, LinearSolver::band, LinearSolver::dense, LinearSolver::spgmr}) {
    c.solver.linear_solver = s;
    HeaterSolver h(c);
    h.set_top_heat_flux(flux);
    testing::run_checking_balance(h, 6e-3, 6);
    testing::print_statistics(s == LinearSolver::klu    ? "klu"
                              : s == LinearSolver::band ? "band"
                              : s == LinearSolver::dense ? "dense"
                                                         : "spgmr",
                              h);
    if (reference.empty()) {
      reference = h.temperature();
      rise = h.max_temperature() - c.initial_temperature_K;
      ASSERT_GT(rise, 1.0);
      continue;
    }
    double err = 0.0;
    for (std::size_t k = 0; k < reference.size(); ++k)
      err = std::max(err, std::abs(h.temperature()[k] - reference[k]));
    EXPECT_LE(err / rise, 1e-6);
  }
}

TEST(HeaterSolver, TableCornersAreStoppedAtAndCounted) {
  HeaterConfig c = film_on_substrate();
  c.power.shape = PowerShape::table;
  c.power.table_time_s = {0.0, 1e-3, 1.05e-3, 2e-3, 3e-3, 5e-3};
  c.power.table_power_density_W_m3 = {0.0, 0.0, 1e10, 2e9, 0.0, 0.0};
  HeaterSolver h(c);
  h.advance_to(0.5e-3);
  EXPECT_EQ(h.statistics().reinits, 0);
  h.advance_to(2e-3);  // corners 1e-3, 1.05e-3 and 2e-3 (the end of this advance)
  EXPECT_EQ(h.statistics().reinits, 3);
  h.advance_to(4e-3);  // corner 3e-3
  EXPECT_EQ(h.statistics().reinits, 4);
  h.advance_to(5e-3);  // the last row is not a corner
  EXPECT_EQ(h.statistics().reinits, 4);
  EXPECT_LE(h.energy().balance_rel(), testing::kBalanceTolerance);
  const double exact = c.width_m * 2e-5 * PowerRamp(c.power).integral(0.0, 5e-3);
  EXPECT_NEAR(h.energy().generated_J_m / exact, 1.0, 1e-7);
  EXPECT_THROW(h.advance_to(5.1e-3), ConfigError);  // beyond the table
}

TEST(HeaterSolver, CoupledTopFaceDefaultsToZeroFluxAndBooksItsEnergyExactly) {
  HeaterConfig c = film_on_substrate();
  c.top.bc = FaceBc::coupled;
  c.bottom.bc = FaceBc::adiabatic;
  c.power.shape = PowerShape::constant;
  HeaterSolver h(c);
  h.advance_to(1e-3);  // zero flux: adiabatic everywhere
  EXPECT_NEAR(h.energy().stored_J_m / h.energy().generated_J_m, 1.0, 1e-7);
  EXPECT_NEAR(h.energy().out_J_m(), 0.0, 1e-12);
  std::vector<double> q(c.cells_x, 0.0);
  for (int i = 0; i < c.cells_x; ++i) q[i] = 1e4 * (i + 1);
  h.set_top_heat_flux(q);
  h.advance_to(1.5e-3);
  const auto e = h.top_energy_last_advance();
  const double dx = c.width_m / c.cells_x;
  for (int i = 0; i < c.cells_x; ++i) EXPECT_DOUBLE_EQ(e[i], q[i] * dx * 0.5e-3);
  EXPECT_EQ(h.statistics().reinits, 1);  // the new flux restarted BDF
  double sum = 0.0;
  for (double v : e) sum += v;
  EXPECT_NEAR(h.energy().out_top_J_m / sum, 1.0, 1e-9);
  EXPECT_LE(h.energy().balance_rel(), testing::kBalanceTolerance);
  // Face temperature: the cell centre minus q d / 2k.
  EXPECT_EQ(h.top_face_temperature().size(), static_cast<std::size_t>(c.cells_x));
  EXPECT_LT(h.top_face_temperature().back(), h.temperature().back());
  EXPECT_NEAR(h.wall_heat_flux_W_m2(), 3.5e4, 1e-6);
  EXPECT_THROW(h.set_top_heat_flux({1.0}), ConfigError);
}

TEST(HeaterSolver, MaxStepBoundsEveryCvodeStep) {
  HeaterConfig c = film_on_substrate();
  HeaterSolver free_steps(c);
  free_steps.advance_to(2e-3);
  c.solver.max_step_s = 2e-5;
  HeaterSolver bounded(c);
  bounded.advance_to(2e-3);
  // 2 ms in steps of at most 20 us: at least 100 steps, and more than without the bound.
  EXPECT_GE(bounded.statistics().steps, 100);
  EXPECT_GT(bounded.statistics().steps, free_steps.statistics().steps);
  EXPECT_LE(bounded.statistics().last_step_s, 2e-5 * (1.0 + 1e-12));
}

TEST(HeaterSolver, RestoredCheckpointRepeatsTheWindowBitForBit) {
  HeaterConfig c = film_on_substrate();
  c.top.bc = FaceBc::coupled;
  HeaterSolver h(c);
  h.advance_to(1e-3);
  const HeaterCheckpoint saved = h.checkpoint();
  std::vector<double> q(c.cells_x, 2e5);
  h.set_top_heat_flux(q);
  h.advance_to(2e-3);
  const std::vector<double> first = h.temperature();
  const double first_out = h.energy().out_top_J_m;
  // A different guess of the window's flux, then back to the saved state and the same flux.
  h.restore(saved);
  EXPECT_EQ(h.time(), 1e-3);
  h.set_top_heat_flux(std::vector<double>(c.cells_x, 9e5));
  h.advance_to(2e-3);
  h.restore(saved);
  h.set_top_heat_flux(q);
  h.advance_to(2e-3);
  EXPECT_EQ(h.temperature(), first);
  EXPECT_EQ(h.energy().out_top_J_m, first_out);
  EXPECT_LE(h.energy().balance_rel(), testing::kBalanceTolerance);
}

TEST(HeaterSolver, BadConfigurationsThrowConfigErrorNamingTheKey) {
  auto expect_error = [](HeaterConfig c, const char* key) {
    try {
      HeaterSolver h(c);
      ADD_FAILURE() << "accepted, expected an error naming " << key;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  HeaterConfig c = film_on_substrate();
  c.width_m = 0.0;
  expect_error(c, "width_m");
  c = film_on_substrate();
  c.cells_x = 0;
  expect_error(c, "cells_x");
  c = film_on_substrate();
  c.layers[1].thickness_m = -1e-3;
  expect_error(c, "thickness_m");
  c = film_on_substrate();
  c.layers[0].cells = 0;
  expect_error(c, "cells");
  c = film_on_substrate();
  c.layers[1].conductivity_W_mK = std::nan("");
  expect_error(c, "conductivity_W_mK");
  c = film_on_substrate();
  c.layers[0].density_kg_m3 = 0.0;
  expect_error(c, "density_kg_m3");
  c = film_on_substrate();
  c.layers.clear();
  expect_error(c, "layers");
  c = film_on_substrate();
  c.bottom.bc = FaceBc::coupled;
  expect_error(c, "heater.bottom");
  c = film_on_substrate();
  c.top.htc_W_m2K = -1.0;
  expect_error(c, "htc_W_m2K");
  c = film_on_substrate();
  c.solver.rtol = 0.0;
  expect_error(c, "rtol");
  c = film_on_substrate();
  c.power.period_s = -1.0;
  expect_error(c, "period_s");
  c = film_on_substrate();
  c.power.shape = PowerShape::table;
  c.power.table_time_s = {1e-3, 2e-3};
  c.power.table_power_density_W_m3 = {1.0, 1.0};
  expect_error(c, "t = 0");
}

}  // namespace
}  // namespace boilcht::heater

namespace boilcht::heater {
namespace {

TEST(HeaterSolver, SolverFailureNamesTheCallAndTheTime) {
  // e^{t / 1 ns} overflows within microseconds: CVODE must fail cleanly, not hang or crash.
  HeaterConfig c = film_on_substrate();
  c.power.period_s = 1e-9;
  HeaterSolver h(c);
  try {
    h.advance_to(1e-5);
    FAIL() << "no failure";
  } catch (const SolverFailure& e) {
    std::printf("[failure] %s (time_s %.3g)\n", e.what(), e.time_s());
    EXPECT_NE(std::string(e.what()).find("CVode"), std::string::npos) << e.what();
    EXPECT_GT(e.time_s(), 0.0);
    EXPECT_LT(e.time_s(), 1e-5);
  }
}

}  // namespace
}  // namespace boilcht::heater

// Conjugate heat transfer through the exchanger, against closed forms:
//  - two semi-infinite bodies in contact (cases/conjugate_contact.toml): the wall jumps to
//    (e_h T_h + e_w T_w)/(e_h + e_w), e = sqrt(k ρ c), and the flux falls as ΔT e_h e_w /
//    ((e_h + e_w) sqrt(π t)) [Carslaw & Jaeger §2.15];
//  - the interface audit: heat out of the heater equals heat into the fluid to 1e-10 for
//    particle spacing / face cell width = 0.3, 1 and 2.7.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coupled_run.hpp"

namespace {

using boilcht::testing::run_scene;

constexpr double steel_k = 16.2, steel_rho = 7900.0, steel_c = 500.0;
// shared/reference/liquid_water_1atm.csv, 300.15 K row (as in the scene).
constexpr double water_k = 0.6097396362519268, water_rho = 996.516958272649, water_c = 4181.038206710754;

TEST(ConjugateContact, WallTemperatureAndFluxFollowTheSemiInfiniteSolution) {
  const auto ts = run_scene("conjugate_contact.toml", {}, "conjugate");
  const double eh = std::sqrt(steel_k * steel_rho * steel_c);
  const double ew = std::sqrt(water_k * water_rho * water_c);
  const double t_wall = (eh * 400.0 + ew * 300.0) / (eh + ew);
  const auto time = ts.column("time_s");
  const auto wall = ts.column("wall_T_mean_K");
  const auto flux = ts.column("wall_heat_flux_W_m2");
  const auto mismatch = ts.column("interface_energy_mismatch_J_m");
  const auto balance = ts.column("energy_balance_rel");
  const auto system = ts.column("system_energy_balance_rel");
  const double end = time.back();
  int checked = 0;
  for (std::size_t k = 1; k < time.size(); ++k) {
    EXPECT_LE(balance[k], 1e-6);
    EXPECT_LE(system[k], 1e-6) << "heater + fluid energy at t = " << time[k];
    EXPECT_LE(std::abs(mismatch[k]), 1e-12);
    if (time[k] < 0.1 * end) continue;
    const double exact_flux = 100.0 * eh * ew / ((eh + ew) * std::sqrt(std::numbers::pi * time[k]));
    EXPECT_LE(std::abs(wall[k] - t_wall) / 100.0, 0.01) << "t = " << time[k];
    EXPECT_LE(std::abs(flux[k] / exact_flux - 1.0), 0.03) << "t = " << time[k];
    if (k + 1 == time.size()) {
      std::printf("[conjugate] t = %.4g s: wall %.4f K (exact %.4f, error %.3g of dT), flux %.5g W/m2 "
                  "(exact %.5g, error %.3g)\n",
                  time[k], wall[k], t_wall, (wall[k] - t_wall) / 100.0, flux[k], exact_flux, flux[k] / exact_flux - 1.0);
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

class NonMatching : public ::testing::TestWithParam<int> {};

TEST_P(NonMatching, MismatchStaysBelow1e10OfTheHeatExchanged) {
  // 10 particles across the 50 um strip: cells_x = 3, 10, 27 give spacing / cell width 0.3, 1, 2.7.
  const int cells = GetParam();
  const auto ts = run_scene("conjugate_contact.toml",
                            {fmt::format("heater.cells_x={}", cells), "run.end_time_s=1e-3", "run.output_interval_s=2.5e-4"},
                            fmt::format("nonmatching{}", cells));
  const auto mismatch = ts.column("interface_energy_mismatch_J_m");
  const auto out = ts.column("energy_out_J_m");
  for (std::size_t k = 1; k < mismatch.size(); ++k) {
    EXPECT_GT(out[k], 0.0);
    EXPECT_LE(std::abs(mismatch[k]), 1e-10 * out[k]) << "row " << k;
  }
  std::printf("[nonmatching] cells_x %d: heat %.6e J/m, mismatch %.3e J/m\n", cells, out.back(), mismatch.back());
}

INSTANTIATE_TEST_SUITE_P(SpacingOverCellWidth, NonMatching, ::testing::Values(3, 10, 27));

TEST(ConjugateContact, SideWallsAndCornerParticlesKeepTheAuditExact) {
  // Not periodic: adiabatic side walls, so the fluid's bottom corner particles lie beyond the
  // heater's ends and are assigned to the end cells (wall_exchanger.hpp).
  const auto ts = run_scene("conjugate_contact.toml",
                            {"heater.sides.bc=\"adiabatic\"", "fluid.periodic_x=false", "heater.cells_x=3",
                             "run.end_time_s=1e-3", "run.output_interval_s=2.5e-4"},
                            "sidewalls");
  const auto mismatch = ts.column("interface_energy_mismatch_J_m");
  const auto out = ts.column("energy_out_J_m");
  const auto system = ts.column("system_energy_balance_rel");
  for (std::size_t k = 1; k < mismatch.size(); ++k) {
    EXPECT_LE(std::abs(mismatch[k]), 1e-10 * out[k]) << "row " << k;
    EXPECT_LE(system[k], 1e-6) << "row " << k;
  }
}

}  // namespace

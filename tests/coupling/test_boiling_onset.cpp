// Onset indicators against the tabulated values of shared/reference (verification.md §6):
// onb_criteria_water_1atm.csv (Davis–Anderson q at ΔT_w = 2 and 10 K) and
// onb_exponential_heating_water_1atm.csv (saturated liquid, δ_t = sqrt(α τ), τ = 1 ms).
#include <gtest/gtest.h>

#include <boilcht/coupling/boiling_onset.hpp>

#include <cmath>

namespace {

using boilcht::coupling::boiling_onset;


constexpr double k_sat = 0.6772008002788759;  // IAPWS-95 liquid at T_sat (sat_water_1atm.csv)

TEST(BoilingOnset, DavisAndersonSuperheatMatchesTheTabulatedFlux) {
  const auto& sat = boilcht::fluid::water::kSaturation1atm;
  for (const auto& [dT, q] : {std::pair{2.0, 20771.6}, std::pair{10.0, 519289.0}}) {
    const auto o = boiling_onset(sat.temperature_K + dT, sat.temperature_K, q, k_sat, sat);
    EXPECT_NEAR(o.davis_anderson_superheat_K, dT, 1e-3 * dT) << dT;
  }
}

TEST(BoilingOnset, SaturatedHsuAndDavisAndersonMatchTheExponentialHeatingTable) {
  // τ = 1 ms: δ_t = 1.29453e-5 m, ΔT_DA = 10.074 K, ΔT_Hsu = 16.1183 K. Choose the flux that gives
  // that δ_t with the liquid at saturation (θ_s = 0): δ = k θ_w / q.
  const auto& sat = boilcht::fluid::water::kSaturation1atm;
  const double delta = 1.29453e-5;
  const double superheat = 5.0;
  const double q = k_sat * superheat / delta;
  const auto o = boiling_onset(sat.temperature_K + superheat, sat.temperature_K, q, k_sat, sat);
  EXPECT_NEAR(o.thermal_layer_m, delta, 1e-12);
  EXPECT_NEAR(o.hsu_superheat_K, 16.1183, 2e-3);
  // The tangency form uses the actual q; at θ_w = 5 K it is sqrt(5 · 10.074).
  EXPECT_NEAR(o.davis_anderson_superheat_K, std::sqrt(superheat * 10.074), 2e-3);
  EXPECT_FALSE(o.hsu_met);
  EXPECT_FALSE(o.davis_anderson_met);
}

TEST(BoilingOnset, SubcoolingRaisesTheHsuSuperheatAndNoFluxMeansNoOnset) {
  const auto& sat = boilcht::fluid::water::kSaturation1atm;
  const double t_sat = sat.temperature_K;
  const auto saturated = boiling_onset(t_sat + 5.0, t_sat, 1e5, k_sat, sat);
  const double q = 1e5 * (5.0 + 73.0) / 5.0;  // same δ_t with 73 K subcooling
  const auto subcooled = boiling_onset(t_sat + 5.0, t_sat - 73.0, q, k_sat, sat);
  EXPECT_NEAR(subcooled.thermal_layer_m, saturated.thermal_layer_m, 1e-15);
  EXPECT_GT(subcooled.hsu_superheat_K, saturated.hsu_superheat_K);
  const auto none = boiling_onset(t_sat + 50.0, 300.0, 0.0, k_sat, sat);
  EXPECT_TRUE(std::isinf(none.thermal_layer_m));
  EXPECT_FALSE(none.hsu_met);
}

}  // namespace

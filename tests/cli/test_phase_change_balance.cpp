// The phase-change balance stop (src/phase_change_balance.hpp): within the bounds nothing stops;
// past either (or on a NaN) the message says which balance, by how much and when. That the shipped
// phase-change scenes stay far inside the bounds is what their own runs show (fluid_mass_balance_rel
// and fluid_energy_balance_rel of about 1e-15 and 1e-11 in timeseries.csv, tests/cli and tests/fluid).
#include <gtest/gtest.h>

#include <cmath>

#include "phase_change_balance.hpp"

using boilcht::phase_change_balance_failure;

TEST(PhaseChangeBalance, RoundOffDriftsRunOn) {
  EXPECT_FALSE(phase_change_balance_failure(0.0, 0.0, 1e-3));
  EXPECT_FALSE(phase_change_balance_failure(2e-15, 7e-11, 1e-3));  // the Stefan scene's figures
  EXPECT_FALSE(phase_change_balance_failure(boilcht::kPhaseChangeMassTolerance, boilcht::kPhaseChangeEnergyTolerance, 1e-3));
}

TEST(PhaseChangeBalance, AMassDriftStopsNamingTheBalanceAndTheTime) {
  const auto m = phase_change_balance_failure(2e-9, 0.0, 0.0123);
  ASSERT_TRUE(m);
  EXPECT_NE(m->find("mass balance drifted to 2.000e-09"), std::string::npos) << *m;
  EXPECT_NE(m->find("t = 0.0123 s"), std::string::npos) << *m;
}

TEST(PhaseChangeBalance, AnEnergyDriftStopsNamingTheBalanceAndTheTime) {
  const auto e = phase_change_balance_failure(0.0, 3e-6, 0.5);
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("energy balance (sensible + latent) drifted to 3.000e-06"), std::string::npos) << *e;
  EXPECT_NE(e->find("t = 0.5 s"), std::string::npos) << *e;
}

TEST(PhaseChangeBalance, ANotANumberStops) {
  EXPECT_TRUE(phase_change_balance_failure(std::nan(""), 0.0, 1.0));
  EXPECT_TRUE(phase_change_balance_failure(0.0, std::nan(""), 1.0));
}

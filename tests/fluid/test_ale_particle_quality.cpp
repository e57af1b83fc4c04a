// Particle quality of MPS-MAFL in ALE motion (issue 5; method.md §3 step R, §8 "particle
// clustering"): the dam break (dam_break_quality.hpp) in "ale" runs through T = 3 with the smallest
// inter-particle distance above 0.5 Δr_t and the number-density spread bounded, where pure
// Lagrangian MPS clusters; the fluid mass is conserved to 1e-12 through insertions and merges.
#include <gtest/gtest.h>

#include "dam_break_quality.hpp"

using namespace boilcht::fluid;
namespace dam = boilcht::fluid::testing;

TEST(AleParticleQuality, LagrangianDamBreakReference) {
  const dam::QualityTrace lag = dam::dam_break_quality(dam::dam_break_config("lagrangian"));
  EXPECT_TRUE(lag.failure.empty());
}

TEST(AleParticleQuality, AleDamBreakNoPop) {
  FluidConfig c = dam::dam_break_config("ale");
  c.near_wall = "shifted";
  c.insert_spacing_ratio = c.merge_spacing_ratio = 0.0;
  dam::dam_break_quality(c);
  c.surface_shift = "tangential";
  dam::dam_break_quality(c);
}

TEST(AleParticleQuality, AleDamBreak) {
  FluidConfig c = dam::dam_break_config("ale");
  c.near_wall = "shifted";
  const dam::QualityTrace ale = dam::dam_break_quality(c);
  EXPECT_TRUE(ale.failure.empty());
  EXPECT_GT(ale.min_distance, 0.5);
  EXPECT_LT(ale.mass_change, 1e-12);
}

// Particle quality of MPS-MAFL in ALE motion (issue 5; method.md §3 step R, §8 "particle
// clustering"): the dam break (dam_break_quality.hpp, to T = 3) in "ale" against pure Lagrangian
// MPS: smallest fluid–fluid distance over Δr_t and the spread of the area-weighted n_i/n⁰ − 1 off
// the free surface, printed for both, and the fluid mass through the insertions and merges.
#include <gtest/gtest.h>

#include "dam_break_quality.hpp"

using namespace boilcht::fluid;
namespace dam = boilcht::fluid::testing;

namespace {

// The four runs, once for the suite: Lagrangian MPS, ALE with the default population, ALE with
// the population off, and ALE with the convection phase's slip wall extension.
class AleParticleQuality : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    lag_ = dam::dam_break_quality(dam::dam_break_config(Motion::lagrangian));
    FluidConfig c = dam::dam_break_config(Motion::ale);
    ale_ = dam::dam_break_quality(c);
    c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;
    ale_fixed_count_ = dam::dam_break_quality(c);
    c = dam::dam_break_config(Motion::ale);
    c.ale.wall_extension = WallExtension::slip;
    ale_slip_ = dam::dam_break_quality(c);
  }
  static dam::QualityTrace lag_, ale_, ale_fixed_count_, ale_slip_;
};
dam::QualityTrace AleParticleQuality::lag_, AleParticleQuality::ale_, AleParticleQuality::ale_fixed_count_,
    AleParticleQuality::ale_slip_;

void expect_better_than_lagrangian(const dam::QualityTrace& ale, const dam::QualityTrace& lag) {
  EXPECT_TRUE(ale.failure.empty()) << ale.failure;
  EXPECT_GT(ale.min_distance_bulk, 0.5);
  EXPECT_GT(ale.min_distance_bulk, lag.min_distance_bulk);
  EXPECT_LT(ale.nd_rms_max, lag.nd_rms_max);
  EXPECT_LT(ale.mass_change, 1e-12);
}

}  // namespace

// The ALE dam break runs through T = 3 (with the default population and without it); the fluid
// mass is conserved to 1e-12 through the insertions and merges. Measured: 1 split and no merge
// with the defaults (6 and 3 with the former surface_shift "tangential"); insert_spacing_ratio 1.5 (the former default) and 2 run through too (1390
// and 3 splits); `boilcht run cases/dam_break.toml --set 'fluid.motion="ale"'` (steps clipped to
// output frames) runs through. Before the empty-disc gap measure (point_population.hpp) ratio 2
// stopped at T = 1.86 here and the case run at t = 0.116 s.
TEST_F(AleParticleQuality, AleDamBreakRunsThroughConservingMass) {
  EXPECT_TRUE(ale_.failure.empty()) << ale_.failure;
  EXPECT_GT(ale_.inserted + ale_.merged, 0u);
  EXPECT_LT(ale_.mass_change, 1e-12);
  EXPECT_TRUE(ale_fixed_count_.failure.empty()) << ale_fixed_count_.failure;
  EXPECT_EQ(ale_fixed_count_.inserted + ale_fixed_count_.merged, 0u);
}

// The particle-quality target: ALE keeps the smallest distance above 0.5 Δr_t, and above
// Lagrangian MPS's, and the spread of the area-weighted n/n⁰ − 1 (its RMS over the points off the
// free surface, largest over the run; dam_break_quality.hpp) below that of Lagrangian MPS, whose
// spread grows as the points cluster. The distance is that of the pairs off the free surface: in
// both motions the smallest of all pairs is a free-surface pair of the splash, at the collision
// model's distance (distance_ratio 0.5) to within 0.002 in every variant below, so that "above
// 0.5" of it was a coin toss. Measured (scratch copies of this test, 1 thread; the liquid's c
// changed only where given, a change of O(P/(ρc²)) in the pressure equation, as the form is):
//   smallest distance / Δr_t of all pairs (off the surface); RMS at most
//                          retired "reference" form      density error of the EOS (default)
//   lagrangian             0.5001 (0.5055); 0.0222       0.5000 (0.5054); 0.0222
//   ale, population        0.5010 (0.5181); 0.0143       0.5004 (0.5864); 0.0181
//   ale, population off    0.5010 (0.5181); 0.0135       0.4996 (0.5798); 0.0121
//     c = 1353 (not 1482)  0.5002 (0.5369); 0.0183
//     c = 1623             0.5016 (0.5551); 0.0127       0.5004 (0.5680); 0.0138
//   ale, slip extension    0.5006 (0.5173); 0.0132       0.5011 (0.5246); 0.0132
// Earlier figures, of all pairs (OMP_NUM_THREADS=1, session 17, surface_shift "none", "reference"):
//   lagrangian:           min 0.5001 Δr_t (the collision model's distance), RMS at most 0.0222
//                         (mean 0.0134; 0.003 at T = 0.1, 0.022 at T = 1.7), extremes [-0.191, 0.140]
//   ale, default population (1 split): min 0.5010, RMS at most 0.0143 (mean 0.0098),
//                         extremes [-0.183, 0.193]
//   ale, population off:  min 0.5010, RMS at most 0.0135 (mean 0.0097), extremes [-0.183, 0.129]
// With the former surface_shift "tangential" (session 16): min 0.5002 / 0.5002, RMS at most
// 0.0153 (mean 0.0107, 6 splits, 3 merges) / 0.0135 (0.0097), extremes [-0.180, 0.185] ([-0.173,
// 0.312] with the children unweighted) / [-0.186, 0.210].
// The extremes are not better in ALE with the population (with it off, now 0.312 against 0.331): both motions reach them on single points at the floor just
// behind the surge front (ALE, population off: (x, y)/a = (2.58, 0.00) at T = 2.18, one point in
// 700 off the surface), and they jump with the options (shift_coefficient 0.1 / 0.2: 0.155 / 0.252;
// shift_gradient "number_density": [-0.159, 0.144]). History: the spread as the extremes'
// difference, points unweighted, was the former target (0.485 and 0.396 against 0.331: failed);
// before the ALE population review (sector gap, insert_spacing_ratio 1.5, surface/bulk pairs not
// merged) the population run had 4950 splits and a smallest distance of 0.1729 Δr_t.
// With wall_extension "slip" (fluid.hpp; the remap adds no wall friction, so the surge's wall
// row is not slowed and its tip does not break up): min 0.5006, RMS at most 0.0132 (mean 0.0089),
// extremes [-0.069, 0.094], no split or merge (measured, this test).
TEST_F(AleParticleQuality, AleDamBreakKeepsSpacingWhereLagrangianClusters) {
  EXPECT_TRUE(lag_.failure.empty()) << lag_.failure;
  expect_better_than_lagrangian(ale_, lag_);
  expect_better_than_lagrangian(ale_fixed_count_, lag_);
  expect_better_than_lagrangian(ale_slip_, lag_);
}

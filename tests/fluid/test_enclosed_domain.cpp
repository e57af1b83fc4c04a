// What follows from the geometry (issue [rest-stability] item 3; free_surface.hpp,
// fills_an_enclosed_domain): a domain with walls or periodicity on every side and fluid filling it
// has no free surface, so the solver detects none and the pressure level is the mean-free one;
// a box with room above its water, or an open top, keeps its free surface. The closed-box set-ups of
// the two-phase tests (static, sessile and Hysing bubbles) no longer switch detection off themselves.
#include <gtest/gtest.h>

#include "boilcht/fluid/fluid.hpp"
#include "hysing_bubble.hpp"
#include "lagrangian/free_surface.hpp"
#include "particles/setup.hpp"
#include "sessile_bubble.hpp"
#include "static_bubble.hpp"
#include "stefan_problem.hpp"

using namespace boilcht::fluid;

namespace {

bool enclosed_and_filled(const FluidConfig& c) { return fills_an_enclosed_domain(c, build_particles(c)); }

// Water filling a closed 16 × 16 box of Δr = 5 mm up to `rows` rows.
FluidConfig box(int rows) {
  FluidConfig c;
  const double dr = 5.0e-3, side = 16 * dr;
  c.domain = {0.0, 0.0, side, side};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.blocks.push_back({{0.0, 0.0, side, rows * dr}, 293.15, 0.0, 0.0});
  c.spacing_m = dr;
  return c;
}

}  // namespace

TEST(EnclosedDomain, TheClosedTwoPhaseBoxesAreFilled) {
  namespace t = boilcht::fluid::testing;
  EXPECT_TRUE(enclosed_and_filled(t::static_bubble_config(1603.5, 10, Compatibility::mean_free)));
  EXPECT_TRUE(enclosed_and_filled(t::sessile_bubble_config(water::kSaturation1atm.vapour.density_kg_m3, 45.0,
                                                           t::kSessileRadius_m / 10)));
  EXPECT_TRUE(enclosed_and_filled(t::hysing_bubble(1, 40)));
  EXPECT_TRUE(enclosed_and_filled(box(16)));
}

TEST(EnclosedDomain, RoomAboveTheWaterOrAnOpenTopKeepsTheFreeSurface) {
  EXPECT_FALSE(enclosed_and_filled(box(15)));  // one row short of full
  FluidConfig open = box(16);
  open.top.present = false;
  EXPECT_FALSE(enclosed_and_filled(open));
  FluidConfig stefan = boilcht::fluid::testing::StefanVapourLayer(10.0).config(2.0e-5, 8, 5, 8, 3);
  EXPECT_FALSE(enclosed_and_filled(stefan));  // periodic in x, open top
}

// The solver acts on it: the full box has no free-surface particle although detection is on by
// default; the box one row short has its top row on the surface.
TEST(EnclosedDomain, TheSolverDetectsNoSurfaceInAFullBoxAndTheTopRowOtherwise) {
  FluidConfig full = box(16), short_one = box(15);
  full.threads = short_one.threads = 1;
  FluidSolver a(full), b(short_one);
  a.step(a.max_dt());
  b.step(b.max_dt());
  EXPECT_EQ(a.last_step().free_surface_particles, 0u);
  EXPECT_GE(b.last_step().free_surface_particles, 16u);
}

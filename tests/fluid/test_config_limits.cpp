// The fluid's key intervals (config_limits.hpp), which the solver's validate() and the scene
// loader share: open and closed ends, NaN refused, and the text their messages quote.
#include <gtest/gtest.h>

#include <cmath>

#include "boilcht/fluid/fluid.hpp"

using namespace boilcht::fluid;

TEST(ConfigLimits, IntervalEndsAndText) {
  EXPECT_TRUE(limits::courant.contains(1.0));    // (0, 1]
  EXPECT_FALSE(limits::courant.contains(0.0));
  EXPECT_TRUE(limits::surface_beta.contains(0.5));  // [0.5, 1)
  EXPECT_FALSE(limits::surface_beta.contains(1.0));
  EXPECT_FALSE(limits::positive.contains(std::nan("")));
  EXPECT_FALSE(limits::positive.contains(-1e-300));
  EXPECT_EQ(limits::courant.text(), "(0, 1]");
  EXPECT_EQ(limits::kernel_radius_ratio.text(), "[1.5, 5]");
  EXPECT_EQ(limits::positive.text(), "> 0");
}

// The solver refuses what the scene loader refuses, with the key and the interval in the message.
TEST(ConfigLimits, SolverRefusesAValueOutsideTheSharedInterval) {
  FluidConfig c;
  c.domain = {0.0, 0.0, 0.01, 0.01};
  c.bottom.present = true;
  c.blocks.push_back({{0.0, 0.0, 0.01, 0.005}, 293.15, 0.0, 0.0});
  c.re_laplacian = 6.0;  // the former library accepted (1, 10), the scene [1.5, 5]
  try {
    FluidSolver s(c);
    ADD_FAILURE() << "re_laplacian = 6 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("re_laplacian must lie in [1.5, 5]"), std::string::npos) << e.what();
  }
}

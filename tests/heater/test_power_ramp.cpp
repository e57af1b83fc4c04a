// Unit: power shapes, their exact integrals, table corners and range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "boilcht/heater/heater.hpp"

namespace boilcht::heater {
namespace {

// Composite Simpson rule as an independent check of PowerRamp::integral.
double simpson(const PowerRamp& p, double a, double b, int n = 2000) {
  const double h = (b - a) / n;
  double s = p.power_density(a) + p.power_density(b);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * p.power_density(a + k * h);
  return s * h / 3.0;
}

TEST(PowerRamp, IntegralsMatchTheClosedForms) {
  PowerConfig c;
  c.power_density_W_m3 = 2e9;
  c.shape = PowerShape::constant;
  EXPECT_NEAR(PowerRamp(c).integral(0.1, 0.4), 2e9 * 0.3, 1e-6);
  c.shape = PowerShape::linear;
  c.ramp_rate_W_m3_s = 5e10;
  EXPECT_NEAR(PowerRamp(c).integral(0.1, 0.4), 2e9 * 0.3 + 0.5 * 5e10 * (0.16 - 0.01), 1e-5);
  c.shape = PowerShape::exponential;
  c.period_s = 5e-3;
  const PowerRamp e(c);
  const double exact = 2e9 * 5e-3 * (std::exp(0.02 / 5e-3) - std::exp(0.001 / 5e-3));
  EXPECT_NEAR(e.integral(0.001, 0.02) / exact, 1.0, 1e-14);
  EXPECT_NEAR(simpson(e, 0.001, 0.02) / exact, 1.0, 1e-10);
}

TEST(PowerRamp, TableInterpolatesIntegratesAndListsCorners) {
  PowerConfig c;
  c.shape = PowerShape::table;
  c.table_time_s = {0.0, 1e-3, 1.05e-3, 2e-3, 4e-3};
  c.table_power_density_W_m3 = {0.0, 0.0, 1e10, 1e9, 0.0};
  const PowerRamp p(c);
  EXPECT_NEAR(p.power_density(1.025e-3), 5e9, 1e-12 * 5e9);
  EXPECT_DOUBLE_EQ(p.power_density(4e-3), 0.0);
  const double exact = 0.5 * 1e10 * 5e-5 + 0.5 * (1e10 + 1e9) * 0.95e-3 + 0.5 * 1e9 * 2e-3;
  EXPECT_NEAR(p.integral(0.0, 4e-3) / exact, 1.0, 1e-13);
  EXPECT_NEAR(p.integral(0.5e-3, 1.5e-3) / simpson(p, 0.5e-3, 1.5e-3, 20000), 1.0, 1e-4);
  EXPECT_EQ(p.corners(0.0, 4e-3), (std::vector<double>{1e-3, 1.05e-3, 2e-3}));
  EXPECT_EQ(p.corners(1e-3, 2e-3), (std::vector<double>{1.05e-3, 2e-3}));  // (t0, t1]
  EXPECT_TRUE(p.corners(2e-3, 3e-3).empty());
}

TEST(PowerRamp, OutOfRangeTableTimeThrows) {
  PowerConfig c;
  c.shape = PowerShape::table;
  c.table_time_s = {0.0, 1.0};
  c.table_power_density_W_m3 = {1.0, 2.0};
  const PowerRamp p(c);
  EXPECT_THROW(p.power_density(1.0 + 1e-9), ConfigError);
  EXPECT_THROW(p.power_density(-1e-9), ConfigError);
  EXPECT_THROW(p.integral(0.5, 2.0), ConfigError);
}

// A hold (max_power_density_W_m3): the ramp reaches the level at t_h and stays there, t_h is a
// corner in (t0, t1] (dq/dt jumps), and only a rising linear or exponential ramp takes one.
TEST(PowerRamp, HoldStopsTheRampAndIsACorner) {
  PowerConfig c;
  c.shape = PowerShape::exponential;
  c.power_density_W_m3 = 1e9;
  c.period_s = 1e-3;
  c.max_power_density_W_m3 = 8e9;
  const PowerRamp e(c);
  const double th = 1e-3 * std::log(8.0);
  EXPECT_NEAR(e.hold_time_s(), th, 1e-18);
  EXPECT_NEAR(e.power_density(0.5 * th) / (1e9 * std::exp(0.5 * th / 1e-3)), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(e.power_density(th), 8e9);
  EXPECT_DOUBLE_EQ(e.power_density(10.0 * th), 8e9);
  EXPECT_NEAR(e.integral(0.0, 3.0 * th) / simpson(e, 0.0, 3.0 * th, 200000), 1.0, 1e-6);
  EXPECT_EQ(e.corners(0.0, th), (std::vector<double>{th}));
  EXPECT_TRUE(e.corners(th, 2.0 * th).empty());
  c.shape = PowerShape::linear;
  c.ramp_rate_W_m3_s = 7e12;
  EXPECT_NEAR(PowerRamp(c).hold_time_s(), 1e-3, 1e-15);
  c.ramp_rate_W_m3_s = -1e12;  // falling
  EXPECT_THROW(PowerRamp{c}, ConfigError);
  c.ramp_rate_W_m3_s = 7e12;
  c.max_power_density_W_m3 = 0.5e9;  // below the start
  EXPECT_THROW(PowerRamp{c}, ConfigError);
  c.max_power_density_W_m3 = 8e9;
  c.shape = PowerShape::constant;
  EXPECT_THROW(PowerRamp{c}, ConfigError);
  PowerConfig t;
  t.shape = PowerShape::table;
  t.table_time_s = {0.0, 1.0};
  t.table_power_density_W_m3 = {1.0, 2.0};
  t.max_power_density_W_m3 = 3.0;
  EXPECT_THROW(PowerRamp{t}, ConfigError);
  t.max_power_density_W_m3 = 0.0;
  EXPECT_EQ(PowerRamp(t).hold_time_s(), std::numeric_limits<double>::infinity());
}

TEST(PowerRamp, BadConfigurationsThrowConfigError) {
  PowerConfig c;
  c.shape = PowerShape::exponential;
  c.power_density_W_m3 = 1e9;
  c.period_s = 0.0;
  EXPECT_THROW(PowerRamp{c}, ConfigError);
  c.period_s = std::nan("");
  EXPECT_THROW(PowerRamp{c}, ConfigError);
  c.period_s = 1.0;
  c.power_density_W_m3 = -1.0;
  EXPECT_THROW(PowerRamp{c}, ConfigError);
  PowerConfig t;
  t.shape = PowerShape::table;
  t.table_time_s = {0.0, 1.0, 1.0};
  t.table_power_density_W_m3 = {1.0, 2.0, 3.0};
  try {
    PowerRamp{t};
    FAIL() << "non-increasing table accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
  }
  t.table_time_s = {0.0};
  t.table_power_density_W_m3 = {1.0};
  EXPECT_THROW(PowerRamp{t}, ConfigError);
  t.table_time_s = {0.0, 1.0};
  EXPECT_THROW(PowerRamp{t}, ConfigError);  // sizes differ
}

}  // namespace
}  // namespace boilcht::heater

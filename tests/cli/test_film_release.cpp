// Film boiling's bubble releases (src/film_release.hpp) on synthetic series and clouds: a release
// is a fall of the wall's vapour area by more than a fifth between two rows; the cycle mean takes
// the heat between the first and the last release; the wall's vapour is what the wall's first
// row reaches through touching vapour, across the periodic sides.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "film_release.hpp"

namespace {

using namespace boilcht;

constexpr double period = 0.05, dt = 1e-3, width = 0.0157, q0 = 5e4;

// A film that grows linearly from A0 to 2 A0 over each period and loses half of it when a bubble
// leaves at t = (k + 0.3) P, with a ±3 % ripple; a wall flux q0 (1 + 0.5 sin(2π t/P)) in phase
// with the cycle, so that only whole cycles average to q0.
struct Series {
  std::vector<double> t, area, heat;
};
// Q(t) = W ∫₀ᵗ q dt of that flux.
Series sawtooth(double end_s, double ripple) {
  Series s;
  const double a0 = 1e-5;
  for (int k = 0; k * dt <= end_s + 1e-12; ++k) {
    const double t = k * dt;
    const double phase = std::fmod(t / period + 0.7 + 1e-9, 1.0);  // releases where phase wraps
    s.t.push_back(t);
    s.area.push_back(a0 * (1.0 + phase) * (1.0 + ripple * std::sin(7.3 * k)));
    s.heat.push_back(width * q0 * (t - 0.5 * period / (2.0 * std::numbers::pi) * (std::cos(2.0 * std::numbers::pi * t / period) - 1.0)));
  }
  return s;
}

TEST(FilmRelease, FindsEachReleaseOfASawtoothWithRipple) {
  const Series s = sawtooth(0.29, 0.03);
  const std::vector<double> r = bubble_release_times(s.t, s.area);
  ASSERT_EQ(r.size(), 6u);  // 0.015, 0.065, ..., 0.265 (5.8 periods in all)
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], 0.015 + k * period, 0.5 * dt) << k;
}

TEST(FilmRelease, CycleMeanIsTheFluxOverWholeCycles) {
  const Series s = sawtooth(0.29, 0.03);
  const std::vector<double> r = bubble_release_times(s.t, s.area);
  const auto a = release_cycle_average(s.t, s.heat, s.area, r, width);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->cycles, 5);
  EXPECT_NEAR(a->start_s, 0.015, 0.5 * dt);
  EXPECT_NEAR(a->end_s, 0.265, 0.5 * dt);
  EXPECT_NEAR(a->period_s, period, 1e-9);
  // The in-phase ripple of the flux cancels over whole cycles only: 1e-9, where the whole run's
  // mean is off by its last part cycle.
  EXPECT_NEAR(a->wall_heat_flux_W_m2 / q0, 1.0, 1e-9);
  EXPECT_GT(std::abs(s.heat.back() / (width * s.t.back()) / q0 - 1.0), 1e-3);
  // The vapour's mean over a cycle of the sawtooth, A0 (1 + ½), within the ripple's share.
  EXPECT_NEAR(a->vapour_area_m2 / 1.5e-5, 1.0, 0.01);
}

TEST(FilmRelease, NoReleaseWithoutAFallOfAFifth) {
  // A growing film that dips by 15 % every other row (particles joining and leaving the front).
  std::vector<double> t, growing;
  for (int k = 0; k <= 300; ++k) {
    t.push_back(k * dt);
    growing.push_back(1e-5 * (1.0 + k * dt) * (k % 2 ? 0.85 : 1.0));
  }
  EXPECT_TRUE(bubble_release_times(t, growing).empty());
  // One fall of 42 %: one release, at the later row; no whole cycle, so no cycle mean.
  const std::vector<double> rows = {0.0, 1.0, 2.0, 3.0}, one = {1e-5, 1.2e-5, 0.7e-5, 0.75e-5};
  EXPECT_EQ(bubble_release_times(rows, one), std::vector<double>{2.0});
  EXPECT_FALSE(release_cycle_average(rows, one, one, std::vector<double>{2.0}, width));
  EXPECT_THROW(bubble_release_times(rows, std::vector<double>(3)), std::invalid_argument);
}

// A cloud of 10 columns: a film of 2 rows on the wall, a chimney of vapour up column 0 to row 4,
// a vapour particle at (9, 4) that touches the chimney only across the periodic side, and a bubble
// of 2 × 2 that has left (a liquid row between it and the rest).
TEST(FilmRelease, WallVapourIsWhatTheWallsRowReaches) {
  const double dr = 1e-4;
  const boilcht::fluid::Rect d{0.0, 0.0, 10 * dr, 20 * dr};
  boilcht::fluid::ParticleSet p;
  const auto add = [&](int i, int j, bool vapour) {
    const std::size_t k = p.size();
    p.resize(k + 1);
    p.x[k] = (i + 0.5) * dr;
    p.y[k] = (j + 0.5) * dr;
    p.kind[k] = boilcht::fluid::Kind::fluid;
    p.phase[k] = vapour ? boilcht::fluid::Phase::vapour : boilcht::fluid::Phase::liquid;
    p.spacing[k] = dr;
  };
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 9; ++j) {
      const bool film = j < 2, chimney = i == 0 && j < 5, across = i == 9 && j == 4;
      const bool bubble = (i == 4 || i == 5) && (j == 6 || j == 7);
      add(i, j, film || chimney || across || bubble);
    }
  const double area = dr * dr;
  EXPECT_NEAR(wall_vapour_area_m2(p, d, true), 24 * area, 1e-9 * area);
  EXPECT_NEAR(wall_vapour_area_m2(p, d, false), 23 * area, 1e-9 * area);
  // Without the film's first row nothing is joined to the wall.
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.y[k] < dr) p.phase[k] = boilcht::fluid::Phase::liquid;
  EXPECT_EQ(wall_vapour_area_m2(p, d, true), 0.0);
}

}  // namespace

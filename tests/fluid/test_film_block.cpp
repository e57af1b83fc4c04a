// The seed's initial vapour film (eq. 15, FluidBlock::Shape::film): y_s = y_c + ε[cos(2πx/L) +
// sin(πx/L)] across the domain. Its particles' area converges to ∫₀ᴸ y_s dx = L (y_c + 2ε/π) on
// the lattice and lies within half a row per column of it on the graded cloud of the film-boiling
// scenes, every vapour particle below y_s and every liquid one above.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "boilcht/fluid/fluid.hpp"

using namespace boilcht::fluid;

namespace {

// The film-boiling set-up (cases/film_boiling_300K.toml) on a domain of nx columns of dr, 3 mm tall.
FluidConfig film_over_pool(double dr, double width, double y_c, double amplitude) {
  FluidConfig c;
  c.domain = {0.0, 0.0, width, 3.0e-3};
  c.periodic_x = true;
  c.bottom.present = true;
  c.spacing_m = dr;
  FluidBlock film;
  film.shape = FluidBlock::Shape::film;
  film.phase = Phase::vapour;
  film.film_height_m = y_c;
  film.film_amplitude_m = amplitude;
  film.temperature_K = 523.0;
  c.blocks.push_back(film);
  FluidBlock pool;
  pool.region = c.domain;
  pool.temperature_K = 373.124;
  c.blocks.push_back(pool);
  return c;
}

struct FilmCloud {
  double vapour_area_m2 = 0.0;
  double worst_straddle_m = 0.0;  // largest distance of a particle on the wrong side of y_s (vapour above, liquid below)
  double coarsest_vapour_m = 0.0;  // the film's thickest row
};

FilmCloud measure(const FluidConfig& c) {
  const FluidSolver s(c);
  const ParticleSet& p = s.particles();
  FilmCloud f;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const double above = p.y[i] - film_surface_y(c.blocks[0], c.domain, p.x[i]);
    if (p.phase[i] == Phase::vapour) {
      f.vapour_area_m2 += p.spacing[i] * p.spacing[i];
      f.coarsest_vapour_m = std::max(f.coarsest_vapour_m, p.spacing[i]);
      f.worst_straddle_m = std::max(f.worst_straddle_m, above);
    } else {
      f.worst_straddle_m = std::max(f.worst_straddle_m, -above);
    }
  }
  return f;
}

constexpr double y_c = 0.6e-3, amplitude = 0.18e-3, width = 15.7e-3;

TEST(FilmBlock, SurfaceIsTheSeedsEquation15) {
  FluidBlock film;
  film.film_height_m = y_c;
  film.film_amplitude_m = amplitude;
  const Rect d{0.0, 0.0, width, 3e-3};
  EXPECT_DOUBLE_EQ(film_surface_y(film, d, 0.0), y_c + amplitude);        // cos 0 + sin 0 = 1
  EXPECT_NEAR(film_surface_y(film, d, width / 2), y_c, 1e-18);             // cos π + sin π/2 = 0
  const double top = width * std::asin(0.25) / std::numbers::pi;  // sin(πx/L) = 1/4: the bracket's 9/8
  EXPECT_NEAR(film_surface_y(film, d, top), y_c + 1.125 * amplitude, 1e-15);
  EXPECT_LT(film_surface_y(film, d, top * 0.99), y_c + 1.125 * amplitude);
  EXPECT_LT(film_surface_y(film, d, top * 1.01), y_c + 1.125 * amplitude);
  EXPECT_NEAR(film_area_m2(film, d), width * (y_c + 2.0 * amplitude / std::numbers::pi), 1e-20);
}

// The lattice samples the curve column by column: the area error is at most half a row per
// column (L Δr/2, a bound that shrinks with Δr); the columns' roundings largely cancel, so the
// error is far below it and not monotone (measured 8.1e-5 / 5.3e-4 / 3.0e-5 / 2.3e-4 of the area
// at 0.1 / 0.05 / 0.025 / 0.0125 mm against the bound's 7.0 / 3.5 / 1.7 / 0.87 %); no particle
// lies on the wrong side of y_s.
TEST(FilmBlock, AreaConvergesToTheIntegralOnTheLattice) {
  const double exact = width * (y_c + 2.0 * amplitude / std::numbers::pi);
  for (const double dr : {1.0e-4, 5.0e-5, 2.5e-5, 1.25e-5}) {
    const FilmCloud f = measure(film_over_pool(dr, width, y_c, amplitude));
    const double error = std::abs(f.vapour_area_m2 / exact - 1.0);
    std::printf("[film block] lattice dr = %.4g mm: vapour area %.6e m2, exact %.6e, error %.3e\n", dr * 1e3,
                f.vapour_area_m2, exact, error);
    EXPECT_LT(std::abs(f.vapour_area_m2 - exact), 0.5 * width * dr) << dr;
    EXPECT_LT(error, 1e-3) << dr;
    EXPECT_LE(f.worst_straddle_m, 0.0) << dr;
  }
}

// On the film-boiling scenes' graded cloud (Δr_min at the wall, growth 1.05, to 4 Δr_min): the
// rows are 0.128–0.134 mm thick where the surface lies at Δr_min = 0.1 mm, so half a row per column
// again bounds it (measured +0.76 % / +0.52 % at Δr_min = 0.1 / 0.05 mm: the rows' x positions
// differ from row to row, so the roundings cancel less than on the lattice).
TEST(FilmBlock, AreaOnTheGradedCloudWithinHalfARow) {
  const double exact = width * (y_c + 2.0 * amplitude / std::numbers::pi);
  for (const double dr : {1.0e-4, 5.0e-5}) {
    FluidConfig c = film_over_pool(dr, width, y_c, amplitude);
    c.spacing_field.kind = SpacingLayout::graded;
    c.spacing_field.wall = GradedFrom::bottom;
    c.spacing_field.spacing_max_m = 4.0 * dr;
    c.spacing_field.growth_ratio = 1.05;
    const FilmCloud f = measure(c);
    const double row = f.coarsest_vapour_m;
    std::printf("[film block] graded dr_min = %.4g mm: vapour area %.6e m2, exact %.6e, error %.3e (row at the film "
                "%.4g mm)\n", dr * 1e3, f.vapour_area_m2, exact, f.vapour_area_m2 / exact - 1.0, row * 1e3);
    EXPECT_LT(std::abs(f.vapour_area_m2 - exact), 0.5 * width * row) << dr;
    EXPECT_LE(f.worst_straddle_m, 0.0) << dr;
  }
}

TEST(FilmBlock, RefusesASurfaceOutsideTheDomain) {
  EXPECT_THROW(FluidSolver(film_over_pool(1e-4, width, -1e-4, 0.0)), ConfigError);
  EXPECT_THROW(FluidSolver(film_over_pool(1e-4, width, 1e-4, -1e-4)), ConfigError);  // dips below the bottom
  EXPECT_THROW(FluidSolver(film_over_pool(1e-4, width, 2.5e-3, 1e-3)), ConfigError);  // out through the top
}

}  // namespace

// Solid (wall and dummy) particles take the fluid partner's conductivity and viscosity in each
// pair ([phase-change] item 0): built with the liquid's properties, a wall next to vapour used to
// conduct through the harmonic mean of k_v and k_l, about 2 k_v, and biased every film-boiling flux;
// the viscous term the same (Couette flow below).
// Verified on steady conduction across a film of saturated steam between two walls at prescribed
// temperatures (periodic in x, no gravity): the flux must be k_v ΔT/H, H the distance between the
// wall surfaces (the domain's height), at every film thickness in particles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "boilcht/fluid/fluid.hpp"
#include "periodic_channel.hpp"

using namespace boilcht::fluid;

namespace {

struct FilmFlux {
  double bottom_W_m2, top_W_m2, exact_W_m2;
};

// A film of saturated steam, `rows` particles of 0.1 mm between two walls (periodic in x, no
// gravity, one thread).
FluidConfig vapour_channel(int rows) {
  FluidConfig c = boilcht::fluid::testing::periodic_channel(1.0e-4, 8, rows);
  c.blocks.front().phase = Phase::vapour;
  c.blocks.front().temperature_K = water::kSaturation1atm.temperature_K;
  c.free_surface.detect = false;
  c.threads = 1;
  return c;
}

// The solver of `c` with each fluid particle's field set by f(particles, i) from the built cloud.
template <class F>
FluidSolver started(const FluidConfig& c, F&& f) {
  FluidSolver s(c);
  FluidCheckpoint cp = s.checkpoint();
  for (std::size_t i = 0; i < cp.particles.size(); ++i)
    if (cp.particles.kind[i] == Kind::fluid) f(cp.particles, i);
  s.restore(cp);
  return s;
}

// A vapour film of `rows` particles between a bottom wall at T_sat + 10 K and a top wall at T_sat,
// started from the linear profile and run for two diffusion times H²/α; the flux from each wall's
// booked heat over the second of them.
FilmFlux vapour_film_flux(int rows) {
  const double t_cold = water::kSaturation1atm.temperature_K, t_hot = t_cold + 10.0;
  FluidConfig c = vapour_channel(rows);
  c.bottom.thermal = c.top.thermal = WallThermal::temperature;
  c.bottom.temperature_K = t_hot;
  c.top.temperature_K = t_cold;
  const double h = c.domain.y_max - c.domain.y_min;
  FluidSolver s = started(c, [&](ParticleSet& p, std::size_t i) { p.temperature[i] = t_hot - (t_hot - t_cold) * p.y[i] / h; });
  const PhaseProperties& v = c.vapour;
  const double tau = h * h * v.density_kg_m3 * v.specific_heat_J_kgK / v.conductivity_W_mK;
  while (s.time_s() < tau) s.step(std::min(s.max_dt(), tau - s.time_s() + 1e-15));
  s.reset_wall_heat();
  const double t1 = s.time_s();
  while (s.time_s() < 2.0 * tau) s.step(std::min(s.max_dt(), 2.0 * tau - s.time_s() + 1e-15));
  double bottom = 0.0, top = 0.0;
  const ParticleSet& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.side[i] == Side::bottom) bottom += s.wall_heat_J_m()[i];
    if (p.side[i] == Side::top) top += s.wall_heat_J_m()[i];
  }
  const double area_time = (c.domain.x_max - c.domain.x_min) * (s.time_s() - t1);
  return {bottom / area_time, -top / area_time, v.conductivity_W_mK * (t_hot - t_cold) / h};
}

}  // namespace

// Measured before the fix: q/(k_v ΔT/H) = 1.2570 / 1.1140 / 1.0539 at 4 / 8 / 16 Δr (the walls'
// liquid conductivity entering the harmonic mean); after it 0.9999 / 1.0000 / 1.0000. The lattice
// Laplacian with the Morris mirror is exact for a linear profile, so the tolerance is 1e-3.
TEST(WallConduction, SteadyFluxAcrossAVapourFilmIsTheVapoursConduction) {
  for (const int rows : {4, 8, 16}) {
    const FilmFlux f = vapour_film_flux(rows);
    std::printf("vapour film of %2d rows: q_bottom / (k_v dT/H) = %.5f, q_top / (k_v dT/H) = %.5f\n", rows,
                f.bottom_W_m2 / f.exact_W_m2, f.top_W_m2 / f.exact_W_m2);
    EXPECT_NEAR(f.bottom_W_m2 / f.exact_W_m2, 1.0, 1e-3) << rows;
    EXPECT_NEAR(f.top_W_m2 / f.exact_W_m2, 1.0, 1e-3) << rows;
  }
}

namespace {

// Couette flow of saturated steam, `rows` particles between a resting bottom wall and a top wall
// moving at U (periodic in x, no gravity), started from the linear profile u = U y/H and run for
// two viscous times H²/ν: the largest departure of a particle's velocity from U y/H, over U.
double vapour_couette_error(int rows) {
  const double speed = 0.01;
  FluidConfig c = vapour_channel(rows);
  c.top.tangential_velocity_m_s = speed;
  const double h = c.domain.y_max - c.domain.y_min;
  FluidSolver s = started(c, [&](ParticleSet& p, std::size_t i) { p.u[i] = speed * p.y[i] / h; });
  const double tau = h * h * c.vapour.density_kg_m3 / c.vapour.viscosity_Pa_s;
  while (s.time_s() < 2.0 * tau) s.step(std::min(s.max_dt(), 2.0 * tau - s.time_s() + 1e-15));
  double worst = 0.0;
  const ParticleSet& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) worst = std::max(worst, std::abs(p.u[i] - speed * p.y[i] / h) / speed);
  return worst;
}

}  // namespace

// The viscous half: with the walls' liquid viscosity in the harmonic mean (≈ 2 μ_v next to them)
// the profile bent at the walls: largest departure 5.6e-2 / 4.1e-2 of U at 4 / 8 rows (measured as
// a temporary change); with the vapour's μ at the walls 3.4e-3 / 9.6e-4, falling at second order
// (the particles' own motion in the shear; the temperature's linear profile above is exact). The
// bound separates the two by a factor of ten; the second asserts that it falls with resolution.
TEST(WallConduction, VapourCouetteFlowKeepsTheLinearProfile) {
  const double coarse = vapour_couette_error(4), fine = vapour_couette_error(8);
  std::printf("vapour Couette flow: largest |u - U y/H| / U = %.2e (4 rows), %.2e (8 rows)\n", coarse, fine);
  EXPECT_LT(coarse, 5e-3);
  EXPECT_LT(fine, 0.5 * coarse);
}

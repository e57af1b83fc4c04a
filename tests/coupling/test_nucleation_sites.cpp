// Nucleation sites (issue #24): activation against each criterion on a prescribed wall, the
// seed bubble placed once while it stays, and a site that activates again after its bubble
// collapsed or departed. The Hsu and Davis–Anderson bounds are checked against their closed
// forms in saturated liquid: ΔT_DA = sqrt(8 σ T_sat q / (k_l ρ_v h_fg)), and with θ_s = 0,
// δ_t = k_l ΔT / q, Hsu's ΔT = A gives ΔT_Hsu = sqrt(12.8 σ T_sat q / (k_l ρ_v h_fg)).
#include <gtest/gtest.h>

#include <cmath>

#include "boilcht/coupling/nucleation_sites.hpp"

using namespace boilcht;
using boilcht::coupling::NucleationCriterion;
using boilcht::coupling::SiteEvent;

namespace {

constexpr double kRadius = 50.0e-6;

// Saturated water over a bottom wall at T_sat + superheat_K, Δr = R/10, one site in the middle.
fluid::FluidConfig pool(double superheat_K) {
  const fluid::water::Saturation& sat = fluid::water::kSaturation1atm;
  fluid::FluidConfig c;
  c.spacing_m = kRadius / 10.0;
  c.domain = {0.0, 0.0, 8.0 * kRadius, 5.0 * kRadius};
  c.bottom.present = c.left.present = c.right.present = true;
  c.bottom.thermal = fluid::WallThermal::temperature;
  c.bottom.temperature_K = sat.temperature_K + superheat_K;
  c.gravity_y_m_s2 = 0.0;
  c.liquid = sat.liquid;
  c.vapour = sat.vapour;
  c.threads = 1;
  c.phase_change.enabled = true;
  fluid::FluidBlock water;
  water.region = {0.0, 0.0, c.domain.x_max, 4.0 * kRadius};
  water.temperature_K = sat.temperature_K;
  c.blocks.push_back(water);
  return c;
}

coupling::NucleationConfig one_site(NucleationCriterion criterion) {
  coupling::NucleationConfig n;
  n.criterion = criterion;
  n.sites_x_m = {4.0 * kRadius};
  return n;
}

double closed_form(double coefficient, double q) {
  const fluid::water::Saturation& s = fluid::water::kSaturation1atm;
  return std::sqrt(coefficient * s.surface_tension_N_m * s.temperature_K * q /
                   (s.liquid.conductivity_W_mK * s.vapour.density_kg_m3 * s.latent_heat_J_kg));
}

}  // namespace

TEST(NucleationSites, EachCriterionOnAPrescribedWall) {
  const fluid::water::Saturation& sat = fluid::water::kSaturation1atm;
  const fluid::FluidConfig c = pool(10.0);
  const fluid::FluidSolver f(c);
  const double q = 1.0e6;
  const double da = closed_form(8.0, q), hsu = closed_form(12.8, q);
  const auto met = [&](NucleationCriterion criterion, double superheat, double t = 0.0) {
    coupling::NucleationConfig n = one_site(criterion);
    n.superheat_K = 5.0;
    n.time_s = 1.0e-3;
    const coupling::NucleationSites sites(n, c, f, sat.temperature_K, sat);
    return sites.criterion_met(t, {sat.temperature_K + superheat, q});
  };
  EXPECT_FALSE(met(NucleationCriterion::davis_anderson_1966, 0.999 * da));
  EXPECT_TRUE(met(NucleationCriterion::davis_anderson_1966, 1.001 * da));
  EXPECT_FALSE(met(NucleationCriterion::hsu_1962, 0.999 * hsu));
  EXPECT_TRUE(met(NucleationCriterion::hsu_1962, 1.001 * hsu));
  EXPECT_FALSE(met(NucleationCriterion::superheat, 4.99));
  EXPECT_TRUE(met(NucleationCriterion::superheat, 5.0));
  EXPECT_FALSE(met(NucleationCriterion::time, 100.0, 0.999e-3));
  EXPECT_TRUE(met(NucleationCriterion::time, 0.0, 1.0e-3));
}

// The site's local wall in a fluid-only scene is the prescribed wall temperature, and its flux
// the heat its wall columns gave over the step.
TEST(NucleationSites, LocalWallOfAFluidOnlyScene) {
  const fluid::water::Saturation& sat = fluid::water::kSaturation1atm;
  const fluid::FluidConfig c = pool(10.0);
  fluid::FluidSolver f(c);
  const coupling::NucleationSites sites(one_site(NucleationCriterion::superheat), c, f, sat.temperature_K, sat);
  const double dt = f.max_dt();
  f.step(dt);
  const coupling::SiteWall w = sites.wall_at(0, f, dt);
  EXPECT_DOUBLE_EQ(w.temperature_K, sat.temperature_K + 10.0);
  // Conduction into saturated water from a wall 10 K hotter: positive, and below the flux of
  // the first step's one-spacing gradient k ΔT / (Δr/2).
  EXPECT_GT(w.heat_flux_W_m2, 0.0);
  EXPECT_LT(w.heat_flux_W_m2, sat.liquid.conductivity_W_mK * 10.0 / (0.5 * c.spacing_m));
}

// Superheat criterion 5 K on a wall at +10 K: the cap is placed at the first step, not again
// while it stays; turned back into liquid (a collapse) the site reports it and seeds again.
// A wall at +3 K never activates.
TEST(NucleationSites, ActivatesOnceAndAgainAfterCollapseOrDeparture) {
  const fluid::water::Saturation& sat = fluid::water::kSaturation1atm;
  fluid::FluidConfig c = pool(10.0);
  fluid::FluidSolver f(c);
  coupling::NucleationConfig n = one_site(NucleationCriterion::superheat);
  n.superheat_K = 5.0;
  coupling::NucleationSites sites(n, c, f, sat.temperature_K, sat);
  double dt = f.max_dt();
  f.step(dt);
  EXPECT_EQ(sites.after_step(f.time_s(), dt, f)[0], SiteEvent::nucleated);
  EXPECT_TRUE(sites.attached(0));
  EXPECT_TRUE(sites.covered(0, f.particles()));
  const double caps = f.nucleation().caps;
  dt = f.max_dt();
  f.step(dt);
  EXPECT_EQ(sites.after_step(f.time_s(), dt, f)[0], SiteEvent::none);
  EXPECT_EQ(f.nucleation().caps, caps);

  // Collapse: every vapour particle back to liquid.
  fluid::FluidCheckpoint cp = f.checkpoint();
  for (std::size_t i = 0; i < cp.particles.size(); ++i)
    if (cp.particles.phase[i] == fluid::Phase::vapour) cp.particles.set_phase(i, fluid::Phase::liquid, c.liquid);
  f.restore(cp);
  EXPECT_EQ(sites.after_step(f.time_s(), dt, f)[0], SiteEvent::collapsed);
  EXPECT_FALSE(sites.attached(0));
  EXPECT_EQ(sites.after_step(f.time_s(), dt, f)[0], SiteEvent::nucleated);

  // Departure: the cap back to liquid, a disc of vapour 1.5 R above the wall over the site.
  cp = f.checkpoint();
  for (std::size_t i = 0; i < cp.particles.size(); ++i) {
    if (cp.particles.kind[i] != fluid::Kind::fluid) continue;
    const double dx = cp.particles.x[i] - n.sites_x_m[0], dy = cp.particles.y[i] - 2.0 * kRadius;
    const bool disc = dx * dx + dy * dy < 0.25 * kRadius * kRadius;
    cp.particles.set_phase(i, disc ? fluid::Phase::vapour : fluid::Phase::liquid, disc ? c.vapour : c.liquid);
  }
  f.restore(cp);
  EXPECT_EQ(sites.after_step(f.time_s(), dt, f)[0], SiteEvent::departed);

  fluid::FluidSolver cool(pool(3.0));
  coupling::NucleationSites idle(n, c, cool, sat.temperature_K, sat);
  for (int s = 0; s < 3; ++s) {
    dt = cool.max_dt();
    cool.step(dt);
    EXPECT_EQ(idle.after_step(cool.time_s(), dt, cool)[0], SiteEvent::none);
  }
}

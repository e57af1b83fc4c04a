// Wall nucleation on the fluid side (issue #24): the seed bubble's cap against the exact area of
// a circular cap, R² (π − θ + sin θ cos θ) with θ the contact angle through the liquid; the
// nucleation ledger that closes the mass and energy balances; bubble counting and the wall
// layer's void fraction on synthetic particle sets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "boilcht/fluid/fluid.hpp"
#include "boilcht/fluid/wall_bubbles.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double kRadius = 50.0e-6;  // seed Table 1: r_init

double exact_cap_area(double radius_m, double contact_angle_deg) {
  const double t = contact_angle_deg * std::numbers::pi / 180.0;
  return radius_m * radius_m * (std::numbers::pi - t + std::sin(t) * std::cos(t));
}

// Saturated water over a bottom wall 10 K superheated, side walls, open top; R / Δr = resolution.
FluidConfig pool(double resolution) {
  const water::Saturation& sat = water::kSaturation1atm;
  FluidConfig c;
  c.spacing_m = kRadius / resolution;
  c.domain = {0.0, 0.0, 8.0 * kRadius, 5.0 * kRadius};
  c.bottom.present = c.left.present = c.right.present = true;
  c.bottom.thermal = WallThermal::temperature;
  c.bottom.temperature_K = sat.temperature_K + 10.0;
  c.gravity_y_m_s2 = 0.0;
  c.liquid = sat.liquid;
  c.vapour = sat.vapour;
  c.threads = 1;
  c.phase_change.enabled = true;
  FluidBlock water;
  water.region = {0.0, 0.0, c.domain.x_max, 4.0 * kRadius};
  water.temperature_K = sat.temperature_K;
  c.blocks.push_back(water);
  return c;
}

double vapour_area(const ParticleSet& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid && p.phase[i] == Phase::vapour) a += p.spacing[i] * p.spacing[i];
  return a;
}

}  // namespace

// The turned particles' area against the exact cap at 45° (seed Table 1) and 120°, at 10 and 20
// particles across R: within 1.5 % (measured +0.13/+0.31 % at 45°, +0.95/+0.95 % at 120°; a
// lattice count's error does not fall monotonically with Δr, as in Gauss's circle problem, so
// no order is claimed); the row through the circle's centre holds 2 R/Δr particles.
TEST(WallNucleation, CapAreaMatchesTheCircularCap) {
  for (const double angle : {45.0, 120.0}) {
    double error[2] = {1.0, 1.0};
    for (int k = 0; k < 2; ++k) {
      const double resolution = k == 0 ? 10.0 : 20.0;
      const FluidConfig c = pool(resolution);
      FluidSolver f(c);
      const WallCap cap{0.5 * c.domain.x_max, kRadius, angle};
      const std::size_t turned = f.place_vapour_cap(cap);
      const double area = vapour_area(f.particles());
      const double exact = exact_cap_area(kRadius, angle);
      error[k] = std::abs(area / exact - 1.0);
      EXPECT_NEAR(area, static_cast<double>(turned) * c.spacing_m * c.spacing_m, 1e-12 * exact);
      // The row nearest the circle's centre.
      const double centre_y = kRadius * std::cos(angle * std::numbers::pi / 180.0);
      const ParticleSet& p = f.particles();
      std::size_t across = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::fluid && p.phase[i] == Phase::vapour && std::abs(p.y[i] - std::max(centre_y, 0.5 * c.spacing_m)) < 0.5 * c.spacing_m)
          ++across;
      std::printf("cap %.0f deg, R/dr = %.0f: %zu particles, area %.5e m2 against %.5e m2 (%+.2f %%), %zu across "
                  "the centre row\n",
                  angle, resolution, turned, area, exact, 100.0 * (area / exact - 1.0), across);
      if (angle < 90.0) {
        EXPECT_GE(across, static_cast<std::size_t>(2.0 * resolution * 0.95));
      }
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::fluid || p.phase[i] != Phase::vapour) continue;
        EXPECT_EQ(p.temperature[i], water::kSaturation1atm.temperature_K);
        EXPECT_EQ(p.density[i], c.vapour.density_kg_m3);
      }
    }
    EXPECT_LT(error[0], 0.015) << angle;
    EXPECT_LT(error[1], 0.015) << angle;
  }
}

// Mass and enthalpy after the cap: the fluid's change is the ledger's to round-off; three steps
// on, the wall heat and the ledger close the enthalpy balance to 1e-10 of the cap's latent heat
// and the mass to round-off (evaporation conserves it), and latent_heat_J_m counts only what
// evaporated since.
TEST(WallNucleation, LedgerClosesTheBalances) {
  const FluidConfig c = pool(10.0);
  FluidSolver f(c);
  const double m0 = f.fluid_mass_kg_m(), e0 = f.enthalpy_J_m();
  ASSERT_GT(f.place_vapour_cap({0.5 * c.domain.x_max, kRadius, 45.0}), 0u);
  const NucleationLedger& n = f.nucleation();
  EXPECT_EQ(n.caps, 1.0);
  EXPECT_NEAR(n.vapour_inserted_kg_m, c.vapour.density_kg_m3 * exact_cap_area(kRadius, 45.0),
              0.03 * n.vapour_inserted_kg_m);
  EXPECT_NEAR(f.fluid_mass_kg_m() - m0, n.vapour_inserted_kg_m - n.liquid_removed_kg_m, 1e-13 * m0);
  EXPECT_NEAR(f.enthalpy_J_m() - e0, n.enthalpy_J_m, 1e-12 * std::abs(e0) + 1e-12 * n.enthalpy_J_m);
  // Saturated liquid turned: only the latent heat of the vapour enters.
  EXPECT_NEAR(n.enthalpy_J_m, c.phase_change.latent_heat_J_kg * n.vapour_inserted_kg_m, 1e-9 * n.enthalpy_J_m);
  EXPECT_NEAR(f.latent_heat_J_m(), 0.0, 1e-12 * n.enthalpy_J_m);
  double wall = 0.0;
  for (int s = 0; s < 3; ++s) {
    f.step(f.max_dt());
    wall += f.total_wall_heat_J_m();
    f.reset_wall_heat();
  }
  const double latent = c.phase_change.latent_heat_J_kg * n.vapour_inserted_kg_m;
  const double energy = (f.enthalpy_J_m() - e0 - wall - n.enthalpy_J_m) / latent;
  const double mass = (f.fluid_mass_kg_m() - m0 - (n.vapour_inserted_kg_m - n.liquid_removed_kg_m)) / m0;
  std::printf("after 3 steps: mass residual %.2e of the fluid, energy residual %.2e of the cap's latent heat, "
              "evaporated latent %.3e J/m\n", mass, energy, f.latent_heat_J_m());
  EXPECT_LT(std::abs(mass), 1e-12);
  EXPECT_LT(std::abs(energy), 1e-10);  // measured 3e-14
}

// Subcooled liquid turned: the ledger books the latent heat in and the sensible heat out; the
// first steps of the cap in 73 K subcooled water condense no vapour particle whole (the
// phase-change limit has the new interface's estimated flux before it has a step of its own).
TEST(WallNucleation, LedgerBooksTheSubcoolingOfTheLiquidRemoved) {
  FluidConfig c = pool(10.0);
  c.blocks.front().temperature_K = 300.15;
  FluidSolver f(c);
  const double e0 = f.enthalpy_J_m();
  const double dt_liquid = f.max_dt();
  f.place_vapour_cap({0.5 * c.domain.x_max, kRadius, 45.0});
  const StableStep first = f.stable_step();
  std::printf("subcooled cap: stable step %.3e s (%s) against %.3e s before\n", first.dt_s,
              std::string(name_of(first.limit)).c_str(), dt_liquid);
  EXPECT_EQ(first.limit, TimeStepLimit::phase_change);
  const NucleationLedger& n = f.nucleation();
  const double t_sat = c.phase_change.saturation_temperature_K;
  const double expected = c.phase_change.latent_heat_J_kg * n.vapour_inserted_kg_m -
                          n.liquid_removed_kg_m * c.liquid.specific_heat_J_kgK * (300.15 - t_sat);
  EXPECT_NEAR(n.enthalpy_J_m, expected, 1e-12 * std::abs(expected));
  EXPECT_NEAR(f.enthalpy_J_m() - e0, n.enthalpy_J_m, 1e-10 * std::abs(e0));
  for (int s = 0; s < 3; ++s) EXPECT_NO_THROW(f.step(f.max_dt()));
}

TEST(WallNucleation, RefusedWithoutPhaseChange) {
  FluidConfig c = pool(10.0);
  c.phase_change.enabled = false;
  FluidSolver f(c);
  EXPECT_THROW(f.place_vapour_cap({0.5 * c.domain.x_max, kRadius, 45.0}), ConfigError);
}

namespace {

// A synthetic set: liquid on the lattice x, y = (i + ½)Δr of [0, L] × [0, H], with the sites in
// `vapour` (a predicate) turned to vapour.
template <class Vapour>
ParticleSet lattice(double dr, int nx, int ny, Vapour vapour) {
  ParticleSet p;
  p.resize(static_cast<std::size_t>(nx * ny));
  std::size_t k = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j, ++k) {
      p.x[k] = (i + 0.5) * dr;
      p.y[k] = (j + 0.5) * dr;
      p.spacing[k] = dr;
      p.kind[k] = Kind::fluid;
      p.phase[k] = vapour(p.x[k], p.y[k]) ? Phase::vapour : Phase::liquid;
    }
  return p;
}

}  // namespace

// Three bubbles: a cap on the wall, a disc above it, and a disc on the periodic seam (found as
// one bubble, its centroid on the seam). Areas are the counts × Δr², radii sqrt(A/π).
TEST(WallBubbles, CountsConnectedVapourRegions) {
  const double dr = 1.0e-6, length = 100.0 * dr;
  const auto in_disc = [&](double x, double y, double cx, double cy, double r) {
    const double dx = wall_distance_x(x, cx, length);
    return dx * dx + (y - cy) * (y - cy) < r * r;
  };
  const WallCap cap{30.0 * dr, 10.0 * dr, 45.0};
  const auto vapour = [&](double x, double y) {
    return in_wall_cap(cap, 0.0, length, x, y) || in_disc(x, y, 30.0 * dr, 40.0 * dr, 8.0 * dr) ||
           in_disc(x, y, 0.0, 60.0 * dr, 6.0 * dr);
  };
  const ParticleSet p = lattice(dr, 100, 80, vapour);
  std::size_t cap_n = 0, disc_n = 0, seam_n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.phase[i] != Phase::vapour) continue;
    if (p.y[i] < 20.0 * dr) ++cap_n;
    else if (p.y[i] < 50.0 * dr) ++disc_n;
    else ++seam_n;
  }
  const std::vector<Bubble> b = find_bubbles(p, 0.0, length);
  ASSERT_EQ(b.size(), 3u);
  // Largest first: the cap (≈ 2.39 R² = 239 Δr²), the disc (≈ 201 Δr²), the seam disc (≈ 113 Δr²).
  EXPECT_NEAR(b[0].area_m2, static_cast<double>(cap_n) * dr * dr, 1e-12 * b[0].area_m2);
  EXPECT_NEAR(b[1].area_m2, static_cast<double>(disc_n) * dr * dr, 1e-12 * b[1].area_m2);
  EXPECT_NEAR(b[2].area_m2, static_cast<double>(seam_n) * dr * dr, 1e-12 * b[2].area_m2);
  EXPECT_TRUE(b[0].on_wall);
  EXPECT_FALSE(b[1].on_wall);
  EXPECT_FALSE(b[2].on_wall);
  EXPECT_NEAR(b[1].equivalent_radius_m, 8.0 * dr, 0.05 * 8.0 * dr);
  EXPECT_NEAR(b[1].centroid_x_m, 30.0 * dr, 1e-9);
  EXPECT_NEAR(b[1].centroid_y_m, 40.0 * dr, 1e-9);
  EXPECT_NEAR(std::abs(wall_distance_x(b[2].centroid_x_m, 0.0, length)), 0.0, 1e-9);
  // Not periodic: the seam disc is two bubbles.
  EXPECT_EQ(find_bubbles(p, 0.0, 0.0).size(), 4u);
}

// The layer's void fraction: a vapour film of 3 rows under 7 of liquid gives 0.3 in a 10-row
// layer and 1 in a 2-row one; an empty layer gives 0.
TEST(WallBubbles, VoidFractionOfTheWallLayer) {
  const double dr = 1.0e-6;
  const ParticleSet p = lattice(dr, 20, 30, [&](double, double y) { return y < 3.0 * dr; });
  EXPECT_NEAR(wall_void_fraction(p, 0.0, 10.0 * dr), 0.3, 1e-12);
  EXPECT_NEAR(wall_void_fraction(p, 0.0, 2.0 * dr), 1.0, 1e-12);
  EXPECT_EQ(wall_void_fraction(p, -5.0 * dr, 1.0 * dr), 0.0);
}

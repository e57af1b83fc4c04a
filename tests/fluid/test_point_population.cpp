// Point insertion and merging of the re-configuration phase (point_population.hpp, method.md §3
// step R): a hole in a lattice gets a point, a too-close pair becomes one point, a regular lattice
// is left alone; mass, momentum, heat and the centre of mass are conserved to 1e-12 (relative);
// and in an ALE run where the flow opens and closes the spacing, the fluid mass stays to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <cstdio>

#include "boilcht/fluid/fluid.hpp"
#include "particles/neighbour_search.hpp"
#include "ale/point_population.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double kDr = 1.0e-3;     // target spacing, m
constexpr double kConserved = 1e-12;  // relative tolerance of every conserved total

// Mass, momentum, heat and the first moment of the fluid points (m_i, the particles' own mass).
struct Totals {
  double mass = 0.0, px = 0.0, py = 0.0, heat = 0.0, mx = 0.0, my = 0.0;
  std::size_t count = 0;
};
Totals totals(const ParticleSet& ps) {
  Totals t;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    const double m = ps.mass[i];
    t.mass += m;
    t.px += m * ps.u[i];
    t.py += m * ps.v[i];
    t.heat += m * ps.specific_heat[i] * ps.temperature[i];
    t.mx += m * ps.x[i];
    t.my += m * ps.y[i];
    ++t.count;
  }
  return t;
}
double rel(double a, double b, double scale) { return std::abs(a - b) / scale; }

// Prints what the phase did and checks the totals are unchanged.
void expect_conserved(const char* label, const PopulationChange& ch, const Totals& a, const Totals& b) {
  std::printf("%s: inserted %zu, merged %zu; relative change: mass %.2e, heat %.2e\n", label, ch.inserted,
              ch.merged, rel(a.mass, b.mass, a.mass), rel(a.heat, b.heat, a.heat));
  EXPECT_LT(rel(a.mass, b.mass, a.mass), kConserved);
  // Momentum and moments relative to their magnitude scale (mass × typical value).
  const double pscale = a.mass * 0.1, xscale = a.mass * 0.02;
  EXPECT_LT(rel(a.px, b.px, pscale), kConserved);
  EXPECT_LT(rel(a.py, b.py, pscale), kConserved);
  EXPECT_LT(rel(a.heat, b.heat, a.heat), kConserved);
  EXPECT_LT(rel(a.mx, b.mx, xscale), kConserved);
  EXPECT_LT(rel(a.my, b.my, xscale), kConserved);
}

// A free square block of water (no walls, no gravity), 2 × 2 cm about (0.04, 0.04) m, in ALE
// motion, started in the straining flow u = a (x − x_c), v = −a (y − y_c), a = 20 /s.
std::unique_ptr<FluidSolver> straining_block(const Rect& domain) {
  FluidConfig c;
  c.domain = domain;
  c.spacing_m = kDr;
  c.gravity_y_m_s2 = 0.0;
  c.blocks.push_back({{0.03, 0.03, 0.05, 0.05}, 293.15, 0.0, 0.0});
  c.motion = Motion::ale;
  c.threads = 1;
  auto s = std::make_unique<FluidSolver>(c);
  constexpr double a = 20.0, xc = 0.04, yc = 0.04;
  FluidCheckpoint cp = s->checkpoint();
  for (std::size_t i = 0; i < cp.particles.size(); ++i)
    if (cp.particles.kind[i] == Kind::fluid) {
      cp.particles.u[i] = a * (cp.particles.x[i] - xc);
      cp.particles.v[i] = -a * (cp.particles.y[i] - yc);
    }
  s->restore(cp);
  return s;
}

FluidConfig config() {
  FluidConfig c;
  c.domain = {0.0, 0.0, 0.02, 0.02};
  c.spacing_m = kDr;
  c.motion = Motion::ale;
  return c;
}

// A 12 × 12 lattice of spacing kDr in the domain of config(), outer ring flagged free surface,
// with a velocity and temperature that vary from point to point (so that averaging shows).
ParticleSet lattice(const FluidConfig& c) {
  ParticleSet ps;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) {
      const std::size_t k = ps.size();
      ps.resize(k + 1);
      ps.x[k] = 0.004 + i * kDr;
      ps.y[k] = 0.004 + j * kDr;
      ps.u[k] = 0.1 * std::sin(0.7 * i + 0.3 * j);
      ps.v[k] = 0.1 * std::cos(0.4 * i - 0.9 * j);
      ps.temperature[k] = 293.15 + 5.0 * std::sin(0.5 * i * j);
      ps.pressure[k] = 10.0 * j;
      ps.spacing[k] = kDr;
      ps.effective_radius[k] = c.re_laplacian * kDr;
      ps.set_phase(k, Phase::liquid, c.liquid);
      ps.free_surface[k] = (i == 0 || j == 0 || i == 11 || j == 11) ? 1 : 0;
    }
  return ps;
}

PopulationChange populate(PointPopulation& pop, ParticleSet& ps) {
  std::vector<double> radius(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) radius[i] = ps.effective_radius[i] + 0.5 * ps.spacing[i];
  NeighbourList nl;
  const Periodicity none;
  nl.build(ps.x, ps.y, radius, none);
  return pop.apply(ps, nl, none);
}

std::size_t site(int i, int j) { return static_cast<std::size_t>(12 * j + i); }

}  // namespace

TEST(PointPopulation, RegularLatticeIsLeftAlone) {
  const FluidConfig c = config();
  PointPopulation pop(c);
  ParticleSet ps = lattice(c);
  const PopulationChange ch = populate(pop, ps);
  EXPECT_EQ(ch.inserted, 0u);
  EXPECT_EQ(ch.merged, 0u);
  EXPECT_EQ(ps.size(), 144u);
}

// One lattice point removed: the gap beside the hole (the empty disc between a neighbour and the
// one across the hole) is 2 Δr, above the default 1.9 Δr_t; exactly one neighbour of the hole splits (one split per neighbourhood), its halves
// Δr/√2 in size, Δr/√2 apart, about its old position.
TEST(PointPopulation, HoleGetsOnePointConservingMassMomentumAndHeat) {
  const FluidConfig c = config();
  PointPopulation pop(c);
  ParticleSet ps = lattice(c);
  std::vector<std::size_t> keep;
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (k != site(6, 6)) keep.push_back(k);
  remap(ps, keep);
  const Totals before = totals(ps);
  const PopulationChange ch = populate(pop, ps);
  const Totals after = totals(ps);
  EXPECT_EQ(ch.inserted, 1u);
  EXPECT_EQ(ch.merged, 0u);
  EXPECT_EQ(after.count, before.count + 1);
  expect_conserved("hole", ch, before, after);
  // The appended child and its sibling: half the area each, Δr/√2 apart, same velocity.
  const std::size_t b = ps.size() - 1;
  std::size_t a = b;
  for (std::size_t k = 0; k + 1 < ps.size(); ++k)
    if (ps.spacing[k] < 0.9 * kDr) a = k;
  ASSERT_NE(a, b);
  EXPECT_NEAR(ps.spacing[a] * ps.spacing[a], 0.5 * kDr * kDr, 1e-12 * kDr * kDr);
  EXPECT_NEAR(std::hypot(ps.x[a] - ps.x[b], ps.y[a] - ps.y[b]), kDr / std::sqrt(2.0), 1e-12 * kDr);
  EXPECT_EQ(ps.u[a], ps.u[b]);
  EXPECT_EQ(ps.temperature[a], ps.temperature[b]);
  // The split point bordered the hole: its centre is within √2 Δr of the hole's site.
  EXPECT_LT(std::hypot(0.5 * (ps.x[a] + ps.x[b]) - (0.004 + 6 * kDr), 0.5 * (ps.y[a] + ps.y[b]) - (0.004 + 6 * kDr)),
            1.5 * kDr);
  // Running the phase again on the result splits nothing more beside the filled hole: the
  // children are at their minimum size Δr_t/√2 and the gaps of the other neighbours are closed.
  const PopulationChange again = populate(pop, ps);
  EXPECT_EQ(again.merged, 0u);
}

// An extra point 0.3 Δr from a lattice point: the pair merges into one point of twice the area at
// the centre of mass, with the mass-weighted velocity and temperature.
TEST(PointPopulation, ClosePairMergesConservingMassMomentumAndHeat) {
  const FluidConfig c = config();
  PointPopulation pop(c);
  ParticleSet ps = lattice(c);
  const std::size_t k = ps.size(), near = site(5, 5);
  ps.resize(k + 1);
  for (auto* f : {&ps.density, &ps.mass, &ps.specific_heat, &ps.viscosity, &ps.conductivity, &ps.sound_speed,
                  &ps.spacing, &ps.effective_radius})
    (*f)[k] = (*f)[near];
  ps.x[k] = ps.x[near] + 0.3 * kDr;
  ps.y[k] = ps.y[near];
  ps.u[k] = -0.05;
  ps.v[k] = 0.2;
  ps.temperature[k] = 350.0;
  const Totals before = totals(ps);
  const double xc = 0.5 * (ps.x[near] + ps.x[k]), uc = 0.5 * (ps.u[near] + ps.u[k]);
  const double tc = 0.5 * (ps.temperature[near] + ps.temperature[k]);
  const PopulationChange ch = populate(pop, ps);
  const Totals after = totals(ps);
  EXPECT_EQ(ch.merged, 1u);
  EXPECT_EQ(ch.inserted, 0u);
  ASSERT_EQ(after.count, before.count - 1);
  expect_conserved("pair", ch, before, after);
  // The survivor keeps the lower index (near), with twice the area.
  EXPECT_NEAR(ps.spacing[near], std::sqrt(2.0) * kDr, 1e-15);
  EXPECT_NEAR(ps.x[near], xc, 1e-15);
  EXPECT_NEAR(ps.u[near], uc, 1e-15);
  EXPECT_NEAR(ps.temperature[near], tc, 1e-11);
  EXPECT_NEAR(ps.effective_radius[near], std::max(c.re_number_density, c.re_laplacian) * ps.spacing[near], 1e-15);
}

TEST(PointPopulation, RejectsBadThresholds) {
  FluidConfig c = config();
  c.ale.insert_spacing_ratio = 1.4;  // below √2: a square lattice would split everywhere
  EXPECT_THROW(PointPopulation{c}, ConfigError);
  c.ale.insert_spacing_ratio = 1.5;
  c.ale.merge_spacing_ratio = 0.75;  // above 1/√2: split halves would merge at once
  EXPECT_THROW(PointPopulation{c}, ConfigError);
  c.ale.merge_spacing_ratio = 0.0;
  c.ale.insert_spacing_ratio = 0.0;
  EXPECT_FALSE(PointPopulation{c}.active());
}

// ALE run of a free square block (no walls, no gravity) started in the straining flow
// u = a (x − x_c), v = −a (y − y_c): the points drift apart in x and close up in y, so the spacing
// opens beyond insert_spacing_ratio Δr_t and closes below 0.5 Δr_t. Points are inserted and merged, and the fluid
// mass Σ ρ Δr² stays what it was to 1e-12.
TEST(PointPopulation, StretchingBlockInAleConservesMassThroughInsertionsAndMerges) {
  const std::unique_ptr<FluidSolver> solver = straining_block({-0.04, -0.04, 0.12, 0.12});
  FluidSolver& s = *solver;
  const double mass0 = s.fluid_mass_kg_m();
  const std::size_t count0 = s.fluid_particle_count();
  std::size_t inserted = 0, merged = 0, steps = 0;
  double worst = 0.0;
  while (s.time_s() < 0.06 && steps < 2000) {
    s.step(s.max_dt());
    ++steps;
    inserted += s.last_step().particles_inserted;
    merged += s.last_step().particles_merged;
    worst = std::max(worst, std::abs(s.fluid_mass_kg_m() - mass0) / mass0);
    // The per-particle outputs follow the points.
    ASSERT_EQ(s.displacement_x_m().size(), s.particles().size());
    ASSERT_EQ(s.courant().size(), s.particles().size());
  }
  std::printf("stretching block, %zu steps to t = %.4f s: %zu → %zu points, %zu inserted, %zu merged, "
              "max relative mass change %.2e\n",
              steps, s.time_s(), count0, s.fluid_particle_count(), inserted, merged, worst);
  EXPECT_GT(inserted, 0u);
  EXPECT_GT(merged, 0u);
  EXPECT_EQ(s.fluid_particle_count(), count0 + inserted - merged);
  EXPECT_LT(worst, kConserved);
}

// A checkpoint taken before a step that inserts and merges points restores the old particle count,
// and the repeated step gives the same state bit for bit (implicit coupling iterations).
TEST(PointPopulation, RestoreBeforeAPopulationChangeRepeatsTheStep) {
  const std::unique_ptr<FluidSolver> solver = straining_block({0.0, 0.0, 0.08, 0.08});
  FluidSolver& s = *solver;
  FluidCheckpoint cp;
  bool changed = false;
  for (int k = 0; k < 500 && !changed; ++k) {
    cp = s.checkpoint();
    const double dt = s.max_dt();
    s.step(dt);
    changed = s.last_step().particles_inserted + s.last_step().particles_merged > 0;
    if (!changed) continue;
    const ParticleSet after = s.particles();
    s.restore(cp);
    ASSERT_EQ(s.particles().size(), cp.particles.size());
    s.step(dt);
    const ParticleSet& again = s.particles();
    ASSERT_EQ(again.size(), after.size());
    ASSERT_NE(after.size(), cp.particles.size());
    for (std::size_t i = 0; i < after.size(); ++i) {
      ASSERT_EQ(again.x[i], after.x[i]) << i;
      ASSERT_EQ(again.u[i], after.u[i]) << i;
      ASSERT_EQ(again.spacing[i], after.spacing[i]) << i;
      ASSERT_EQ(again.temperature[i], after.temperature[i]) << i;
    }
  }
  EXPECT_TRUE(changed);
}

// The target spacing is the scene's spacing field: spacing_m uniform; graded from the wall,
// Δr_min there and Δr_max far from it (spacing_field.hpp's target_spacing).
TEST(PointPopulation, TargetSpacingFollowsTheSpacingField) {
  FluidConfig c = config();
  EXPECT_EQ(PointPopulation(c).target_spacing(0.013), kDr);
  c.spacing_field.kind = SpacingLayout::graded;
  c.spacing_field.spacing_max_m = 4.0 * kDr;
  c.spacing_field.growth_ratio = 1.2;
  const PointPopulation bottom(c);
  EXPECT_EQ(bottom.target_spacing(0.2 * kDr), kDr);
  EXPECT_EQ(bottom.target_spacing(0.0199), 4.0 * kDr);
  c.spacing_field.wall = GradedFrom::top;
  EXPECT_EQ(PointPopulation(c).target_spacing(0.0199), kDr);
}

// Dam break (Martin & Moyce: a = 57.15 mm, column a × 2a in a 4a tank, a/Δr = 20, as
// cases/dam_break.toml) in "ale" motion to T = t sqrt(2g/a) = 3: the run goes through with the fluid
// mass conserved to 1e-12 through the insertions and merges. Measured (OMP_NUM_THREADS=1), with the
// ALE defaults (near_wall "shifted", surface_shift "none"; the shift guard): through T = 3,
// 1 split and no merge, mass change 1.4e-16 (8 splits and 6 merges with surface_shift
// "tangential"); with insert_spacing_ratio 1.5, 1597 splits and 1471 merges, mass change 7.9e-15
// (4931 splits and 4378 merges, 4.1e-16, with the former
// nearest-neighbour gap measure and insert_spacing_ratio 1.5). With near_wall "fixed" (the former rule) this
// test stopped at t = 0.0572 s, a particle through the left wall: held near-wall points are left
// behind by the fluid, which opens volume next to them (reconfiguration.cpp).
TEST(PointPopulation, DamBreakInAleRunsThroughConservingMass) {
  constexpr double a = 0.05715;
  // The default insert_spacing_ratio, and 1.5 (the former default), which splits and merges
  // often enough to test the conservation through many population changes; 1.5 also with the
  // slip wall extension (measured: 1534 splits, 1369 merges, mass change 5.9e-15).
  struct Run {
    double insert_ratio;
    WallExtension wall_extension;
  };
  for (const Run run : {Run{1.9, WallExtension::mirror}, Run{1.5, WallExtension::mirror}, Run{1.5, WallExtension::slip}}) {
    const double insert_ratio = run.insert_ratio;
    FluidConfig c;
    c.domain = {0.0, 0.0, 4.0 * a, 4.0 * a};
    c.bottom.present = c.left.present = c.right.present = true;
    c.blocks.push_back({{0.0, 0.0, a, 2.0 * a}, 293.15, 0.0, 0.0});
    c.spacing_m = a / 20.0;
    c.motion = Motion::ale;
    c.ale.insert_spacing_ratio = insert_ratio;
    c.ale.wall_extension = run.wall_extension;
    c.threads = 1;
    FluidSolver s(c);
    const double mass0 = s.fluid_mass_kg_m(), t_end = 3.0 / std::sqrt(2.0 * 9.80665 / a);
    std::size_t inserted = 0, merged = 0;
    while (s.time_s() < t_end) {
      s.step(std::min(s.max_dt(), t_end - s.time_s() + 1e-12));
      inserted += s.last_step().particles_inserted;
      merged += s.last_step().particles_merged;
    }
    std::printf("ALE dam break to T = 3, insert_spacing_ratio %.1f, wall_extension %s: %zu inserted, %zu merged, "
                "mass change %.2e\n",
                insert_ratio, std::string(name_of(run.wall_extension)).c_str(), inserted, merged, std::abs(s.fluid_mass_kg_m() - mass0) / mass0);
    EXPECT_GT(inserted + merged, insert_ratio < 1.6 ? 100u : 0u);
    EXPECT_LT(std::abs(s.fluid_mass_kg_m() - mass0) / mass0, kConserved);
  }
}

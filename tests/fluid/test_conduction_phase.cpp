// The conduction phase alone (lagrangian/conduction.hpp) on a small cloud, without the solver: a
// steam or water layer between two walls (periodic in x), the particles of build_particles, the
// Laplacian pairs of a neighbour search, the lattice normalisation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "lagrangian/conduction.hpp"
#include "particles/kernel.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/operators.hpp"
#include "particles/setup.hpp"
#include "periodic_channel.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double kDr = 1.0e-4, kHot = 383.0, kCold = 373.0;

struct Layer {
  FluidConfig config;
  ParticleSet ps;
  NeighbourList pairs;
  Periodicity periodicity;
  std::vector<double> heat_norm, wall_heat;
  double height = 0.0;
  Cloud cloud() const { return Cloud{ps.x, ps.y, ps.spacing, &pairs, periodicity, Kernel(KernelType::seed)}; }
};

// rows × 8 particles of `phase` between a bottom wall at kHot and a top wall at kCold, T linear.
Layer layer(Phase phase, int rows) {
  Layer l;
  l.config = boilcht::fluid::testing::periodic_channel(kDr, 8, rows);
  l.config.blocks.front().phase = phase;
  l.config.bottom.thermal = l.config.top.thermal = WallThermal::temperature;
  l.config.bottom.temperature_K = kHot;
  l.config.top.temperature_K = kCold;
  l.ps = build_particles(l.config);
  l.height = l.config.domain.y_max - l.config.domain.y_min;
  for (std::size_t i = 0; i < l.ps.size(); ++i)
    if (l.ps.kind[i] == Kind::fluid) l.ps.temperature[i] = kHot - (kHot - kCold) * l.ps.y[i] / l.height;
  l.periodicity = {true, l.config.domain.x_min, l.config.domain.x_max - l.config.domain.x_min};
  const double k_lap = l.config.re_laplacian;
  std::vector<double> radius(l.ps.size(), (k_lap + 0.5) * kDr);
  l.pairs.build(l.ps.x, l.ps.y, radius, l.periodicity);
  // The lattice normalisation 2d/(λ⁰ n⁰ Δr²) times the area Δr² (number_density, "reference").
  const LatticeValues lat = lattice_values(Kernel(KernelType::seed), k_lap);
  l.heat_norm.assign(l.ps.size(), 2.0 * 2.0 / (lat.lambda0 * lat.n0));
  l.wall_heat.assign(l.ps.size(), 0.0);
  return l;
}

double fluid_heat(const ParticleSet& ps) {
  double e = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::fluid) e += ps.density[i] * ps.specific_heat[i] * ps.spacing[i] * ps.spacing[i] * ps.temperature[i];
  return e;
}

}  // namespace

// A linear profile between walls at its end values is the steady solution: one step changes no
// fluid temperature by more than 1e-3 of the step's diffusion scale α Δt/Δr² · ΔT/rows (measured
// 2.2e-4 for steam and water: the wall mirror's first row), and each wall gives k ΔT/H per unit
// width with the phase's own k, within 1e-3 (measured 0.999777; the walls take the fluid
// partner's conductivity: with the walls' liquid k the steam layer's flux was 1.114 k_v ΔT/H).
TEST(ConductionPhase, LinearProfileBetweenWallsIsSteadyWithTheFluidsConductivity) {
  for (const Phase phase : {Phase::vapour, Phase::liquid}) {
    Layer l = layer(phase, 8);
    const ParticleSet before = l.ps;
    const double dt = 1.0e-5;
    Conduction conduction;
    conduction.step(l.ps, l.cloud(), l.config.re_laplacian, l.heat_norm, l.wall_heat, dt);
    double change = 0.0, bottom = 0.0, top = 0.0;
    for (std::size_t i = 0; i < l.ps.size(); ++i) {
      if (l.ps.kind[i] == Kind::fluid) change = std::max(change, std::abs(l.ps.temperature[i] - before.temperature[i]));
      if (l.ps.side[i] == Side::bottom) bottom += l.wall_heat[i];
      if (l.ps.side[i] == Side::top) top += l.wall_heat[i];
    }
    const PhaseProperties& p = phase == Phase::vapour ? l.config.vapour : l.config.liquid;
    const double exact = p.conductivity_W_mK * (kHot - kCold) / l.height * (l.config.domain.x_max - l.config.domain.x_min) * dt;
    const double alpha = p.conductivity_W_mK / (p.density_kg_m3 * p.specific_heat_J_kgK);
    const double scale = alpha * dt / (kDr * kDr) * (kHot - kCold) / 8.0;
    std::printf("%s layer, 8 rows: largest |dT| in one step %.2e of the diffusion scale; wall heat bottom / exact "
                "%.6f, top / exact %.6f\n", phase == Phase::vapour ? "steam" : "water", change / scale, bottom / exact,
                -top / exact);
    EXPECT_LT(change / scale, 1e-3);
    EXPECT_NEAR(bottom / exact, 1.0, 1e-3);
    EXPECT_NEAR(-top / exact, 1.0, 1e-3);
  }
}

// Any temperature field: the heat the fluid gains in a step is the heat the walls gave, to
// round-off (the pair terms are booked once on each side), and with adiabatic walls none.
TEST(ConductionPhase, HeatGainedIsTheWallsHeatToRoundOff) {
  for (const bool adiabatic : {false, true}) {
    Layer l = layer(Phase::liquid, 6);
    if (adiabatic) {
      for (std::size_t i = 0; i < l.ps.size(); ++i)
        if (l.ps.kind[i] != Kind::fluid) l.ps.wall_thermal[i] = WallThermal::adiabatic;
    }
    for (std::size_t i = 0; i < l.ps.size(); ++i)
      if (l.ps.kind[i] == Kind::fluid) l.ps.temperature[i] = 300.0 + 40.0 * std::sin(7.0 * l.ps.x[i] / kDr + 3.0 * l.ps.y[i] / kDr);
    const double e0 = fluid_heat(l.ps);
    Conduction conduction;
    for (int k = 0; k < 20; ++k) conduction.step(l.ps, l.cloud(), l.config.re_laplacian, l.heat_norm, l.wall_heat, 2.0e-4);
    double walls = 0.0;
    for (const double q : l.wall_heat) walls += q;
    const double gained = fluid_heat(l.ps) - e0;
    std::printf("%s walls, 20 steps: fluid gained %.6e J/m, walls gave %.6e J/m\n", adiabatic ? "adiabatic" : "hot/cold",
                gained, walls);
    EXPECT_NEAR(gained, walls, 1e-12 * e0);
    if (adiabatic) {
      EXPECT_EQ(walls, 0.0);
    }
  }
}

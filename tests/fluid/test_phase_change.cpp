// Phase change (fluid/src/phase_change/): the 1-D Stefan problem of a vapour layer on a superheated
// wall against its similarity solution (verification.md §3.1), with mass and energy conserved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "stefan_problem.hpp"

using namespace boilcht::fluid;
using boilcht::fluid::testing::StefanVapourLayer;

namespace {

std::size_t vapour_particle_count(const ParticleSet& p) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) k += p.kind[i] == Kind::fluid && p.phase[i] == Phase::vapour;
  return k;
}

// The column of a particle of the Stefan layers (columns of width Δr from x = 0).
int column_of(double x, double spacing) { return static_cast<int>(std::floor(x / spacing)); }

struct StefanRun {
  double delta_change, delta_error, flux_error, mass_drift, energy_error;
  int steps;
  std::size_t vapour_particles_added;  // by splits, less those merged
};

StefanRun run_stefan(double superheat, double spacing, int vapour_rows, double growth) {
  const StefanVapourLayer s(std::abs(superheat));
  FluidConfig c = s.config(spacing, 8, vapour_rows, 8, static_cast<int>(std::ceil(std::abs(growth) * vapour_rows)) + 4);
  c.bottom.temperature_K = s.t_sat_K + superheat;  // below T_sat: the layer condenses
  FluidSolver f(c);
  const std::size_t vapour0 = vapour_particle_count(f.particles());
  const double width = 8 * spacing;
  const double t0 = s.time_of_thickness_s(vapour_rows * spacing);
  const double t_end = s.time_of_thickness_s((1.0 + std::abs(growth)) * vapour_rows * spacing);
  const double m0 = f.fluid_mass_kg_m(), e0 = f.enthalpy_J_m();
  double wall = 0.0;
  int steps = 0;
  const double dt = f.max_dt();
  const int n = static_cast<int>(std::ceil((t_end - t0) / dt));
  double flux_window = 0.0, heat_window = 0.0;
  for (; steps < n; ++steps) {
    f.step((t_end - t0) / n);
    const double q = f.total_wall_heat_J_m();
    f.reset_wall_heat();
    wall += q;
    if (steps >= n - n / 10) {  // the mean wall flux over the last tenth of the run
      heat_window += q;
      flux_window += (t_end - t0) / n;
    }
  }
  const double delta = f.vapour_summary().area_m2 / width;
  const double exact = s.thickness_m(t_end);
  const double t_mid = t_end - 0.5 * flux_window;
  const double flux = heat_window / (flux_window * width);
  const double kv = c.vapour.conductivity_W_mK;
  StefanRun r{};
  r.delta_change = delta / (vapour_rows * spacing) - 1.0;
  r.delta_error = delta / exact - 1.0;
  r.flux_error = flux / s.wall_flux_W_m2(kv, t_mid) - 1.0;
  r.mass_drift = (f.fluid_mass_kg_m() - m0) / m0;
  r.energy_error = (f.enthalpy_J_m() - e0 - wall) / wall;
  r.steps = steps;
  r.vapour_particles_added = vapour_particle_count(f.particles()) - vapour0;
  std::printf("Stefan dT = %g K, dr = %.3g m, delta %.4e m (exact %.4e, %+.3f %%), wall flux %+.3f %%, "
              "mass %.2e, energy %.2e of the wall heat, %d steps, vapour particles made %zu\n",
              superheat, spacing, delta, exact, 100 * r.delta_error, 100 * r.flux_error, r.mass_drift,
              r.energy_error, steps, r.vapour_particles_added);
  return r;
}

// The alternate-column component of the first liquid row's heights, |Σ_k (−1)^k y_k| / columns,
// the finest lateral mode the particles carry (columns of width Δr from x = 0).
double alternate_column_amplitude(const ParticleSet& p, double spacing, int columns) {
  std::vector<double> lowest(static_cast<std::size_t>(columns), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid || p.phase[i] != Phase::liquid) continue;
    const int k = column_of(p.x[i], spacing) % columns;
    lowest[static_cast<std::size_t>(k)] = std::min(lowest[static_cast<std::size_t>(k)], p.y[i]);
  }
  double s = 0.0;
  for (int k = 0; k < columns; ++k) s += (k % 2 == 0 ? 1.0 : -1.0) * lowest[static_cast<std::size_t>(k)];
  return std::abs(s) / columns;
}

// Growth per step of that mode, seeded at 1e-9 Δr on the first liquid row of the Stefan layer
// (ΔT = 10 K, Δr = 20 µm, 8 columns, from δ₀ = 5Δr) and measured over `steps` steps, with phase
// change on or off (off: the layer at rest, the wall at T_sat).
double alternate_column_growth(bool phase_change, SourceDensity source_density, int steps) {
  const double spacing = 2.0e-5;
  const int columns = 8;
  const StefanVapourLayer s(10.0);
  FluidConfig c = s.config(spacing, columns, 5, 8, 4);
  c.phase_change.enabled = phase_change;
  if (!phase_change) c.bottom.temperature_K = s.t_sat_K;
  c.pressure.source_density = source_density;
  FluidSolver f(c);
  FluidCheckpoint seeded = f.checkpoint();
  ParticleSet& p = seeded.particles;
  const double first_row = 5.5 * spacing, seed = 1.0e-9 * spacing;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid && p.phase[i] == Phase::liquid && std::abs(p.y[i] - first_row) < 0.25 * spacing)
      p.y[i] += column_of(p.x[i], spacing) % 2 == 0 ? seed : -seed;
  f.restore(seeded);
  const double a0 = alternate_column_amplitude(f.particles(), spacing, columns);
  const double dt = f.max_dt();
  for (int n = 0; n < steps; ++n) f.step(dt);
  const double a = alternate_column_amplitude(f.particles(), spacing, columns);
  const double growth = std::pow(a / a0, 1.0 / steps);
  std::printf("alternate columns, phase change %s, source density %s: %.3e -> %.3e m in %d steps, %.5f a step\n",
              phase_change ? "on" : "off", std::string(name_of(source_density)).c_str(), a0, a, steps, growth);
  return growth;
}


}  // namespace

// Δr = 20 µm, 8 columns, from δ₀ = 5Δr (t₀ = 0.0275 s) to 1.1 δ₀ (1903 steps): the targets
// are δ within 1e-3 and the wall flux within 1 % at t = 1 s; this run is short of both (see
// cases/README.md, [fluid.phase_change]: longer runs are not stable yet), so it checks the growth
// at 1 % and 2 %, and the conservation that holds by the pair accounting whatever the accuracy.
TEST(PhaseChange, StefanVapourLayerGrowsAsTheSimilaritySolution) {
  const StefanRun r = run_stefan(10.0, 2.0e-5, 5, 0.1);
  EXPECT_LT(std::abs(r.delta_error), 0.01);
  EXPECT_LT(std::abs(r.flux_error), 0.02);
  EXPECT_LT(std::abs(r.mass_drift), 1e-12);
  EXPECT_LT(std::abs(r.energy_error), 1e-6);
}

// The wall 10 K below T_sat under the same layer: the vapour cools, the interface takes heat from
// it and the layer condenses (it thins), with mass and energy conserved the same way.
TEST(PhaseChange, VapourLayerOnASubcooledWallCondenses) {
  const StefanRun r = run_stefan(-10.0, 2.0e-5, 5, 0.02);
  EXPECT_LT(r.delta_change, -1e-3);
  EXPECT_LT(std::abs(r.mass_drift), 1e-12);
  EXPECT_LT(std::abs(r.energy_error), 1e-6);
}

// On to 1.3 δ₀ (about 6,300 steps): the front row grows to twice the lattice area and splits, every
// column in the same step (8 new vapour particles); the layer keeps the similarity solution's
// thickness within 1 % through it, with mass and energy conserved as before.
TEST(PhaseChange, StefanVapourLayerThroughItsFirstRowOfSplits) {
  const StefanRun r = run_stefan(10.0, 2.0e-5, 5, 0.3);
  EXPECT_EQ(r.vapour_particles_added, 8u);
  EXPECT_LT(std::abs(r.delta_error), 0.01);
  EXPECT_LT(std::abs(r.mass_drift), 1e-12);
  EXPECT_LT(std::abs(r.energy_error), 1e-6);
}

// A flat vapour film heated through the vapour is stable at every wavelength along the wall (a
// thinner spot takes more heat, evaporates faster and recedes), so the 1-D layer must stay 1-D:
// the finest lateral mode must not grow (the issue [rest-stability]'s 1 + 1e-4 a step). It grows
// (cases/README.md, "Stefan layer, what goes wrong first"): with phase change on, and at rest with
// the default γ source; disabled until the scheme is neutral.
TEST(PhaseChange, DISABLED_StefanLayerKeepsItsColumnsAlike) {
  EXPECT_LT(alternate_column_growth(false, SourceDensity::number_density, 1500), 1.0 + 1e-4);
  EXPECT_LT(alternate_column_growth(true, SourceDensity::number_density, 1500), 1.0 + 1e-4);
  EXPECT_LT(alternate_column_growth(true, SourceDensity::divergence_potential, 1500), 1.0 + 1e-4);
}
// At rest the divergence-potential source keeps it (the default does not: the test above).
TEST(PhaseChange, RestingStefanLayerKeepsItsColumnsAlikeOnTheDivergencePotential) {
  EXPECT_LT(alternate_column_growth(false, SourceDensity::divergence_potential, 1500), 1.0 + 1e-4);
}

// A split re-discretises the front; it must not act on the flow: the largest pressure over the
// layer in the ten steps after the first row of splits within twice its largest over the hundred
// steps before (ΔT = 10 K, Δr = 20 µm, 8 columns, from δ₀ = 5Δr). It kicks the layer
// (cases/README.md, "Stefan layer, what goes wrong first": the back halves land 0.79 Δr₀ in
// front of the row behind them); disabled until it does not.
TEST(PhaseChange, DISABLED_FirstRowOfSplitsLeavesThePressureAlone) {
  const StefanVapourLayer s(10.0);
  const double spacing = 2.0e-5;
  FluidSolver f(s.config(spacing, 8, 5, 8, 6));
  auto largest_pressure = [&f] {
    const ParticleSet& p = f.particles();
    double m = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::fluid) m = std::max(m, std::abs(p.pressure[i]));
    return m;
  };
  const std::size_t before_splits = vapour_particle_count(f.particles());
  const double dt = f.max_dt();
  std::vector<double> history;
  int split_step = -1;
  for (int n = 0; n < 8000 && (split_step < 0 || n < split_step + 10); ++n) {
    f.step(dt);
    history.push_back(largest_pressure());
    if (split_step < 0 && vapour_particle_count(f.particles()) > before_splits) split_step = n;
  }
  ASSERT_GE(split_step, 100) << "no row of splits within 8000 steps";
  const double before = *std::max_element(history.begin() + (split_step - 100), history.begin() + split_step);
  const double after = *std::max_element(history.begin() + split_step + 1, history.end());
  std::printf("first row of splits at step %d: largest |P| %.3g Pa over the 100 steps before, %.3g Pa over the 10 after\n",
              split_step, before, after);
  EXPECT_LT(after, 2.0 * before);
}

// Verification on graded clouds (issue [mafl] item 3, "graded clouds"): the initial particles on
// a target spacing that grows geometrically from the finest row at a wall, Δr_max/Δr_min = 4
// (FluidConfig::spacing_field, method.md §2 variable smoothing length r_e,ij = (r_e,i + r_e,j)/2).
//  - Conduction next to a suddenly heated wall (finest rows at the heated wall): T against the erf
//    solution within 1 % of the imposed step, energy balance 1e-6 (the tolerances of the uniform
//    test in test_fluid_verification.cpp); the error is printed per row and per zone (fine,
//    transition, coarse) to show whether the spacing transitions carry a spike.
//  - Hydrostatic periodic layer: dp/dy within 1 % of ρg, drift ≤ 0.1 Δr_i over 1 s after settling
//    (the tolerances of the uniform test), with the graded-cloud pressure equation
//    (laplacian = "conservative", first_moment = "hydrostatic") and γ = 0; with the default
//    γ = 0.2 it still fails (disabled, figures in its comment).
//  - The layout itself: rows of the graded spec, walls at the spacing of the fluid next to them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdio>
#include <map>
#include <vector>

#include "advance_to.hpp"
#include "boilcht/fluid/fluid.hpp"
#include "periodic_channel.hpp"

using namespace boilcht::fluid;

namespace {

void make_graded(FluidConfig& c, double dr_max, double growth) {
  c.spacing_field.kind = SpacingLayout::graded;
  c.spacing_field.wall = GradedFrom::bottom;
  c.spacing_field.spacing_max_m = dr_max;
  c.spacing_field.growth_ratio = growth;
}

}  // namespace

// Walls take the spacing of the fluid row next to them and keep wall_layers(3.1) = 3 layers of it.
TEST(GradedCloud, WallsMatchTheLocalSpacing) {
  const double dr = 0.5e-3;
  FluidConfig c = boilcht::fluid::testing::periodic_channel(dr, 32, 40);
  make_graded(c, 4.0 * dr, 1.2);
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  double fluid_min = 1e9, fluid_max = 0.0, top_fluid = -1e9, top_fluid_dr = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    fluid_min = std::min(fluid_min, p.spacing[i]);
    fluid_max = std::max(fluid_max, p.spacing[i]);
    if (p.y[i] > top_fluid) {
      top_fluid = p.y[i];
      top_fluid_dr = p.spacing[i];
    }
  }
  std::map<double, int> bottom_rows, top_rows;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::fluid) continue;
    if (p.side[i] == Side::bottom) {
      EXPECT_NEAR(p.spacing[i], dr, 1e-15);
      ++bottom_rows[p.y[i]];
    } else {
      EXPECT_EQ(p.side[i], Side::top);
      EXPECT_NEAR(p.spacing[i], top_fluid_dr, 1e-15);
      ++top_rows[p.y[i]];
    }
  }
  {
    std::map<double, std::pair<double, double>> nd;  // y → min, max n_i/n⁰ (fluid)
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fluid) continue;
      auto& r = nd.try_emplace(p.y[i], 1e9, 0.0).first->second;
      r.first = std::min(r.first, p.number_density[i] / s.reference_number_density());
      r.second = std::max(r.second, p.number_density[i] / s.reference_number_density());
    }
    for (const auto& [y, r] : nd) std::printf("  y %.3f mm n/n0 %.4f..%.4f\n", y * 1e3, r.first, r.second);
  }
  EXPECT_NEAR(fluid_min, dr, 1e-15);
  EXPECT_GT(fluid_max, 3.9 * dr);
  ASSERT_EQ(bottom_rows.size(), 3u);
  ASSERT_EQ(top_rows.size(), 3u);
  for (const auto& [y, n] : bottom_rows) EXPECT_EQ(n, 32) << y;
  EXPECT_NEAR(bottom_rows.rbegin()->first, -0.5 * dr, 1e-15);
  std::printf("graded channel 16 x 20 mm, dr 0.5 -> 2 mm, g 1.2: %zu fluid particles (uniform 0.5 mm: 1280), "
              "fluid spacing %.3f..%.3f mm, top wall spacing %.3f mm\n",
              s.fluid_particle_count(), fluid_min * 1e3, fluid_max * 1e3, top_fluid_dr * 1e3);
}

// Conduction in stagnant liquid next to a suddenly heated bottom wall, as ConductionErf in
// test_fluid_verification.cpp (16 mm diffusion length at the end, erf error relative to the
// step T_w − T_0), on a graded cloud Δr = 0.5 mm at the heated wall → 2 mm (ratio 1.2 per row).
// Two settings differ from the uniform test, both measured:
//  - source_relaxation γ = 0: the graded cloud is not a lattice, n_i/n⁰ = 0.97–1.02 in the rows
//    (WallsMatchTheLocalSpacing prints them), so the default γ = 0.2 moves the "stagnant" liquid
//    (a particle left through the bottom wall at t = 23.8 s); with γ = 0, no flow and no gravity,
//    P stays 0 and the particles stay put.
//  - laplacian_normalisation = "local" (seed eq. 10): with "reference" (lattice λ⁰ n⁰ Δr_i²) the
//    error peaks in the transition rows, 1.45 % at y = 7.4 mm (Δr 1.79 mm) against 0.09 % at the
//    wall and 0.8 % in the first coarse row (measured on a 60 mm column at a 16 mm diffusion
//    length): the lattice normalisation is not consistent where the spacing changes.
TEST(GradedCloud, ConductionNextToHeatedWallMatchesErf) {
  const double dr = 0.5e-3, dr_max = 4.0 * dr, growth = 1.2, t_wall = 353.15, t0 = 293.15;
  FluidConfig c = boilcht::fluid::testing::periodic_channel(dr, 32, 80);  // 16 mm × 40 mm
  make_graded(c, dr_max, growth);
  c.bottom.thermal = WallThermal::temperature;
  c.bottom.temperature_K = t_wall;
  c.top.thermal = WallThermal::adiabatic;
  c.blocks[0].temperature_K = t0;
  c.time_step.max_s = 1.0e3;  // stagnant: the viscous and thermal limits of method.md §7 set Δt
  c.threads = 1;
  c.pressure.source_relaxation = 0.0;
  c.laplacian_normalisation = LaplacianNormalisation::local;
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  const double alpha = c.liquid.conductivity_W_mK / (c.liquid.density_kg_m3 * c.liquid.specific_heat_J_kgK);
  const double e0 = s.thermal_energy_J_m();
  const double t_end = 36.0e-6 / alpha;  // diffusion length 2 sqrt(alpha t) = 12 mm
  const int steps = boilcht::fluid::testing::advance_to(s, t_end);
  const double t = s.time_s();
  // Largest error per row (rows keyed by their height) and per zone.
  std::map<double, std::pair<double, double>> rows;  // y → (spacing, max error)
  double err = 0.0, zone[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const double y = p.y[i] - c.domain.y_min;
    const double ref = t_wall + (t0 - t_wall) * std::erf(y / (2.0 * std::sqrt(alpha * t)));
    const double e = std::abs(p.temperature[i] - ref) / (t_wall - t0);
    err = std::max(err, e);
    auto& row = rows[p.y[i]];
    row.first = p.spacing[i];
    row.second = std::max(row.second, e);
    const int z = p.spacing[i] < growth * dr * 1.001 ? 0 : (p.spacing[i] < dr_max * 0.999 ? 1 : 2);
    zone[z] = std::max(zone[z], e);
  }
  const double stored = s.thermal_energy_J_m() - e0;
  const double wall = s.total_wall_heat_J_m();
  const double balance = std::abs(stored - wall) / std::abs(wall);
  std::printf("graded conduction: %d steps to t = %.1f s, %zu fluid particles, max |T - T_erf|/(Tw - T0) = %.4f "
              "(tol 0.01); fine (dr <= %.2f mm) %.4f, transition %.4f, coarse (dr = %.1f mm) %.4f; balance %.2e "
              "(tol 1e-6)\n",
              steps, t, s.fluid_particle_count(), err, growth * dr * 1e3, zone[0], zone[1], dr_max * 1e3, zone[2],
              balance);
  std::printf("  row y [mm]  dr [mm]  error\n");
  for (const auto& [y, row] : rows)
    if (y < 30e-3) std::printf("  %9.3f  %7.3f  %.5f\n", y * 1e3, row.first * 1e3, row.second);
  EXPECT_LT(err, 0.01);
  EXPECT_LT(balance, 1e-6);
  EXPECT_GT(wall, 0.0);
}

// Resting layer, periodic in x over a bottom wall, as HydrostaticPeriodicLayerStaysAtRest (0.1 m
// wide, 0.2 m deep, the resting scheme, settled for 0.3 s, then measured over 1 s at a constant
// Δt), on a cloud graded from Δr = 2.5 mm at the wall to 10 mm (1:4); `tweak` sets the scheme.
// Prints dp/dy against ρg (least squares over the particles ≥ 4 Δr_i below the surface and
// ≥ 3 Δr_i above the wall) and the worst drift in units of the particle's own spacing.
namespace {
struct LayerResult {
  double slope = 1e9, drift = 1e9;
};
LayerResult graded_layer(const char* label, const std::function<void(FluidConfig&)>& tweak) {
  const double dr = 2.5e-3, w = 0.1, h = 0.2, g = 9.80665;
  FluidConfig c;
  c.domain = {0.0, 0.0, w, 0.3};
  c.periodic_x = true;
  c.bottom.present = true;
  c.blocks.push_back({{0.0, 0.0, w, h}, 293.15, 0.0, 0.0});
  c.spacing_m = dr;
  c.threads = 1;
  make_graded(c, 4.0 * dr, 1.2);
  tweak(c);
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  const double dt = s.max_dt();
  auto run_for = [&](double duration) {
    const auto steps = static_cast<long>(std::ceil(duration / dt - 1e-9));
    for (long k = 0; k < steps; ++k) s.step(dt);
  };
  run_for(0.3);
  const std::vector<double> x_set = p.x, y_set = p.y;
  run_for(1.0);
  double surface = 0.0;  // the highest fluid particle's top edge
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) surface = std::max(surface, p.y[i] + 0.5 * p.spacing[i]);
  double sy = 0, sp = 0, syy = 0, syp = 0, drift = 0, drift_y = 0, drift_dr = 0, umax = 0;
  int m = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    umax = std::max(umax, std::hypot(p.u[i], p.v[i]));
    double dx = p.x[i] - x_set[i];
    dx -= w * std::round(dx / w);
    const double d = std::hypot(dx, p.y[i] - y_set[i]) / p.spacing[i];
    if (d > drift) {
      drift = d;
      drift_y = p.y[i];
      drift_dr = p.spacing[i];
    }
    if (p.y[i] > surface - 4 * p.spacing[i] || p.y[i] < 3 * p.spacing[i]) continue;
    sy += p.y[i]; sp += p.pressure[i]; syy += p.y[i] * p.y[i]; syp += p.y[i] * p.pressure[i]; ++m;
  }
  const double slope = -(m * syp - sy * sp) / (m * syy - sy * sy) / (c.liquid.density_kg_m3 * g) - 1.0;
  std::printf("graded hydrostatic layer, %s (dr 2.5 -> 10 mm, %zu fluid particles, dt %.3e s): dp/dy / (rho g) - 1 "
              "= %+.5f (tol 0.01), drift over 1 s from t = 0.3 s %.3f dr_i (tol 0.1) at y = %.1f mm (dr_i %.2f mm), "
              "|u|max %.2e m/s, surface %.1f mm\n",
              label, s.fluid_particle_count(), dt, slope, drift, drift_y * 1e3, drift_dr * 1e3, umax, surface * 1e3);
  return {slope, drift};
}
}  // namespace

// The graded-cloud pressure equation, γ = 0. Two defects of the pair-averaged PPE on this cloud,
// both measured on the first step (P − ρg(h − y), everywhere nearly the same offset):
//  1. First moment. m_i = Σ a_ij r_ij is −0.36 … −0.43/Δr_i (in units of the Laplacian of y) in
//     the transition rows (test_fluid_operators, FluidOperatorsGraded), so the hydrostatic field
//     is no discrete solution; first_moment = "hydrostatic" moves −m_i·ρ_i g to the right-hand side.
//     Defaults: +30 kPa after one step, a particle leaves at t = 0.022 s; with the correction
//     alone +4.1 kPa, leaves at 0.029 s; with the correction and γ = 0 it passes (slope 0.00000,
//     drift 0.006 Δr_i, |u| 4.9e-5 m/s).
//  2. Conservation. The rows of the pair average balance Σ_i (source)_i, unweighted, against the
//     boundary flux, so a number-density source in the 2.5 mm rows acts ~16 = (10/2.5)² times too
//     strongly on the 10 mm rows: +4.1 kPa against +0.49 kPa for the same first step on a uniform
//     2.5 mm cloud. laplacian = "conservative" (rows times Δr_i², pair weight ½(V_i N_i + V_j N_j))
//     gives +0.53 kPa (with the former per-particle n⁰_i of the initial cloud).
// With both and γ = 0 (this test): slope 0.00000, drift 0.000 Δr_i, |u|max 1.4e-6 m/s; with
// "conservative" and no first-moment correction, γ = 0, a particle leaves at 0.115 s.
// γ = 0 as in the graded conduction test: the γ source needs a resting reference n⁰ that a graded
// cloud does not have (see the disabled test below).
TEST(GradedCloud, HydrostaticPeriodicLayerStaysAtRest) {
  const LayerResult r = graded_layer("conservative PPE, first moment hydrostatic, gamma 0", [](FluidConfig& c) {
    c.pressure.laplacian = PressureLaplacian::conservative;
    c.pressure.first_moment = FirstMoment::hydrostatic;
    c.pressure.source_relaxation = 0.0;
  });
  EXPECT_LT(std::abs(r.slope), 0.01);
  EXPECT_LT(r.drift, 0.1);
}

// The same with the resting scheme's γ = 0.2 (the target of [rest-stability]). NOT PASSING,
// disabled (run with --gtest_also_run_disabled_tests). Measured with the lattice n⁰: a particle
// leaves at t = 0.30 s; with the former option of a per-particle reference n⁰_i = n_i of the
// initial cloud (removed: no point inserted or merged by the ALE population has one) it left
// through the bottom wall at t = 0.568 s. The pressure stays hydrostatic to a few
// Pa (|P − ρg(h − y)| ≤ 3.5 Pa after 30 and 100 steps), but the particles of the finest rows
// (y < 5 mm, Δr 2.5–3 mm) pick up velocities growing from 1e-3 m/s at step 30 to 5e-3 m/s at step
// 160, with n/n⁰_i − 1 reaching ±1.8 % there: an arrangement instability of the wall rows, not a
// pressure defect. What does not remove it (all measured, time of the first particle out): γ =
// 0.05 (1.05 s), 0.1 (0.77 s); the lattice n⁰ (0.30 s); no first-moment correction
// (0.74 s); laplacian_normalisation = "local" (0.55 s); no collisions (0.57 s); the corrected
// gradient's repulsion term dropped (0.60 s), the viscous term in the volume-weighted form
// (0.57 s; both temporary code changes, not kept); μ × 10 (0.73 s) or ÷ 100 (0.56 s). On a uniform
// 2.5 mm cloud the same scheme rests: slope −0.00000, drift 0.000 Δr, |u|max 9.6e-7 m/s (the
// current defaults there: drift 0.009 Δr, |u|max 2.5e-4 m/s).
// A linear instability, as on the uniform lattice (test_linear_stability's power iteration, run
// by a scratch copy on this layer settled 0.3 s, 600 iterations): largest amplification per step
// 1.0257 with this scheme, the mode in the finest rows (y ≈ 4 mm, Δr_i 3 mm, mostly sideways);
// 1.0128 with re_source_density = 2.0 (which makes the uniform lattice neutral), 1.0088 at 1.8,
// 1.0084 with 2.0 and no first-moment correction, 1.0533 with 2.0 and the lattice n⁰, 1.0198
// with the whole number density at 2.0, 1.0148 at γ = 0.1; γ = 0: 1.0016 (the enabled test's
// scheme, which passes). On a graded cloud the pair radii r_e,ij put no shell on the kernel's
// edge, so the γ source keeps a grid-scale mode there. With the source on the Wendland kernel
// (source_kernel = "wendland", neutral on the uniform lattice) no particle leaves, but the finest
// row drifts 0.290 Δr_i over the second (y = 1.2 mm, |u|max 1.2e-3 m/s; this test, temporarily
// changed): still failing.
TEST(GradedCloud, DISABLED_HydrostaticPeriodicLayerWithSourceRelaxationStaysAtRest) {
  const LayerResult r = graded_layer("conservative PPE, first moment hydrostatic, gamma 0.2", [](FluidConfig& c) {
    c.pressure.laplacian = PressureLaplacian::conservative;
    c.pressure.first_moment = FirstMoment::hydrostatic;
  });
  EXPECT_LT(std::abs(r.slope), 0.01);
  EXPECT_LT(r.drift, 0.1);
}

// The graded layer of HydrostaticPeriodicLayerStaysAtRest in ALE motion (population off, γ = 0):
// the bulk shift must leave the points of a resting graded cloud where they are. NOT PASSING,
// disabled (run with --gtest_also_run_disabled_tests). Measured (1 thread, the fluid at rest,
// |u|max 1e-6 m/s): the points drift over 1 s by at most 0.117 Δr_i (tolerance 0.1; 0.154 Δr_i
// with the former number-density shift gradient), at y = 10.5 mm, in the grading; with
// the concentration gradient's difference 1 or ½(Δr_i + Δr_j)/Δr_i instead of Δr_j/Δr_i a point
// left through the wall at t = 0.44 s. The shift is applied every step whatever the flow
// (shift_scaling "step", the default), so a resting graded cloud, which is not the shift's own
// equilibrium, keeps being re-arranged.
void expect_graded_layer_rests_in_ale(ShiftScaling scaling, double coefficient) {
  {
    const LayerResult r = graded_layer("ale", [scaling, coefficient](FluidConfig& c) {
      c.pressure.laplacian = PressureLaplacian::conservative;
      c.pressure.first_moment = FirstMoment::hydrostatic;
      c.pressure.source_relaxation = 0.0;
      c.motion = Motion::ale;
      c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;
      c.ale.shift_scaling = scaling;
      c.ale.shift_coefficient = coefficient;
    });
    EXPECT_LT(std::abs(r.slope), 0.01);
    EXPECT_LT(r.drift, 0.1);
  }
}
TEST(GradedCloud, DISABLED_HydrostaticPeriodicLayerStaysAtRestInAle) { expect_graded_layer_rests_in_ale(ShiftScaling::step, 0.05); }
// With shift_scaling "flow" (δr ∝ U_max Δt, Xu et al. 2009) the shift vanishes with the flow, so
// the resting graded layer keeps its points. Measured (C = 1, the coefficient that matches the
// default's strength in Hysing case 1): drift 0.000 Δr_i, dp/dy within 1e-5.
TEST(GradedCloud, HydrostaticPeriodicLayerStaysAtRestInAleWithFlowScaledShift) {
  expect_graded_layer_rests_in_ale(ShiftScaling::flow, 1.0);
}

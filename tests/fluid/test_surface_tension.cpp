// Interface-geometry operator (surface_tension.hpp) alone, on a circular interface laid on
// the square lattice: a bubble (vapour inside) and a drop (liquid inside) of radius R = 8, 16 and
// 32 Δr. Checked against the exact geometry:
//  - the interface measure Σ |∇C_i| Δr² over the band equals the perimeter 2πR;
//  - the |∇C|-weighted mean curvature (what sets the pressure jump of a resting interface), with
//    the options the solver uses, is −1/R for the bubble and +1/R for the drop;
//  - the colour gradient has no resultant over the closed interface (Σ ∇C_i Δr² = 0) and the
//    normal points into the liquid;
//  - the capillary time step against method.md §7 (3.6e-5 s at Δr = 0.1 mm);
//  - κ is left undefined (0 when nothing fills it) where the band does not span the plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "particles/kernel.hpp"
#include "particles/neighbour_search.hpp"
#include "interface/surface_tension.hpp"

using namespace boilcht::fluid;

namespace {
struct CircleResult {
  double measure_rel;     // Σ|∇C|Δr² / (2πR) − 1
  double curvature_rel;   // weighted mean κ / (±1/R) − 1
  double curvature_rms;   // rms of (κ_i R ∓ 1) over the band, |∇C|-weighted
  double resultant_rel;   // |Σ ∇C Δr²| / Σ |∇C| Δr² (a closed interface: 0)
  double into_liquid;     // |∇C|-weighted mean of n̂·r̂ × (+1 bubble, −1 drop): 1 when n̂ points into the liquid
};

CircleResult circle(int r_over_dr, bool bubble, double ratio, const SurfaceTensionOptions& opt = {}) {
  const double dr = 1.0e-4, radius = r_over_dr * dr;
  const int half = 2 * r_over_dr;
  std::vector<double> x, y, s;
  std::vector<Phase> phase;
  std::vector<Kind> kind;
  for (int i = -half; i < half; ++i)
    for (int j = -half; j < half; ++j) {
      const double px = (i + 0.5) * dr, py = (j + 0.5) * dr;
      x.push_back(px);
      y.push_back(py);
      s.push_back(dr);
      const bool inside = std::hypot(px, py) < radius;
      phase.push_back(inside == bubble ? Phase::vapour : Phase::liquid);
      kind.push_back(Kind::fluid);
    }
  NeighbourList list;
  const std::vector<double> search(x.size(), ratio * dr);
  list.build(x, y, search, Periodicity{});
  const Kernel kernel = Kernel(KernelType::seed);
  const Cloud c{x, y, s, &list, Periodicity{}, kernel};
  InterfaceGeometry g;
  interface_geometry(c, ratio, phase, kind, opt, g);
  const double kappa_exact = bubble ? -1.0 / radius : 1.0 / radius;
  double measure = 0, wk = 0, w = 0, wk2 = 0, sgx = 0, sgy = 0, nr = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!g.band[i]) continue;
    const double gm = std::hypot(g.colour_grad_x[i], g.colour_grad_y[i]);
    measure += gm * dr * dr;
    wk += gm * g.curvature[i];
    w += gm;
    const double e = g.curvature[i] / kappa_exact - 1.0;
    wk2 += gm * e * e;
    sgx += g.colour_grad_x[i] * dr * dr;
    sgy += g.colour_grad_y[i] * dr * dr;
    const double r = std::hypot(x[i], y[i]);
    nr += (g.colour_grad_x[i] * x[i] + g.colour_grad_y[i] * y[i]) / r * (bubble ? 1.0 : -1.0);
  }
  return {measure / (2.0 * std::numbers::pi * radius) - 1.0, wk / w / kappa_exact - 1.0, std::sqrt(wk2 / w),
          std::hypot(sgx, sgy) / measure, nr / w};
}
}  // namespace

// The colour gradient alone (sharp colour, no smoothing): its interface measure and its sign.
// Measured: measure −1.30 / −1.21 / −1.26 % at R/Δr = 8 / 16 / 32, n̂·r̂ 0.97–0.98.
TEST(SurfaceTension, SharpColourGradientMeasuresThePerimeter) {
  SurfaceTensionOptions sharp;
  sharp.colour_smoothing_passes = 0;
  for (const bool bubble : {true, false})
    for (const int m : {8, 16, 32}) {
      const CircleResult r = circle(m, bubble, 2.1, sharp);
      std::printf("sharp %s R/dr = %2d: measure %+.4f, resultant %.1e, n.r %.3f\n", bubble ? "bubble" : "drop  ", m,
                  r.measure_rel, r.resultant_rel, r.into_liquid);
      EXPECT_LT(std::abs(r.measure_rel), 0.02);
      EXPECT_LT(r.resultant_rel, 1e-10);
      EXPECT_GT(r.into_liquid, 0.9) << "the normal must point into the liquid";
    }
}

// The curvature the solver's capillary jump uses (the default options: two colour-smoothing
// passes, two κ passes). The particle-by-particle curvature is noisy (rms printed): the lattice
// samples the circle as a staircase, an absolute noise that does not fall with refinement; the
// jump of a resting interface is set by the mean, the noise drives parasitic currents, which the
// static-bubble test measures. Measured: mean −0.45 / −0.76 / +0.65 %, rms 0.09 / 0.44 / 1.10 at
// R/Δr = 8 / 16 / 32 (the sharp colour gives rms 0.26 / 0.87 / 2.2).
TEST(SurfaceTension, DefaultMeanCurvatureOfACircle) {
  for (const bool bubble : {true, false})
    for (const int m : {8, 16, 32}) {
      const CircleResult r = circle(m, bubble, 2.1);
      std::printf("default %s R/dr = %2d: mean curvature %+.4f, rms %.4f, n.r %.3f\n", bubble ? "bubble" : "drop  ",
                  m, r.curvature_rel, r.curvature_rms, r.into_liquid);
      EXPECT_LT(std::abs(r.curvature_rel), 0.01);
      EXPECT_GT(r.into_liquid, 0.9) << "the normal must point into the liquid";
    }
}

TEST(SurfaceTension, CapillaryTimeStepMatchesMethodTable) {
  // method.md §7: 3.6e-5 s at Δr = 0.1 mm, 1.27e-5 s at 0.05 mm (water/steam, σ = 0.0589 N/m).
  EXPECT_NEAR(capillary_time_step(958.37, 0.5977, 1.0e-4, 0.05891682), 3.6e-5, 0.05e-5);
  EXPECT_NEAR(capillary_time_step(958.37, 0.5977, 0.5e-4, 0.05891682), 1.27e-5, 0.01e-5);
}

// Wall adhesion (WallAdhesion, method.md §4) on a straight interface x = 0 standing on a bottom
// wall (one wall layer at y = −Δr/2, normal +y, depth Δr/2), vapour at x < 0, liquid at x > 0:
// the natural normal is +x (into the liquid); in the first fluid row the band normals become
// t_w sin θ − n_w cos θ = (sin θ, −cos θ) (t_w = +x, into the liquid), θ through the liquid; the
// rows above keep the colour gradient's normal, and θ = 90° changes nothing.
TEST(SurfaceTension, WallAdhesionSetsTheFirstRowNormalsFromTheContactAngle) {
  const double dr = 1.0e-4, ratio = 2.1;
  std::vector<double> x, y, s, nx, ny, depth;
  std::vector<Phase> phase;
  std::vector<Kind> kind;
  for (int j = -1; j < 12; ++j)
    for (int i = -10; i < 10; ++i) {
      x.push_back((i + 0.5) * dr);
      y.push_back((j + 0.5) * dr);
      s.push_back(dr);
      const bool wall = j < 0;
      kind.push_back(wall ? Kind::wall : Kind::fluid);
      phase.push_back(!wall && i < 0 ? Phase::vapour : Phase::liquid);
      nx.push_back(0.0);
      ny.push_back(wall ? 1.0 : 0.0);
      depth.push_back(wall ? 0.5 * dr : 0.0);
    }
  NeighbourList list;
  const std::vector<double> search(x.size(), ratio * dr);
  list.build(x, y, search, Periodicity{});
  const Cloud c{x, y, s, &list, Periodicity{}, Kernel(KernelType::seed)};
  InterfaceGeometry plain;
  interface_geometry(c, ratio, phase, kind, SurfaceTensionOptions{}, plain);
  for (const double theta_deg : {45.0, 90.0, 120.0}) {
    const double theta = theta_deg * std::numbers::pi / 180.0;
    InterfaceGeometry g;
    interface_geometry(c, ratio, phase, kind, SurfaceTensionOptions{}, WallAdhesion{theta, nx, ny, depth, 1.0, {}}, g);
    int first_row = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!g.band[k] || std::abs(x[k]) > 6.0 * dr) continue;  // away from the side edges of the patch
      if (y[k] < dr) {
        ++first_row;
        EXPECT_NEAR(g.normal_x[k], std::sin(theta), 1e-12) << theta_deg;
        EXPECT_NEAR(g.normal_y[k], -std::cos(theta), 1e-12) << theta_deg;
      } else {
        EXPECT_EQ(g.normal_x[k], plain.normal_x[k]);
        EXPECT_EQ(g.normal_y[k], plain.normal_y[k]);
      }
    }
    EXPECT_GT(first_row, 0);
  }
}

// A liquid–vapour interface across a row of particles that zig-zags by ±0.02 Δr: every band
// particle's band neighbours lie near one line, so −∇·n̂ is ill-posed there. Without the
// spanning check (min_conditioning 0) the corrected gradient returns |κ|Δr up to 46 (measured);
// with the default every band κ is undefined and, no particle having a defined neighbour, 0.
TEST(SurfaceTension, CurvatureIsUndefinedWhereTheBandDoesNotSpanThePlane) {
  std::vector<double> x, y, s;
  std::vector<Phase> phase;
  std::vector<Kind> kind;
  for (int i = 0; i < 12; ++i) {
    x.push_back(i);
    y.push_back(i % 2 ? 0.02 : -0.02);
    s.push_back(1.0);
    phase.push_back(i < 6 ? Phase::liquid : Phase::vapour);
    kind.push_back(Kind::fluid);
  }
  NeighbourList list;
  list.build(x, y, std::vector<double>(x.size(), 3.2), Periodicity{});
  const Kernel kernel = Kernel(KernelType::seed);
  const Cloud c{x, y, s, &list, Periodicity{}, kernel};
  auto largest = [&](double min_conditioning, int& band, int& defined) {
    SurfaceTensionOptions o;
    o.min_conditioning = min_conditioning;
    InterfaceGeometry g;
    interface_geometry(c, 2.1, phase, kind, o, g);
    double k = 0.0;
    band = defined = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      k = std::max(k, std::abs(g.curvature[i]));
      band += g.band[i];
      defined += g.curvature_defined[i];
    }
    return k;
  };
  int band = 0, defined = 0;
  EXPECT_GT(largest(0.0, band, defined), 10.0);
  EXPECT_EQ(defined, band);
  EXPECT_EQ(largest(SurfaceTensionOptions{}.min_conditioning, band, defined), 0.0);
  EXPECT_GT(band, 0);
  EXPECT_EQ(defined, 0);
}

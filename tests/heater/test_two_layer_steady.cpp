// Verification 3 (+5): two layers, generation q in the upper layer A only, steady state.
// y from the bottom: layer B (unheated, k_B, thickness L_B) on the bottom face at T_b, layer A
// (heated, k_A, L_A) under the top face at T_t. Steady profile (piecewise quadratic):
//   B: T = T_b + a y,     A: T = T_i + (k_B a / k_A)(y - L_B) - q (y - L_B)^2 / (2 k_A),
//   T_i = T_b + a L_B,    a = (T_t - T_b + q L_A^2 / (2 k_A)) / (L_B + k_B L_A / k_A)
// (temperature and flux continuous at the interface). Layers of different conductivity and
// cell size meet at y = L_B: the series conductance is exercised. Run to 60 diffusion times.
// Tolerance: max |T - T_exact| at cell centres <= 2e-3 of the temperature span, and the error
// falls by >= 3 (second order) when the grid is refined twice.
#include <gtest/gtest.h>

#include <cmath>

#include "heater_test_support.hpp"

namespace boilcht::heater {
namespace {

using testing::layer;

constexpr double kLA = 2e-4, kKA = 20.0, kLB = 8e-4, kKB = 2.0, kQ = 1e9;
constexpr double kTb = 310.0, kTt = 300.0, kRhoC = 1e6;

double exact(double y) {
  const double a = (kTt - kTb + kQ * kLA * kLA / (2 * kKA)) / (kLB + kKB * kLA / kKA);
  if (y <= kLB) return kTb + a * y;
  const double s = y - kLB;
  return kTb + a * kLB + kKB * a / kKA * s - kQ * s * s / (2 * kKA);
}

double max_error(int refine, double* span_out) {
  HeaterConfig c;
  c.width_m = 1e-3;
  c.cells_x = 2;
  c.initial_temperature_K = 300.0;
  c.layers = {layer("A", kLA, 5 * refine, kRhoC, 1.0, kKA, true),
              layer("B", kLB, 8 * refine, kRhoC, 1.0, kKB, false)};
  c.power.power_density_W_m3 = kQ;
  c.top = testing::face_temperature(kTt);
  c.bottom = testing::face_temperature(kTb);
  c.solver.rtol = 1e-9;
  c.solver.atol_K = 1e-10;
  HeaterSolver h(c);
  const double t_diff = kLB * kLB * kRhoC / kKB;  // slowest layer
  testing::run_checking_balance(h, 60 * t_diff, 12);
  const HeaterMesh& m = h.mesh();
  double err = 0.0, lo = 1e300, hi = -1e300;
  for (int j = 0; j < m.ny; ++j) {
    const double y = 0.5 * (m.y_faces_m[j] + m.y_faces_m[j + 1]);
    const double te = exact(y);
    lo = std::min(lo, te);
    hi = std::max(hi, te);
    for (int i = 0; i < m.nx; ++i) err = std::max(err, std::abs(h.temperature()[m.cell(i, j)] - te));
  }
  *span_out = hi - lo;
  std::printf("[test3] cells A %d, B %d: max |T - T_exact| = %.3e K (span %.4g K), balance %.1e\n",
              5 * refine, 8 * refine, err, hi - lo, h.energy().balance_rel());
  testing::print_statistics("two-layer steady", h);
  return err;
}

TEST(TwoLayerSteady, PiecewiseQuadraticProfile) {
  double span = 0.0;
  const double e1 = max_error(2, &span);
  const double e2 = max_error(4, &span);
  EXPECT_LE(e2 / span, 2e-3);
  EXPECT_GE(e1 / e2, 3.0);
}

}  // namespace
}  // namespace boilcht::heater

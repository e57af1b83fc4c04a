// Verification 4 (+5): 2-D steady field. Slab 0 <= x <= W (periodic), 0 <= y <= H, uniform
// generation g, bottom y = 0 at T0, top heat flux out q(x) = q_u + q_a cos(kappa x),
// kappa = 2 pi / W (coupled face, one value per top cell = the cell average of q(x)).
// Separable steady solution:
//   T = T0 + ((g H - q_u)/k) y - g y^2/(2k) + A cos(kappa x) sinh(kappa y),
//   A = -q_a / (k kappa cosh(kappa H))
// (k dT/dy = -q(x) at y = H). Tolerance on a 32 x 16 grid: cell-centre temperatures within
// 3e-3 and top-face temperatures within 4e-3 of the temperature span; on 64 x 32 both within
// 1e-3, the cell error falling by >= 3 (second order).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "heater_test_support.hpp"

namespace boilcht::heater {
namespace {

using testing::layer;

constexpr double kW = 1e-3, kH = 5e-4, kK = 10.0, kRhoC = 1e6, kG = 1e8;
constexpr double kQu = 2e4, kQa = 3e4, kT0 = 300.0;
const double kKappa = 2 * std::numbers::pi / kW;

double exact(double x, double y) {
  const double A = -kQa / (kK * kKappa * std::cosh(kKappa * kH));
  return kT0 + (kG * kH - kQu) / kK * y - kG * y * y / (2 * kK) +
         A * std::cos(kKappa * x) * std::sinh(kKappa * y);
}

double run(int nx, int ny, double tol_face) {
  HeaterConfig c;
  c.width_m = kW;
  c.cells_x = nx;
  c.periodic_sides = true;
  c.initial_temperature_K = kT0;
  c.layers = {layer("slab", kH, ny, kRhoC, 1.0, kK, true)};
  c.power.power_density_W_m3 = kG;
  c.top.bc = FaceBc::coupled;
  c.bottom = testing::face_temperature(kT0);
  c.solver.rtol = 1e-9;
  c.solver.atol_K = 1e-10;
  HeaterSolver h(c);
  const HeaterMesh& m = h.mesh();
  std::vector<double> q(nx);
  for (int i = 0; i < nx; ++i) {
    const double a = m.x_faces_m[i], b = m.x_faces_m[i + 1];
    q[i] = kQu + kQa * (std::sin(kKappa * b) - std::sin(kKappa * a)) / (kKappa * (b - a));
  }
  h.set_top_heat_flux(q);
  testing::run_checking_balance(h, 60 * kH * kH * kRhoC / kK, 12);
  double err = 0.0, lo = 1e300, hi = -1e300;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double x = 0.5 * (m.x_faces_m[i] + m.x_faces_m[i + 1]);
      const double y = 0.5 * (m.y_faces_m[j] + m.y_faces_m[j + 1]);
      const double te = exact(x, y);
      lo = std::min(lo, te);
      hi = std::max(hi, te);
      err = std::max(err, std::abs(h.temperature()[m.cell(i, j)] - te));
    }
  double err_face = 0.0;
  const auto tf = h.top_face_temperature();
  for (int i = 0; i < nx; ++i)
    err_face = std::max(err_face, std::abs(tf[i] - exact(0.5 * (m.x_faces_m[i] + m.x_faces_m[i + 1]), kH)));
  const double span = hi - lo;
  std::printf("[test4] %d x %d: max |T - T_exact|/span = %.3e (cells), %.3e (top face); span %.4g K, "
              "balance %.1e\n",
              nx, ny, err / span, err_face / span, span, h.energy().balance_rel());
  testing::print_statistics("periodic cosine flux", h);
  EXPECT_LE(err_face / span, tol_face);
  return err / span;
}

TEST(PeriodicCosineFlux, SeparableSteadySolution) {
  const double e1 = run(32, 16, 4e-3);
  const double e2 = run(64, 32, 1e-3);
  EXPECT_LE(e1, 3e-3);
  EXPECT_LE(e2, 1e-3);
  EXPECT_GE(e1 / e2, 3.0);
}

}  // namespace
}  // namespace boilcht::heater

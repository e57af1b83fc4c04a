// Verification 2 (+5): slab 0 <= y <= L, y = 0 insulated, y = L convective (Bi = hL/k) or at
// fixed temperature (Bi -> infinity), q''' = q0 e^{t/tau}, T(y, 0) = T_inf: verification.md 5.1,
//   theta(y,t) = (q0 L^2/k) sum_n a_n cos(l_n y/L) [e^{Fo/tau*} - e^{-l_n^2 Fo}] / (1/tau* + l_n^2)
// with l_n tan l_n = Bi and a_n = 2 sin l_n / (l_n + sin l_n cos l_n). The e^{Fo/tau*} part is
// summed in closed form (the long-time asymptote of 5.1),
//   (q0 tau / rho c) e^{t/tau} [1 - C cosh(y/sqrt(alpha tau))],  C = Bi/(m sinh m + Bi cosh m),
// so only the fast-decaying e^{-l^2 Fo} series is summed term by term (to machine precision).
// Checks at Fo = 1, tau* = 0.25 on three uniform grids: mean-temperature rise within 1e-3
// relative on the finest, observed order of the face flux (fixed T) / face temperature and
// flux (convection) >= 1.8. Time error is made negligible with rtol = 1e-10.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "heater_test_support.hpp"
#include "slab_exact.hpp"

namespace boilcht::heater {
namespace {

using testing::layer;

using namespace slab;

struct Run {
  double mean_rise, face_rise, face_flux, balance;
};

Run run_slab(double bi, int cells) {
  HeaterConfig c;
  c.width_m = 1e-3;
  c.cells_x = 1;
  c.initial_temperature_K = kTinf;
  c.layers = {layer("slab", kL, cells, kRho, kCp, kK, true)};
  c.power.shape = PowerShape::exponential;
  c.power.power_density_W_m3 = kQ0;
  c.power.period_s = kTau;
  c.top = std::isinf(bi) ? testing::face_temperature(kTinf) : testing::face_convection(bi * kK / kL, kTinf);
  c.solver.rtol = 1e-10;
  c.solver.atol_K = 1e-12;
  HeaterSolver h(c);
  testing::run_checking_balance(h, kTEnd, 10);
  return {h.mean_temperature() - kTinf, h.top_face_temperature()[0] - kTinf, h.wall_heat_flux_W_m2(),
          h.energy().balance_rel()};
}

TEST(SlabEigenSeries, ClosedFormVanishesAtTimeZero) {
  // Self-check of the closed form: theta(y, 0) = 0 (the series cancels the asymptote) to the
  // truncation of 400 terms.
  for (double bi : {0.1, 1.0, 10.0, std::numeric_limits<double>::infinity()})
    EXPECT_NEAR(slab_exact(bi, 0.0).mean_rise, 0.0, 1e-7 * kQ0 * kL * kL / kK) << bi;
}

void check_bi(double bi) {
  const Exact ex = slab_exact(bi, kTEnd);
  const int grids[3] = {10, 20, 40};
  double err_mean[3], err_face_t[3], err_flux[3];
  for (int g = 0; g < 3; ++g) {
    const Run r = run_slab(bi, grids[g]);
    err_mean[g] = std::abs(r.mean_rise / ex.mean_rise - 1.0);
    err_face_t[g] = std::abs(r.face_rise - ex.face_rise) / ex.mean_rise;
    err_flux[g] = std::abs(r.face_flux / ex.face_flux - 1.0);
    std::printf("[test2] Bi=%-5s cells %3d  mean rise err %.3e  face T err %.3e  face flux err %.3e  "
                "balance %.1e\n",
                std::isinf(bi) ? "inf" : std::to_string(bi).substr(0, 4).c_str(), grids[g],
                err_mean[g], err_face_t[g], err_flux[g], r.balance);
  }
  auto order = [](const double* e, int g) { return std::log2(e[g] / e[g + 1]); };
  std::printf("[test2] Bi=%-5s observed order: mean %.2f %.2f  face T %.2f %.2f  face flux %.2f %.2f"
              "  (exact: mean rise %.6g K, face rise %.6g K, flux %.6g W/m2)\n",
              std::isinf(bi) ? "inf" : std::to_string(bi).substr(0, 4).c_str(), order(err_mean, 0),
              order(err_mean, 1), std::isinf(bi) ? 0.0 : order(err_face_t, 0),
              std::isinf(bi) ? 0.0 : order(err_face_t, 1), order(err_flux, 0), order(err_flux, 1),
              ex.mean_rise, ex.face_rise, ex.face_flux);
  EXPECT_LE(err_mean[2], 1e-3);
  EXPECT_GE(order(err_flux, 1), 1.8);
  if (!std::isinf(bi)) {
    EXPECT_GE(order(err_face_t, 1), 1.8);
  }
}

TEST(SlabEigenSeries, TopFixedTemperature) { check_bi(std::numeric_limits<double>::infinity()); }
TEST(SlabEigenSeries, TopConvectiveBi0p1) { check_bi(0.1); }
TEST(SlabEigenSeries, TopConvectiveBi1) { check_bi(1.0); }
TEST(SlabEigenSeries, TopConvectiveBi10) { check_bi(10.0); }

}  // namespace
}  // namespace boilcht::heater

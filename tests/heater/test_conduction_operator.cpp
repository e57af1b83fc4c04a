// Unit: series conductances, the analytic Jacobian and the energy invariant of the operator.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "conduction_operator.hpp"
#include "heater_mesh.hpp"
#include "heater_test_support.hpp"

namespace boilcht::heater {
namespace {

using testing::layer;

HeaterConfig two_layer_2d(bool periodic) {
  HeaterConfig c;
  c.width_m = 1e-3;
  c.cells_x = 5;
  c.periodic_sides = periodic;
  c.layers = {layer("film", 1e-5, 3, 8000, 500, 70, true, 1.3),
              layer("substrate", 1e-3, 6, 3000, 800, 1.5, false, 1.2)};
  c.top = testing::face_convection(2e4, 350);
  c.bottom = testing::face_temperature(290);
  return c;
}

TEST(ConductionOperator, SeriesConductanceIsTheHarmonicRule) {
  // Two half cells in series: 1/G = d1/(2 k1 L) + d2/(2 k2 L).
  EXPECT_DOUBLE_EQ(series_conductance(2.0, 1e-3, 10.0, 4e-3, 1.0), 2.0 / (0.5e-4 + 2e-3));
  // Same material and size: k L / d.
  EXPECT_DOUBLE_EQ(series_conductance(1.0, 1e-3, 5.0, 1e-3, 5.0), 5.0 / 1e-3);
}

TEST(ConductionOperator, InterfaceConductanceAppearsInTheJacobian) {
  const HeaterConfig c = two_layer_2d(false);
  const HeaterMesh m = build_heater_mesh(c);
  const ConductionOperator op(c, m);
  // Rows 0-5 are the substrate (bottom up), 6-8 the film: rows 5 and 6 meet at the interface.
  const int j_sub_top = 5, j_film_bottom = 6;
  const double dy_s = m.y_faces_m[j_sub_top + 1] - m.y_faces_m[j_sub_top];
  const double dy_f = m.y_faces_m[j_film_bottom + 1] - m.y_faces_m[j_film_bottom];
  const double dx = c.width_m / c.cells_x;
  const double G = dx / (0.5 * dy_s / 1.5 + 0.5 * dy_f / 70.0);
  const int a = op.layout().theta(m.cell(2, j_sub_top));
  const int b = op.layout().theta(m.cell(2, j_film_bottom));
  const CscMatrix& J = op.jacobian();
  double jab = 0.0;
  for (auto k = J.col_ptr[b]; k < J.col_ptr[b + 1]; ++k)
    if (J.row_idx[k] == a) jab = J.values[k];
  EXPECT_NEAR(jab, G / op.capacity()[m.cell(2, j_sub_top)], 1e-12 * std::abs(jab));
}

TEST(ConductionOperator, JacobianMatchesTheRatesAndConservesEnergy) {
  for (bool periodic : {false, true}) {
    const HeaterConfig c = two_layer_2d(periodic);
    const HeaterMesh m = build_heater_mesh(c);
    const ConductionOperator op(c, m);
    const StateLayout& L = op.layout();
    const int n = L.size();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::vector<double> y(n), v(n), f0(n), f1(n), jv(n);
    for (int k = 0; k < n; ++k) {
      y[k] = u(rng);
      v[k] = u(rng);
    }
    // The RHS is affine in y: f(y + v) - f(y) = J v exactly (up to round-off).
    std::vector<double> yv(n);
    for (int k = 0; k < n; ++k) yv[k] = y[k] + v[k];
    op.rates(0.0, 3e9, y.data(), f0.data());
    op.rates(0.0, 3e9, yv.data(), f1.data());
    op.jacobian().multiply(v.data(), jv.data());
    for (int k = 0; k < n; ++k) EXPECT_NEAR(f1[k] - f0[k], jv[k], 1e-8 * (1.0 + std::abs(jv[k]))) << k;
    // w^T f = 0: generated = stored + out holds for the rates themselves.
    double inv = -f0[L.generated()], scale = std::abs(f0[L.generated()]);
    for (int i = 0; i < L.nx; ++i) inv += f0[L.top_energy(i)] + f0[L.bottom_energy(i)];
    for (int cc = 0; cc < L.cells; ++cc) {
      inv += op.capacity()[cc] * f0[L.theta(cc)];
      scale += std::abs(op.capacity()[cc] * f0[L.theta(cc)]);
    }
    EXPECT_LE(std::abs(inv), 1e-13 * scale);
    // Bandwidth nx (the state layout's purpose).
    EXPECT_LE(op.jacobian().lower_bandwidth(), L.nx);
    EXPECT_LE(op.jacobian().upper_bandwidth(), L.nx);
  }
}

}  // namespace
}  // namespace boilcht::heater

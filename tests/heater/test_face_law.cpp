// Unit: a law on the wetted face (bc = law). A linear law q = h (T_face − T∞) is the convection
// condition, so the two must give the same temperatures; for a nonlinear law (radiation to
// surroundings, q = εσ(T⁴ − T∞⁴)) the Jacobian's face entries must be the derivative of the rates
// and the energy invariant must hold for the rates; a law that cannot be evaluated is a
// recoverable failure, and a face law without a law set is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "conduction_operator.hpp"
#include "heater_mesh.hpp"
#include "heater_test_support.hpp"

namespace boilcht::heater {
namespace {

using testing::layer;

struct Linear final : FaceLaw {
  double h, ambient;
  Linear(double h_, double a) : h(h_), ambient(a) {}
  bool evaluate(double, const double* T, int n, double* q, double* dq) const override {
    for (int i = 0; i < n; ++i) {
      q[i] = h * (T[i] - ambient);
      dq[i] = h;
    }
    return true;
  }
};

// Radiation with a strong emissivity-like constant, to make the law stiff enough to matter.
struct Radiation final : FaceLaw {
  double c = 5.67e-8 * 50.0, ambient = 300.0;
  bool evaluate(double, const double* T, int n, double* q, double* dq) const override {
    for (int i = 0; i < n; ++i) {
      q[i] = c * (std::pow(T[i], 4) - std::pow(ambient, 4));
      dq[i] = 4.0 * c * std::pow(T[i], 3);
    }
    return true;
  }
};

struct Refusing final : FaceLaw {
  bool evaluate(double, const double*, int, double*, double*) const override { return false; }
};

HeaterConfig film_on_substrate(FaceConfig top);

HeaterConfig film_with_law() {
  FaceConfig law;
  law.bc = FaceBc::law;
  return film_on_substrate(law);
}

HeaterConfig film_on_substrate(FaceConfig top) {
  HeaterConfig c;
  c.width_m = 1e-3;
  c.cells_x = 3;
  c.layers = {layer("film", 2e-5, 4, 21450, 133, 71.6, true), layer("substrate", 1e-3, 12, 2200, 740, 1.38, false, 1.2)};
  c.power.shape = PowerShape::constant;
  c.power.power_density_W_m3 = 5e10;
  c.top = top;
  c.solver.rtol = 1e-9;
  c.solver.atol_K = 1e-9;
  return c;
}

// The operator of film_with_law(), with `law` on its top face.
struct LawOperator {
  explicit LawOperator(const FaceLaw& law) { op.set_top_face_law(law); }
  HeaterConfig config = film_with_law();
  HeaterMesh mesh = build_heater_mesh(config);
  ConductionOperator op{config, mesh};
};

TEST(FaceLaw, ALinearLawIsTheConvectionCondition) {
  HeaterSolver convective(film_on_substrate(testing::face_convection(2e4, 300.0)));
  HeaterSolver with_law(film_with_law());
  const Linear linear(2e4, 300.0);
  with_law.set_top_face_law(linear);
  for (double t : {1e-3, 1e-2, 5e-2}) {
    convective.advance_to(t);
    with_law.advance_to(t);
    for (std::size_t c = 0; c < convective.temperature().size(); ++c)
      EXPECT_NEAR(with_law.temperature()[c], convective.temperature()[c], 1e-6) << c << " at " << t;
    EXPECT_NEAR(with_law.top_face_temperature()[1], convective.top_face_temperature()[1], 1e-6);
    EXPECT_NEAR(with_law.wall_heat_flux_W_m2() / convective.wall_heat_flux_W_m2(), 1.0, 1e-8);
    EXPECT_LE(with_law.energy().balance_rel(), 1e-12);
  }
}

TEST(FaceLaw, JacobianIsTheDerivativeOfTheRatesAndEnergyIsConserved) {
  const Radiation radiation;
  LawOperator law(radiation);
  ConductionOperator& op = law.op;
  const StateLayout& L = op.layout();
  const int n = L.size();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(100.0, 900.0);
  std::vector<double> y(n, 0.0), f0(n), f1(n), jv(n), yv(n), v(n, 0.0);
  for (int cc = 0; cc < L.cells; ++cc) y[L.theta(cc)] = u(rng);
  ASSERT_TRUE(op.refresh_face_law_jacobian(0.0, y.data()));
  ASSERT_TRUE(op.rates(0.0, 0.0, y.data(), f0.data()));
  // Perturb one top cell: the change of every rate is J's column times the step (first order).
  const int top = L.theta(op.top_faces()[1].cell);
  const double step = 1e-4;
  v[top] = step;
  for (int k = 0; k < n; ++k) yv[k] = y[k] + v[k];
  ASSERT_TRUE(op.rates(0.0, 0.0, yv.data(), f1.data()));
  op.jacobian().multiply(v.data(), jv.data());
  for (int k = 0; k < n; ++k) EXPECT_NEAR(f1[k] - f0[k], jv[k], 1e-6 * std::abs(jv[k]) + 1e-9) << k;
  // w^T f = 0 for the law's rates too.
  double inv = -f0[L.generated()], scale = 0.0;
  for (int i = 0; i < L.nx; ++i) inv += f0[L.top_energy(i)] + f0[L.bottom_energy(i)];
  for (int cc = 0; cc < L.cells; ++cc) {
    inv += op.capacity()[cc] * f0[L.theta(cc)];
    scale += std::abs(op.capacity()[cc] * f0[L.theta(cc)]);
  }
  EXPECT_LE(std::abs(inv), 1e-13 * scale);
}

TEST(FaceLaw, AnUnusableLawIsARecoverableFailureAndAMissingOneIsRefused) {
  const Refusing refusing;
  LawOperator law(refusing);
  const HeaterConfig& c = law.config;
  std::vector<double> y(static_cast<std::size_t>(law.op.layout().size()), 0.0), f(y.size());
  EXPECT_FALSE(law.op.rates(0.0, 0.0, y.data(), f.data()));
  HeaterSolver unset(c);
  EXPECT_THROW(unset.advance_to(1e-3), ConfigError);
  HeaterSolver failing(c);
  failing.set_top_face_law(refusing);
  EXPECT_THROW(failing.advance_to(1e-3), SolverFailure);
}

}  // namespace
}  // namespace boilcht::heater

// Test support: the slab of verification.md §5.1 (y = 0 insulated, y = L convective with Bi = hL/k,
// or fixed temperature for Bi = inf; q''' = q0 e^{t/tau}; T(y,0) = T_inf) in closed form:
// the long-time asymptote plus the fast-decaying eigen-series, summed to machine precision.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

namespace boilcht::heater::slab {

constexpr double kL = 1e-3, kK = 20.0, kRho = 8000.0, kCp = 500.0, kQ0 = 1e8;
constexpr double kAlpha = kK / (kRho * kCp);
constexpr double kTauStar = 0.25;
constexpr double kTau = kTauStar * kL * kL / kAlpha;
constexpr double kTEnd = kL * kL / kAlpha;  // Fo = 1
constexpr double kTinf = 300.0;

// Root of l sin l - Bi cos l = 0 in ((n-1) pi, (n-1/2) pi), by bisection (bracketed: the
// function changes sign between the ends, whose signs alternate with n).
inline double eigenvalue(int n, double bi) {
  const double pi = std::numbers::pi;
  if (std::isinf(bi)) return (n - 0.5) * pi;
  double a = (n - 1) * pi, b = (n - 0.5) * pi;
  auto f = [bi](double l) { return l * std::sin(l) - bi * std::cos(l); };
  const bool left_negative = f(a) < 0.0 || (f(a) == 0.0 && f(b) > 0.0);
  for (int it = 0; it < 200 && b - a > 4 * std::numeric_limits<double>::epsilon() * b; ++it) {
    const double m = 0.5 * (a + b);
    ((f(m) < 0.0) == left_negative ? a : b) = m;
  }
  return 0.5 * (a + b);
}

struct Exact {
  double mean_rise, face_rise, face_flux;
};

inline Exact slab_exact(double bi, double t) {
  const double fo = kAlpha * t / (kL * kL);
  const double m = kL / std::sqrt(kAlpha * kTau);
  const double c = std::isinf(bi) ? 1.0 / std::cosh(m) : bi / (m * std::sinh(m) + bi * std::cosh(m));
  const double amp = kQ0 * kTau / (kRho * kCp) * std::exp(t / kTau);
  Exact e{amp * (1.0 - c * std::sinh(m) / m), amp * (1.0 - c * std::cosh(m)),
          amp * c * kK * std::sinh(m) / std::sqrt(kAlpha * kTau)};
  const double s = kQ0 * kL * kL / kK;
  for (int n = 1; n <= 400; ++n) {
    const double l = eigenvalue(n, bi);
    const double an = 2.0 * std::sin(l) / (l + std::sin(l) * std::cos(l));
    const double En = std::exp(-l * l * fo) / (1.0 / kTauStar + l * l);
    e.mean_rise -= s * an * std::sin(l) / l * En;
    e.face_rise -= s * an * std::cos(l) * En;
    e.face_flux -= kQ0 * kL * an * l * std::sin(l) * En;
  }
  return e;
}

}  // namespace boilcht::heater::slab

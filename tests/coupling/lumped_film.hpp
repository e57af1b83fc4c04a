// Test support: a thin heater film (heat capacity C per area, J/m²K) between two semi-infinite
// media of total thermal effusivity E = Σ sqrt(kρc), with generation Q0·exp(t/τ) per area from a
// uniform start. Its impulse response is (1/C)·exp(a²t)·erfc(a√t), a = E/C (Laplace transform
// 1/(C s + E √s)), so θ(t) = (Q0/C) ∫_0^t exp((t − u)/τ) erfcx(a√u) du. For C → 0 it is the
// semi-infinite-liquid solution of verification.md §5.2; its long-time state is the thin-heater
// asymptote θ = Q0 e^{t/τ} / (C/τ + E/√τ) given there.
#pragma once

#include <cmath>
#include <numbers>

namespace boilcht::testing {

inline double erfcx(double x) {
  if (x < 5.0) return std::exp(x * x) * std::erfc(x);
  double sum = 1.0, term = 1.0;  // asymptotic series, relative error < 1e-6 for x >= 5
  for (int n = 1; n < 8; ++n) {
    term *= -(2.0 * n - 1.0) / (2.0 * x * x);
    sum += term;
  }
  return sum / (x * std::sqrt(std::numbers::pi));
}

inline double lumped_film_rise(double t, double Q0, double C, double E, double tau) {
  const double a = E / C;
  const int n = 4000;  // midpoint rule in v = √u (smooth integrand)
  const double h = std::sqrt(t) / n;
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    const double v = (k + 0.5) * h;
    s += std::exp((t - v * v) / tau) * erfcx(a * v) * 2.0 * v * h;
  }
  return Q0 / C * s;
}

inline double effusivity(double k, double rho, double c) { return std::sqrt(k * rho * c); }

}  // namespace boilcht::testing

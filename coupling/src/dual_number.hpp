// Internal: forward-mode differentiation in one variable. The boiling curve is written once as a
// template over its scalar type; evaluated on Dual{T_w, 1} it returns q and the exact dq/dT_w the
// heater's Jacobian needs (no finite-difference step to tune, no second copy of the formulas).
#pragma once

#include <cmath>

namespace boilcht::coupling {

struct Dual {
  double v = 0.0;  // value
  double d = 0.0;  // derivative with respect to the wall temperature
};

inline double value_of(double x) { return x; }
inline double value_of(const Dual& x) { return x.v; }

inline Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
inline Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
inline Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
inline Dual operator/(Dual a, Dual b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
inline Dual operator-(Dual a) { return {-a.v, -a.d}; }
inline Dual operator+(Dual a, double b) { return {a.v + b, a.d}; }
inline Dual operator+(double a, Dual b) { return {a + b.v, b.d}; }
inline Dual operator-(Dual a, double b) { return {a.v - b, a.d}; }
inline Dual operator-(double a, Dual b) { return {a - b.v, -b.d}; }
inline Dual operator*(Dual a, double b) { return {a.v * b, a.d * b}; }
inline Dual operator*(double a, Dual b) { return {a * b.v, a * b.d}; }
inline Dual operator/(Dual a, double b) { return {a.v / b, a.d / b}; }
inline Dual operator/(double a, Dual b) { return {a / b.v, -a * b.d / (b.v * b.v)}; }

inline Dual sqrt(Dual a) {
  const double s = std::sqrt(a.v);
  return {s, s > 0.0 ? 0.5 * a.d / s : 0.0};
}
// x^p for x >= 0; the derivative p x^(p-1) x' is taken as 0 at x = 0 (used with p > 1 only there).
inline Dual pow(Dual a, double p) {
  const double s = std::pow(a.v, p);
  return {s, a.v > 0.0 ? p * s / a.v * a.d : 0.0};
}
inline Dual log(Dual a) { return {std::log(a.v), a.d / a.v}; }
inline Dual exp(Dual a) {
  const double e = std::exp(a.v);
  return {e, e * a.d};
}

}  // namespace boilcht::coupling

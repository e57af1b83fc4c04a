// MPS weight functions (method.md §2), written once.
//   seed (eq. 5):  w = 2 − (2r/r_e)²        for 0 ≤ r < r_e/2
//                  w = (2r/r_e − 2)²        for r_e/2 ≤ r < r_e,   0 beyond
//                  (C¹, w(0) = 2, w(r_e/2) = 1, w'(r_e) = 0)
//   wendland (Wendland 1995, C²): w = (1 − q)⁴ (1 + 4q), q = r/r_e < 1, 0 beyond; positive
//                  definite in 2-D (its Fourier transform is nowhere negative), w(0) = 1.
#pragma once

#include <cmath>
#include <numbers>

#include "boilcht/fluid/fluid.hpp"

namespace boilcht::fluid {

class Kernel {
 public:
  using Type = KernelType;

  explicit Kernel(Type type) : type_(type) {}
  Type type() const { return type_; }

  // w(r, r_e); r >= 0.
  double operator()(double r, double re) const {
    switch (type_) {
      case Type::seed: return eval<Type::seed>(r, re);
      case Type::wendland: return eval<Type::wendland>(r, re);
    }
    return 0.0;
  }
  // w of a kernel type known at compile time (the pair loops, specialised on it).
  template <Type T>
  static double eval(double r, double re) {
    if (r >= re) return 0.0;
    if constexpr (T == Type::seed) {
      const double s = 2.0 * r / re;
      if (s < 1.0) return 2.0 - s * s;
      const double t = s - 2.0;
      return t * t;
    } else {
      const double q = r / re, t = 1.0 - q;
      return t * t * t * t * (1.0 + 4.0 * q);
    }
  }

 private:
  Type type_;
};

// The divergence potential of the seed kernel, W(r) = ∫_r^{r_e} w(s)/s ds (q = r/r_e):
//   8q − 2q² − 6 − 4 ln q                 for ½ ≤ q < 1,
//   2q² − 2 ln 2q + 4 ln 2 − 3            for q < ½ (continuous at ½), 0 beyond.
// Its slope is the divergence's and gradient's pair weight (eq. 6, 8), ∂W/∂r = −w/r, so the change
// of n_W = Σ_j W(r_ij) under a displacement ξ is −(n⁰/d) times their divergence of ξ on the
// lattice, at every wavelength (the γ source's source_density = "divergence_potential").
inline double divergence_potential(double r, double re) {
  const double q = r / re;
  if (q >= 1.0) return 0.0;
  if (q >= 0.5) return 8.0 * q - 2.0 * q * q - 6.0 - 4.0 * std::log(q);
  return 2.0 * q * q - 2.0 * std::log(2.0 * q) + 4.0 * std::numbers::ln2 - 3.0;
}

}  // namespace boilcht::fluid

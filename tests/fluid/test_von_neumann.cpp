// Von Neumann analysis of the Lagrangian MPS step at rest on the unbounded square lattice (unit
// spacing, seed kernel, incompressible limit, no viscosity or gravity): an independent check of
// the power iteration on the solver in test_linear_stability.cpp. A Fourier mode e^{ik·r} of the
// displacement ξ and of w = Δt·velocity goes through the step's phases as
//   predictor    ξ* = ξ + w                           (r* = r + Δt u*, u* = u)
//   source       δn/n⁰ = s(k)·ξ*                     (number density at r_e,src: Σ w'(r) r̂ (e^{ik·r} − 1)/n⁰)
//   pressure     l(k) ψ = d(k)·w − γ s(k)·ξ*          (ψ = P Δt²/ρ; l the PPE Laplacian at r_e,lap,
//                                                       d the divergence, eq. 8, at r_e,nd)
//   correction   w' = w − g(k) ψ,  ξ' = ξ + w'        (g the corrected gradient at r_e,nd)
// and the largest |eigenvalue| of the 4 × 4 amplification matrix over the Brillouin zone is the
// growth per step. Measured: 1.0227 at k = (0.78, 1.0) π/Δr with the default radii (2.1 for the
// source), 1.000000 with the source at 2.0 for γ = 0.1 … 0.4; only the source's radius matters
// (the gradient or the divergence at 2.0 alone: 1.0236, 1.0214); 1.0104 with the source at 2.07.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "particles/kernel.hpp"
#include "particles/operators.hpp"

using namespace boilcht::fluid;

namespace {

using Complex = std::complex<double>;

struct Growth {
  double modulus = 0.0, kx = 0.0, ky = 0.0;  // k in units of π/Δr
};

Growth largest_growth(double gamma, double re_source, KernelType source_kernel = KernelType::seed) {
  const Kernel kernel = Kernel(KernelType::seed), source = Kernel(source_kernel);
  const FluidConfig defaults;
  const double re_nd = defaults.re_number_density, re_lap = defaults.re_laplacian;
  const LatticeValues nd = lattice_values(kernel, re_nd), lap = lattice_values(kernel, re_lap),
                      src = lattice_values(source, re_source);
  const double laplacian_norm = 2.0 * 2.0 / (lap.lambda0 * lap.n0);  // 2d/(λ⁰ n⁰), d = 2
  auto slope = [&](double r, double re) {  // w'(r) of the source's kernel, central difference
    const double h = 1e-7;
    return (source(r + h, re) - source(r - h, re)) / (2.0 * h);
  };
  constexpr int reach = 4;  // lattice offsets within every radius used
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();  // C⁻¹ of the corrected gradient
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b) {
      if (a == 0 && b == 0) continue;
      const double r = std::hypot(a, b);
      const Eigen::Vector2d e(a, b);
      moment += e * e.transpose() / (r * r) * kernel(r, re_nd);
    }
  const Eigen::Matrix2cd c_inv = moment.inverse().cast<Complex>();
  Growth worst;
  constexpr int samples = 64;  // per half axis of the Brillouin zone
  for (int p = 0; p <= samples; ++p)
    for (int q = 0; q <= samples; ++q) {
      if (p == 0 && q == 0) continue;
      const double kx = std::numbers::pi * p / samples, ky = std::numbers::pi * q / samples;
      Eigen::Vector2cd s = Eigen::Vector2cd::Zero(), d = Eigen::Vector2cd::Zero(), g = Eigen::Vector2cd::Zero();
      Complex l = 0.0;
      for (int a = -reach; a <= reach; ++a)
        for (int b = -reach; b <= reach; ++b) {
          if (a == 0 && b == 0) continue;
          const double r = std::hypot(a, b);
          const Complex phase = std::exp(Complex(0.0, kx * a + ky * b)) - 1.0;
          const Eigen::Vector2cd e = Eigen::Vector2d(a, b).cast<Complex>();
          s += slope(r, re_source) / (src.n0 * r) * phase * e;
          d += 2.0 / nd.n0 * kernel(r, re_nd) / (r * r) * phase * e;
          g += kernel(r, re_nd) / (r * r) * phase * e;
          l += laplacian_norm * kernel(r, re_lap) * phase;
        }
      g = c_inv * g;
      Eigen::Matrix4cd step;
      for (int col = 0; col < 4; ++col) {
        Eigen::Vector4cd x = Eigen::Vector4cd::Zero();
        x(col) = 1.0;
        const Eigen::Vector2cd xi = x.head<2>(), w = x.tail<2>();
        const Complex psi = (d.cwiseProduct(w).sum() - gamma * s.cwiseProduct(xi + w).sum()) / l;
        const Eigen::Vector2cd w_new = w - g * psi;
        step.col(col) << xi + w_new, w_new;
      }
      const Eigen::ComplexEigenSolver<Eigen::Matrix4cd> eig(step);
      for (int k = 0; k < 4; ++k)
        if (std::abs(eig.eigenvalues()(k)) > worst.modulus)
          worst = {std::abs(eig.eigenvalues()(k)), kx / std::numbers::pi, ky / std::numbers::pi};
    }
  std::printf("von Neumann, gamma %.2f, source r_e %.2f (%s): largest |lambda| %.10f at k = (%.3f, %.3f) pi/dr\n",
              gamma, re_source, std::string(name_of(source_kernel)).c_str(), worst.modulus, worst.kx, worst.ky);
  return worst;
}

}  // namespace

// The γ source off the r = 2Δr shell: no mode grows, for γ from 0.1 to 0.4. The neutral modes
// (divergence-free rearrangements: ξ' = ξ + w' with w' = 0) are a defective eigenvalue 1 (a 2 × 2
// Jordan block), which an eigensolver resolves only to about √ε: measured 1 + 1.9e-8 … 2.0e-8,
// hence the 1e-6.
TEST(VonNeumann, RestingLatticeIsNeutralWithTheSourceRadiusOnTheSecondShell) {
  for (const double gamma : {0.1, 0.2, 0.3, 0.4}) EXPECT_LT(largest_growth(gamma, 2.0).modulus, 1.0 + 1e-6);
}

// The default radii: a grid-scale mode grows by 2.3 % a step at the default γ = 0.2 (documented
// defect; the power iteration on the solver finds 1.0187 on a closed box).
TEST(VonNeumann, DefaultSourceRadiusGrowsAGridScaleMode) {
  const Growth g = largest_growth(FluidConfig{}.pressure.source_relaxation, FluidConfig{}.re_number_density);  // the source's default
  EXPECT_NEAR(g.modulus, 1.0227, 5e-4);
  EXPECT_GT(g.kx + g.ky, 1.5) << "a grid-scale mode";
}

// The γ source on Wendland's positive-definite kernel (FluidConfig::source_kernel = "wendland"):
// neutral at the default radius and beyond, where the seed kernel grows 1.0227 (2.1), 1.0314
// (2.5), 1.0256 (3.0) per step (scratch scan of the same analysis); at γ = 0.5 the correction
// overshoots on the 2.1 radius (period 2, 1.48 measured), so the test takes γ = 0.1–0.3.
TEST(VonNeumann, WendlandSourceIsNeutralAtEveryRadius) {
  for (const double gamma : {0.1, 0.2, 0.3})
    for (const double re : {2.1, 2.5, 3.1}) EXPECT_LT(largest_growth(gamma, re, KernelType::wendland).modulus, 1.0 + 1e-6);
}

// Von Neumann analysis of the Lagrangian MPS step at rest on the unbounded square lattice (unit
// spacing, seed kernel, incompressible limit, no viscosity or gravity): an independent check of
// the power iteration on the solver in test_linear_stability.cpp. A Fourier mode e^{ik·r} of the
// displacement ξ and of w = Δt·velocity goes through the step's phases as
//   predictor    ξ* = ξ + w                           (r* = r + Δt u*, u* = u)
//   source       e = s(k)·ξ*                          (the γ term's compression measure)
//   pressure     l(k) ψ = d(k)·w − γ s(k)·ξ*          (ψ = P Δt²/ρ; l the PPE Laplacian at r_e,lap,
//                                                       d the divergence, eq. 8, at r_e,nd)
//   correction   w' = w − g(k) ψ,  ξ' = ξ + w'        (g the corrected gradient at r_e,nd)
// and the largest |eigenvalue| of the 4 × 4 amplification matrix over the Brillouin zone is the
// growth per step. The source on the divergence potential W (kernel.hpp; source_density =
// "divergence_potential"), e = d (n_W − n_W⁰)/n⁰, has s(k) = (d/n⁰) Σ W'(r) r̂ (e^{ik·r} − 1) = −d(k)
// at every k; on the lattice g(k) = d(k) too, so the step reduces to the 2 × 2 map of (d·ξ, d·w),
// stable for μ(2 + 3γ) < 4 with μ = −d·g/l ≤ 1 (a scratch copy: neutral up to γ = 0.65, 1.057 at
// 0.7). Measured here: 1.000000 for γ = 0.1 … 0.5.
// The seed kernel's number-density error, e = (n* − n⁰)/n⁰, s(k) = Σ w'(r) r̂ (e^{ik·r} − 1)/n⁰,
// the default source, grows 1.0227 a step at k = (0.78, 1.0) π/Δr at γ = 0.2 (its r = 2Δr
// shell: w = 0.009 but w' = −0.18/Δr, so s is no multiple of d at the grid scale); 1.000000 with
// its radius at 2.0 (the shell on the kernel's edge), and on Wendland's positive-definite kernel.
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

// The compression measure of the γ source: the divergence potential (the default), or the seed
// kernel's number density at the radius re_source (the former source, for contrast).
enum class Source { divergence_potential, seed_number_density, wendland_number_density };

Growth largest_growth(double gamma, Source source = Source::divergence_potential, double re_source = 2.1) {
  const Kernel kernel = Kernel(KernelType::seed);
  const FluidConfig defaults;
  const double re_nd = defaults.re_number_density, re_lap = defaults.re_laplacian;
  const LatticeValues nd = lattice_values(kernel, re_nd), lap = lattice_values(kernel, re_lap),
                      src = lattice_values(Kernel(source == Source::wendland_number_density ? KernelType::wendland
                                                                                             : KernelType::seed),
                                           re_source);
  const Kernel source_kernel(source == Source::wendland_number_density ? KernelType::wendland : KernelType::seed);
  const double laplacian_norm = 2.0 * 2.0 / (lap.lambda0 * lap.n0);  // 2d/(λ⁰ n⁰), d = 2
  // d e/dr of one pair: (d/n⁰) W'(r) = −(d/n⁰) w(r)/r, or w'(r)/n⁰_src (central difference).
  auto slope = [&](double r) {
    if (source == Source::divergence_potential) return -2.0 / nd.n0 * kernel(r, re_nd) / r;
    const double h = 1e-7;
    return (source_kernel(r + h, re_source) - source_kernel(r - h, re_source)) / (2.0 * h) / src.n0;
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
          s += slope(r) / r * phase * e;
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
  std::printf("von Neumann, gamma %.2f, source %s: largest |lambda| %.10f at k = (%.3f, %.3f) pi/dr\n", gamma,
              source == Source::divergence_potential ? "divergence potential" : "number density", worst.modulus,
              worst.kx, worst.ky);
  return worst;
}

}  // namespace

// The divergence-potential source at γ = 0.1 … 0.5: no mode grows. The neutral modes (divergence-free
// rearrangements: ξ' = ξ + w' with w' = 0) are a defective eigenvalue 1 (a 2 × 2 Jordan block),
// which an eigensolver resolves only to about √ε: measured 1 + 2.0e-8 … 3.0e-8, hence the 1e-6.
TEST(VonNeumann, RestingLatticeIsNeutralWithTheDivergencePotentialSource) {
  for (const double gamma : {0.1, 0.2, 0.3, 0.4, 0.5}) EXPECT_LT(largest_growth(gamma).modulus, 1.0 + 1e-6);
  EXPECT_LT(largest_growth(FluidConfig{}.pressure.source_relaxation).modulus, 1.0 + 1e-6);
}

// The default source, the seed kernel's number density at 2.1 Δr, grows a grid-scale mode by 2.3 %
// a step at γ = 0.2 (the power iteration on the solver finds 1.0187 on a closed box): the defect
// the divergence potential removes, and the analysis's check that it sees it.
TEST(VonNeumann, SeedNumberDensitySourceGrowsAGridScaleMode) {
  const Growth g = largest_growth(0.2, Source::seed_number_density, 2.1);
  EXPECT_NEAR(g.modulus, 1.0227, 5e-4);
  EXPECT_GT(g.kx + g.ky, 1.5) << "a grid-scale mode";
}

// The former remedies, still options (source_density = "number_density"): the seed kernel's number
// density with its radius at 2.0 (the r = 2Δr shell on the kernel's edge), and on Wendland's
// positive-definite kernel at 2.1–3.1 (γ = 0.5 overshoots at 2.1, period 2, 1.48): no mode grows.
TEST(VonNeumann, RestingLatticeIsNeutralWithTheSourceRadiusOnTheSecondShell) {
  for (const double gamma : {0.1, 0.2, 0.3, 0.4})
    EXPECT_LT(largest_growth(gamma, Source::seed_number_density, 2.0).modulus, 1.0 + 1e-6);
}

TEST(VonNeumann, WendlandSourceIsNeutralAtEveryRadius) {
  for (const double gamma : {0.1, 0.2, 0.3})
    for (const double re : {2.1, 2.5, 3.1})
      EXPECT_LT(largest_growth(gamma, Source::wendland_number_density, re).modulus, 1.0 + 1e-6);
}

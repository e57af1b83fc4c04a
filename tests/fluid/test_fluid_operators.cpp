// MPS operators (method.md §2) alone, on clouds built here:
//  - lattice: number density = n⁰, exact gradient of a linear field (eq. 6), exact divergence of a
//    linear field (eq. 8), Laplacian of x² = 2 (eq. 10) — to round-off;
//  - jittered clouds (±20 % Δr uniform jitter), refined 3 times: observed order of the error of
//    the gradient and the Laplacian of a smooth field, and exactness of the corrected gradient
//    for a linear field;
//  - a graded cloud (rows Δr 0.01 → 0.04, ratio 1.2, over a lattice of the finest spacing): the
//    first moment of the Laplacian's weights and the first-moment-corrected Laplacian.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "particles/kernel.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/operators.hpp"
#include "particles/spacing_field.hpp"

using namespace boilcht::fluid;

namespace {
struct TestCloud {
  std::vector<double> x, y, s;
  NeighbourList list;
  Cloud cloud(const Kernel& k) const { return Cloud{x, y, s, &list, Periodicity{}, k}; }
  std::vector<std::size_t> interior;  // at least max r_e from the edge of the cloud
};

TestCloud make(int n, double jitter, double kmax, unsigned seed = 7) {
  TestCloud c;
  const double dr = 1.0 / n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      c.x.push_back((i + 0.5) * dr + jitter * dr * u(rng));
      c.y.push_back((j + 0.5) * dr + jitter * dr * u(rng));
      c.s.push_back(dr);
    }
  std::vector<double> radius(c.s.size(), kmax * dr);
  c.list.build(c.x, c.y, radius, Periodicity{});
  // Pair-averaged normalisations reach one more kernel radius: stay 2 r_e + Δr from the edge.
  const double margin = (2.0 * kmax + 1.0) * dr;
  for (std::size_t k = 0; k < c.x.size(); ++k)
    if (c.x[k] > margin && c.x[k] < 1 - margin && c.y[k] > margin && c.y[k] < 1 - margin)
      c.interior.push_back(k);
  return c;
}
}  // namespace

class FluidOperatorsLattice : public ::testing::TestWithParam<KernelType> {};

TEST_P(FluidOperatorsLattice, ExactOnLattice) {
  const Kernel kernel(GetParam());
  const double k_nd = 2.1, k_lap = 3.1;
  TestCloud c = make(32, 0.0, k_lap);
  const Cloud cl = c.cloud(kernel);
  const std::size_t n = c.x.size();
  std::vector<double> nd(n), nl(n), lam(n), norm(n), gx(n), gy(n), dv(n), lap(n), phi(n), psi(n), uu(n), vv(n);
  number_density(cl, k_nd, nd);
  number_density(cl, k_lap, nl);
  lambda(cl, k_lap, lam);
  laplacian_norm_local(lam, nl, norm);
  const LatticeValues ref = lattice_values(kernel, k_nd);
  const LatticeValues refl = lattice_values(kernel, k_lap);
  for (std::size_t i = 0; i < n; ++i) {
    phi[i] = 3.0 * c.x[i] - 2.0 * c.y[i] + 1.0;
    psi[i] = c.x[i] * c.x[i];
    uu[i] = 2.0 * c.x[i] + 0.5 * c.y[i];
    vv[i] = -0.3 * c.x[i] + 4.0 * c.y[i];
  }
  gradient(cl, k_nd, phi, nd, false, gx, gy);
  divergence(cl, k_nd, uu, vv, nd, dv);
  laplacian(cl, k_lap, psi, norm, lap);
  double e_n = 0, e_l = 0, e_g = 0, e_d = 0, e_lap = 0;
  const double dr2 = c.s[0] * c.s[0];
  for (const auto i : c.interior) {
    e_n = std::max(e_n, std::abs(nd[i] - ref.n0));
    e_l = std::max(e_l, std::abs(lam[i] / dr2 - refl.lambda0));
    e_g = std::max({e_g, std::abs(gx[i] - 3.0), std::abs(gy[i] + 2.0)});
    e_d = std::max(e_d, std::abs(dv[i] - 6.0));
    e_lap = std::max(e_lap, std::abs(lap[i] - 2.0));
  }
  std::printf("%s lattice: |n - n0| %.2e, |lambda - lambda0| %.2e, grad %.2e, div %.2e, lap(x^2) - 2 %.2e\n",
              std::string(name_of(GetParam())).c_str(), e_n, e_l, e_g, e_d, e_lap);
  EXPECT_LT(e_n, 1e-12);
  EXPECT_LT(e_l, 1e-12);
  EXPECT_LT(e_g, 1e-10);
  EXPECT_LT(e_d, 1e-10);
  EXPECT_LT(e_lap, 1e-9);
}

// "wendland" (the γ source's optional kernel) through the same pair loops: for_each_pair dispatches
// on the kernel type, and a missing branch would run another kernel silently.
INSTANTIATE_TEST_SUITE_P(Kernels, FluidOperatorsLattice, ::testing::Values(KernelType::seed, KernelType::wendland));

TEST(FluidOperatorsJittered, ConvergenceRates) {
  const Kernel kernel = Kernel(KernelType::seed);
  const double k_nd = 2.1, k_lap = 3.1, jitter = 0.2;
  auto f = [](double x, double y) { return std::sin(2.0 * x) * std::cos(1.5 * y); };
  auto fx = [](double x, double y) { return 2.0 * std::cos(2.0 * x) * std::cos(1.5 * y); };
  auto flap = [](double x, double y) { return -6.25 * std::sin(2.0 * x) * std::cos(1.5 * y); };
  const int ns[] = {20, 40, 80};
  double eg[3], ec[3], el[3], elin[3];
  for (int r = 0; r < 3; ++r) {
    TestCloud c = make(ns[r], jitter, k_lap, 11 + r);
    const Cloud cl = c.cloud(kernel);
    const std::size_t n = c.x.size();
    std::vector<double> nd(n), nl(n), lam(n), norm(n), gx(n), gy(n), cx(n), cy(n), lap(n), phi(n), lin(n), lx(n), ly(n);
    for (std::size_t i = 0; i < n; ++i) {
      phi[i] = f(c.x[i], c.y[i]);
      lin[i] = 3.0 * c.x[i] - 2.0 * c.y[i];
    }
    number_density(cl, k_nd, nd);
    number_density(cl, k_lap, nl);
    lambda(cl, k_lap, lam);
    laplacian_norm_local(lam, nl, norm);
    gradient(cl, k_nd, phi, nd, false, gx, gy);
    corrected_gradient(cl, k_nd, phi, cx, cy);
    corrected_gradient(cl, k_nd, lin, lx, ly);
    laplacian(cl, k_lap, phi, norm, lap);
    double sg = 0, sc = 0, sl = 0, slin = 0;
    for (const auto i : c.interior) {
      sg += std::pow(gx[i] - fx(c.x[i], c.y[i]), 2);
      sc += std::pow(cx[i] - fx(c.x[i], c.y[i]), 2);
      sl += std::pow(lap[i] - flap(c.x[i], c.y[i]), 2);
      slin = std::max({slin, std::abs(lx[i] - 3.0), std::abs(ly[i] + 2.0)});
    }
    const double m = static_cast<double>(c.interior.size());
    eg[r] = std::sqrt(sg / m);
    ec[r] = std::sqrt(sc / m);
    el[r] = std::sqrt(sl / m);
    elin[r] = slin;
    std::printf("jittered N = %d^2: RMS error grad eq.6 %.3e, corrected grad %.3e, Laplacian eq.10 %.3e; "
                "corrected grad of linear field max err %.2e\n", ns[r], eg[r], ec[r], el[r], elin[r]);
  }
  const double p_g = std::log2(eg[1] / eg[2]), p_c = std::log2(ec[1] / ec[2]), p_l = std::log2(el[1] / el[2]);
  std::printf("observed orders (40 -> 80): grad eq.6 %.2f, corrected grad %.2f, Laplacian eq.10 %.2f\n",
              p_g, p_c, p_l);
  for (double e : elin) EXPECT_LT(e, 1e-10);  // corrective matrix: exact for linear fields
  EXPECT_GT(p_c, 0.9);                        // first order or better on jittered clouds
}

// Graded cloud, periodic in x (width 1): a lattice of Δr = 0.01 for y < 0 (30 rows) under the
// graded rows of lay_out_graded (Δr 0.01 → 0.04, ratio 1.2) up to y = 1; interior = particles
// whose pair-averaged neighbourhood, (2 r_e + 1) Δr_max, lies inside the cloud. With the
// reference normalisation N_i = 2d/(λ⁰ n⁰ Δr_i²) of the pressure equation, the pair sum
// Σ N_ij (φ_j − φ_i) w_ij of the linear field y (exact 0) is −0.4/Δr_i in the transition rows:
// its first moment m_i = Σ N_ij w_ij r_ij does not vanish there. The corrected form
// Σ N_ij (φ_j − φ_i) w_ij − m_i·∇φ_i is 0 for a linear field (to round-off), and for y² (exact 2)
// leaves the second-moment error alone.
TEST(FluidOperatorsGraded, FirstMomentCorrectedLaplacian) {
  const Kernel kernel = Kernel(KernelType::seed);
  const double k_lap = 3.1, dr = 0.01, dr_max = 0.04;
  TestCloud c;
  for (int k = 0; k < 30; ++k)
    for (int i = 0; i < 100; ++i) {
      c.x.push_back((i + 0.5) * dr);
      c.y.push_back(-(k + 0.5) * dr);
      c.s.push_back(dr);
    }
  const GradedLayout g = lay_out_graded({dr, dr_max, 1.2}, 0.0, 1.0, 0.0, 1.0);
  c.x.insert(c.x.end(), g.x.begin(), g.x.end());
  c.y.insert(c.y.end(), g.y.begin(), g.y.end());
  c.s.insert(c.s.end(), g.spacing.begin(), g.spacing.end());
  const Periodicity per{true, 0.0, 1.0};
  const std::size_t n = c.x.size();
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) radius[i] = k_lap * c.s[i];
  c.list.build(c.x, c.y, radius, per);
  const Cloud cl{c.x, c.y, c.s, &c.list, per, kernel};
  const LatticeValues lat = lattice_values(kernel, k_lap);
  std::vector<double> norm(n), lin(n), quad(n), zero(n, 0.0), one(n, 1.0), gq(n), l_raw(n), l_cor(n), q_raw(n),
      q_cor(n);
  for (std::size_t i = 0; i < n; ++i) {
    norm[i] = 2.0 * kDim / (lat.lambda0 * lat.n0 * c.s[i] * c.s[i]);
    lin[i] = c.y[i];
    quad[i] = c.y[i] * c.y[i];
    gq[i] = 2.0 * c.y[i];
  }
  laplacian(cl, k_lap, lin, norm, l_raw);
  laplacian_first_moment_corrected(cl, k_lap, lin, norm, zero, one, l_cor);
  laplacian(cl, k_lap, quad, norm, q_raw);
  laplacian_first_moment_corrected(cl, k_lap, quad, norm, zero, gq, q_cor);
  const double margin = (2.0 * k_lap + 1.0) * dr_max;
  double lin_raw = 0.0, lin_cor = 0.0, quad_raw = 0.0, quad_cor = 0.0, quad_lattice = 0.0;
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (c.y[i] < -0.3 + (2.0 * k_lap + 1.0) * dr || c.y[i] > 1.0 - margin) continue;
    ++m;
    lin_raw = std::max(lin_raw, std::abs(l_raw[i]) * c.s[i]);
    lin_cor = std::max(lin_cor, std::abs(l_cor[i]) * c.s[i]);
    quad_raw = std::max(quad_raw, std::abs(q_raw[i] - 2.0));
    quad_cor = std::max(quad_cor, std::abs(q_cor[i] - 2.0));
    if (c.y[i] < -(2.0 * k_lap + 1.0) * dr) quad_lattice = std::max(quad_lattice, std::abs(q_cor[i] - 2.0));
  }
  std::printf("graded cloud (dr 0.01 -> 0.04, %zu interior of %zu): max |lap(y)| dr_i raw %.3f, corrected %.2e; "
              "max |lap(y^2) - 2| raw %.3f, corrected %.3f (on the fine lattice, (2 r_e + 1) dr below the graded rows, %.2e)\n",
              m, n, lin_raw, lin_cor, quad_raw, quad_cor, quad_lattice);
  EXPECT_GT(lin_raw, 0.1);        // the defect the correction removes is present
  EXPECT_LT(lin_cor, 1e-10);      // exact for a linear field with its gradient
  EXPECT_LT(quad_cor, quad_raw);  // y²: the first-moment part of the error is gone
  EXPECT_LT(quad_lattice, 1e-9);  // and nothing changes where the first moment vanishes already
}

// The spanning check of the corrected gradient (CorrectedGradientSums::conditioned): on the lattice
// the corrective matrix is isotropic (λ_min/λ_max = 1); neighbours on one line (a detached
// particle's band neighbours, surface_tension.hpp) span one direction only, and a near-line
// arrangement is caught at the ratio it has.
TEST(FluidOperatorsLattice, CorrectedGradientSpanningCheck) {
  const Kernel k = Kernel(KernelType::seed);
  auto sums_of = [&](const std::vector<std::pair<double, double>>& offsets) {
    CorrectedGradientSums s;
    for (const auto& [dx, dy] : offsets) {
      const double r2 = dx * dx + dy * dy;
      s.add(Pair{0, dx, dy, r2, k(std::sqrt(r2), 2.1)}, 0.0);
    }
    return s;
  };
  std::vector<std::pair<double, double>> lattice;
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      if ((a || b) && std::hypot(a, b) < 2.1) lattice.emplace_back(a, b);
  EXPECT_TRUE(sums_of(lattice).conditioned(0.999));
  EXPECT_FALSE(sums_of({{1.0, 0.0}, {-1.0, 0.0}, {2.0, 0.0}}).conditioned(1e-6));
  // Two neighbours on a line and one 0.1 Δr off it: λ_min/λ_max = 0.0022 for these weights.
  const CorrectedGradientSums near_line = sums_of({{1.0, 0.0}, {-1.0, 0.0}, {1.0, 0.1}});
  EXPECT_TRUE(near_line.conditioned(0.001));
  EXPECT_FALSE(near_line.conditioned(0.1));
  EXPECT_FALSE(CorrectedGradientSums{}.conditioned(0.0));
}

// The corrected divergence (operators.hpp, corrected_divergence_at; the curvature −∇·n̂ of
// surface_tension.cpp): exact for a linear vector field on a jittered cloud, and undefined (false,
// 0) where the included neighbours lie on one line, as a detached particle's band neighbours do.
TEST(FluidOperatorsJittered, CorrectedDivergenceExactForLinearField) {
  const Kernel kernel = Kernel(KernelType::seed);
  const double k_nd = 2.1;
  TestCloud c = make(20, 0.2, k_nd, 5);
  const Cloud cl = c.cloud(kernel);
  auto u = [&](std::size_t j) { return 2.0 * c.x[j] + c.y[j]; };   // ∂u/∂x = 2
  auto v = [&](std::size_t j) { return c.x[j] - 3.0 * c.y[j]; };   // ∂v/∂y = −3
  double worst = 0.0;
  for (const auto i : c.interior) {
    double div = 0.0;
    ASSERT_TRUE(corrected_divergence_at(cl, k_nd, i, u(i), v(i), all_neighbours, u, v, 0.01, div)) << i;
    worst = std::max(worst, std::abs(div + 1.0));
  }
  std::printf("corrected divergence of (2x + y, x - 3y) on a jittered cloud: max |div + 1| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
  // On the lattice, with the neighbours of i's own row only: one direction, the check fails and
  // the divergence is 0; with all neighbours it is exact there too.
  TestCloud l = make(20, 0.0, k_nd);
  const Cloud ll = l.cloud(kernel);
  const std::size_t i = l.interior.front();
  auto lu = [&](std::size_t j) { return 2.0 * l.x[j] + l.y[j]; };
  auto lv = [&](std::size_t j) { return l.x[j] - 3.0 * l.y[j]; };
  auto same_row = [&](std::size_t j) { return std::abs(l.y[j] - l.y[i]) < 1e-12; };
  double div = 1.0;
  EXPECT_FALSE(corrected_divergence_at(ll, k_nd, i, lu(i), lv(i), same_row, lu, lv, 0.01, div));
  EXPECT_EQ(div, 0.0);
  EXPECT_TRUE(corrected_divergence_at(ll, k_nd, i, lu(i), lv(i), all_neighbours, lu, lv, 0.01, div));
  EXPECT_NEAR(div, -1.0, 1e-12);
}

// Kernels (method.md §2: the seed's eq. 5, Wendland's C²) and the seed kernel's square-lattice sums n⁰, λ⁰ against the
// values tabulated in method.md §2 (quoted there to 3 significant figures, hence ±0.006).
#include <gtest/gtest.h>

#include <cstdio>

#include "particles/kernel.hpp"
#include "particles/operators.hpp"

using namespace boilcht::fluid;

TEST(FluidKernel, SeedKernelShape) {
  const Kernel w = Kernel(KernelType::seed);
  const double re = 3.0;
  EXPECT_DOUBLE_EQ(w(0.0, re), 2.0);
  EXPECT_DOUBLE_EQ(w(re / 2, re), 1.0);
  EXPECT_DOUBLE_EQ(w(re, re), 0.0);
  EXPECT_DOUBLE_EQ(w(1.1 * re, re), 0.0);
  // C¹ at r_e/2 and zero slope at r_e (finite differences).
  const double h = 1e-6;
  const double left = (w(re / 2, re) - w(re / 2 - h, re)) / h;
  const double right = (w(re / 2 + h, re) - w(re / 2, re)) / h;
  EXPECT_NEAR(left, right, 1e-4);
  EXPECT_NEAR((w(re, re) - w(re - h, re)) / h, 0.0, 1e-4);
}

TEST(FluidKernel, WendlandKernelShape) {
  const Kernel w = Kernel(KernelType::wendland);
  const double re = 2.1, h = 1e-6;
  EXPECT_DOUBLE_EQ(w(0.0, re), 1.0);
  EXPECT_DOUBLE_EQ(w(re, re), 0.0);
  EXPECT_DOUBLE_EQ(w(1.1 * re, re), 0.0);
  EXPECT_NEAR(w(0.5 * re, re), 0.1875, 1e-15);  // (1/2)⁴ (1 + 2)
  EXPECT_NEAR((w(h, re) - w(0.0, re)) / h, 0.0, 1e-4);      // flat at the centre
  EXPECT_NEAR((w(re, re) - w(re - h, re)) / h, 0.0, 1e-4);  // and at the edge
  for (double r = 0.0; r < re; r += 0.01) EXPECT_GT(w(r, re), 0.0);
}

struct LatticeCase {
  const char* kernel;
  double re, n0, lambda;
};

TEST(FluidKernel, LatticeValuesMatchMethodTable) {
  const LatticeCase cases[] = {
      {"seed", 2.1, 6.11, 1.30}, {"seed", 3.1, 15.64, 2.38}, {"seed", 4.0, 27.31, 3.81}};
  for (const auto& c : cases) {
    const LatticeValues v = lattice_values(Kernel(KernelType::seed), c.re);
    std::printf("kernel %-8s r_e = %.1f: n0 = %.4f (table %.2f), lambda = %.4f (table %.2f)\n", c.kernel,
                c.re, v.n0, c.n0, v.lambda0, c.lambda);
    EXPECT_NEAR(v.n0, c.n0, 0.006) << c.kernel << " " << c.re;
    EXPECT_NEAR(v.lambda0, c.lambda, 0.006) << c.kernel << " " << c.re;
  }
}

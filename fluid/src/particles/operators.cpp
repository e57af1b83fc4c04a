#include "particles/operators.hpp"

#include <algorithm>
#include <cmath>

namespace boilcht::fluid {

void number_density(const Cloud& c, double ratio, std::span<double> n) {
  const std::size_t np = c.x.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) n[i] = number_density_at(c, ratio, i);
}

void lambda(const Cloud& c, double ratio, std::span<double> lam) {
  const std::size_t np = c.x.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) lam[i] = lambda_at(c, ratio, i);
}

void laplacian_norm_local(std::span<const double> lam, std::span<const double> n,
                          std::span<double> norm) {
  const std::size_t np = lam.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i)
    norm[i] = (lam[i] > 0.0 && n[i] > 0.0) ? 2.0 * kDim / (lam[i] * n[i]) : 0.0;
}

void gradient(const Cloud& c, double ratio, std::span<const double> phi, std::span<const double> n,
              bool stabilised_min, std::span<double> gx, std::span<double> gy) {
  const std::size_t np = c.x.size();
  auto value = [&](std::size_t j) { return phi[j]; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    double ref = phi[i];
    if (stabilised_min)
      for_each_pair(c, ratio, i, all_neighbours,
                    [&](const Pair& p) { ref = std::min(ref, phi[p.j]); });
    gradient_at(c, ratio, i, ref, n[i], all_neighbours, value, gx[i], gy[i]);
  }
}

void corrected_gradient(const Cloud& c, double ratio, std::span<const double> phi,
                        std::span<double> gx, std::span<double> gy) {
  const std::size_t np = c.x.size();
  auto value = [&](std::size_t j) { return phi[j]; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i)
    corrected_gradient_at(c, ratio, i, phi[i], all_neighbours, value, gx[i], gy[i]);
}

void divergence(const Cloud& c, double ratio, std::span<const double> u, std::span<const double> v,
                std::span<const double> n, std::span<double> out) {
  const std::size_t np = c.x.size();
  auto uu = [&](std::size_t j) { return u[j]; };
  auto vv = [&](std::size_t j) { return v[j]; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i)
    out[i] = divergence_at(c, ratio, i, u[i], v[i], n[i], all_neighbours, uu, vv);
}

void laplacian(const Cloud& c, double ratio, std::span<const double> phi,
               std::span<const double> norm, std::span<double> out) {
  const std::size_t np = c.x.size();
  auto value = [&](std::size_t j) { return phi[j]; };
  auto one = [](std::size_t) { return 1.0; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i)
    out[i] = laplacian_at(c, ratio, i, phi[i], norm, all_neighbours, value, one);
}

void laplacian_first_moment_corrected(const Cloud& c, double ratio, std::span<const double> phi,
                                      std::span<const double> norm, std::span<const double> gx,
                                      std::span<const double> gy, std::span<double> out) {
  const std::size_t np = c.x.size();
  auto value = [&](std::size_t j) { return phi[j]; };
  auto one = [](std::size_t) { return 1.0; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    double mx = 0.0, my = 0.0;
    laplacian_first_moment_at(c, ratio, i, norm, all_neighbours, one, mx, my);
    out[i] = laplacian_at(c, ratio, i, phi[i], norm, all_neighbours, value, one) - mx * gx[i] - my * gy[i];
  }
}

LatticeValues lattice_values(const Kernel& kernel, double ratio) {
  const int m = static_cast<int>(std::ceil(ratio)) + 1;
  double n0 = 0.0, num = 0.0;
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b) {
      if (a == 0 && b == 0) continue;
      const double r2 = static_cast<double>(a * a + b * b);
      const double r = std::sqrt(r2);
      if (r >= ratio) continue;
      const double w = kernel(r, ratio);
      n0 += w;
      num += r2 * w;
    }
  return {n0, n0 > 0.0 ? num / n0 : 0.0};
}

double lattice_divergence_potential(double ratio) {
  const int m = static_cast<int>(std::ceil(ratio)) + 1;
  double n0 = 0.0;
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b)
      if (a != 0 || b != 0) n0 += divergence_potential(std::hypot(a, b), ratio);
  return n0;
}

}  // namespace boilcht::fluid

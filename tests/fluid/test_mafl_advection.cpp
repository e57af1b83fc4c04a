// MPS-MAFL convection phase (fluid/src/mafl_convection.hpp): pure advection with a prescribed
// velocity on fixed (Eulerian, u^c = 0: the worst case for MAFL) points.
//   unit: quadratic fields convected exactly (unlimited); q > 1 rejected; q = 0 is the identity;
//         only same-phase neighbours are used.
//   verification: a translating Gaussian and a rotating cosine hill (one revolution), each at
//         three resolutions on a regular lattice and on a jittered cloud: L2 error, peak retained,
//         observed order (>= 1.5 asserted for the Gaussian on the lattice) and no new extrema.
// The tables are printed in Markdown for the closing note.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "ale/mafl_convection.hpp"

using namespace boilcht::fluid;

namespace {

constexpr double kRatio = 3.1;  // r_e/Δr of the reconstruction and the neighbour search

struct TestCloud {
  std::vector<double> x, y, s;
  NeighbourList list;
  Cloud cloud() const {
    Cloud c{x, y, s, &list, Periodicity{}, Kernel(Kernel::Type::seed)};
    return c;
  }
};

// n × n points on the unit square, spacing h = 1/n, jittered uniformly by ±jitter·h.
TestCloud make_cloud(int n, double jitter, unsigned seed) {
  TestCloud c;
  const double h = 1.0 / n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      c.x.push_back((i + 0.5) * h + jitter * h * u(rng));
      c.y.push_back((j + 0.5) * h + jitter * h * u(rng));
      c.s.push_back(h);
    }
  std::vector<double> radius(c.s.size(), kRatio * h);
  c.list.build(c.x, c.y, radius, Periodicity{});
  return c;
}

struct Result {
  int n = 0;
  std::size_t points = 0;
  int steps = 0;
  double q_max = 0.0, l2 = 0.0, l2_rel = 0.0, linf = 0.0, peak = 0.0, f_min = 0.0, f_max = 0.0;
  double init_min = 0.0, init_max = 0.0, ms = 0.0;
};

// Convects f0 with the steady velocity (u, v)(x, y) for `steps` steps of dt and compares with
// `exact` at the end.
template <class F0, class Vel, class Exact>
Result run(int n, double jitter, int steps, double dt, F0&& f0, Vel&& vel, Exact&& exact,
           const MaflOptions& opt = {}) {
  const TestCloud tc = make_cloud(n, jitter, 1234u + static_cast<unsigned>(n));
  const std::size_t np = tc.x.size();
  std::vector<double> ua(np), va(np), f(np), g(np);
  for (std::size_t i = 0; i < np; ++i) {
    vel(tc.x[i], tc.y[i], ua[i], va[i]);
    f[i] = f0(tc.x[i], tc.y[i]);
  }
  Result r;
  r.n = n;
  r.points = np;
  r.steps = steps;
  r.init_min = *std::min_element(f.begin(), f.end());
  r.init_max = *std::max_element(f.begin(), f.end());
  const auto t0 = std::chrono::steady_clock::now();
  MaflConvection op;
  op.build(tc.cloud(), {}, ua, va, dt, opt);  // steady velocity, fixed points: build once
  r.q_max = op.max_courant();
  r.f_min = r.init_min;
  r.f_max = r.init_max;
  for (int s = 0; s < steps; ++s) {
    op.apply(f, g);
    f.swap(g);
    r.f_min = std::min(r.f_min, *std::min_element(f.begin(), f.end()));
    r.f_max = std::max(r.f_max, *std::max_element(f.begin(), f.end()));
  }
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  double se = 0.0, sx = 0.0, ex_max = 0.0;
  for (std::size_t i = 0; i < np; ++i) {
    const double fe = exact(tc.x[i], tc.y[i]);
    se += (f[i] - fe) * (f[i] - fe);
    sx += fe * fe;
    ex_max = std::max(ex_max, fe);
    r.linf = std::max(r.linf, std::abs(f[i] - fe));
  }
  r.l2 = std::sqrt(se / static_cast<double>(np));
  r.l2_rel = std::sqrt(se / sx);
  r.peak = *std::max_element(f.begin(), f.end()) / ex_max;
  return r;
}

double order(const Result& coarse, const Result& fine) {
  return std::log(coarse.l2 / fine.l2) / std::log(static_cast<double>(fine.n) / coarse.n);
}

void print_table(const char* title, const std::vector<std::pair<std::string, std::vector<Result>>>& sets) {
  std::printf("\n%s\n", title);
  std::printf("| cloud | n/side | N | steps | q_max | L2 (RMS) | L2 rel | Linf | peak ratio | order | "
              "min / max over run | time ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [name, rs] : sets)
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const Result& r = rs[k];
      char ord[32] = "–";
      if (k > 0) std::snprintf(ord, sizeof ord, "%.2f", order(rs[k - 1], r));
      std::printf("| %s | %d | %zu | %d | %.2f | %.3e | %.3e | %.3e | %.3f | %s | %.2e / %.6f | %.0f |\n",
                  name.c_str(), r.n, r.points, r.steps, r.q_max, r.l2, r.l2_rel, r.linf, r.peak,
                  ord, r.f_min, r.f_max, r.ms);
    }
  std::fflush(stdout);
}

void expect_no_new_extrema(const Result& r) {
  constexpr double tol = 1.0e-14;
  EXPECT_LE(r.f_max, r.init_max + tol) << "n = " << r.n;
  EXPECT_GE(r.f_min, r.init_min - tol) << "n = " << r.n;
}

// Translating Gaussian: σ = 0.06 from (0.3, 0.35) with u = (0.8, 0.6) for t = 0.5, q = 0.5.
constexpr double kSigma = 0.06, kCx = 0.3, kCy = 0.35, kU = 0.8, kV = 0.6, kT = 0.5;

std::vector<Result> gaussian_series(double jitter, const MaflOptions& opt = {},
                                    std::vector<int> ns = {32, 64, 128}) {
  std::vector<Result> out;
  for (const int n : ns) {
    const double h = 1.0 / n;
    const int steps = static_cast<int>(std::ceil(kT * std::hypot(kU, kV) / (0.5 * h)));
    const double dt = kT / steps;
    auto gauss = [](double x, double y, double cx, double cy) {
      const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      return std::exp(-0.5 * r2 / (kSigma * kSigma));
    };
    out.push_back(run(
        n, jitter, steps, dt, [&](double x, double y) { return gauss(x, y, kCx, kCy); },
        [](double, double, double& u, double& v) {
          u = kU;
          v = kV;
        },
        [&](double x, double y) { return gauss(x, y, kCx + kU * kT, kCy + kV * kT); }, opt));
  }
  return out;
}

// Rotating cosine hill: solid-body rotation about (0.5, 0.5), one revolution in t = 1;
// hill radius 0.15 centred at (0.5, 0.75); q = 0.5 at the corners of the square.
std::vector<Result> hill_series(double jitter, const MaflOptions& opt = {},
                                std::vector<int> ns = {32, 64, 128}) {
  std::vector<Result> out;
  constexpr double omega = 2.0 * std::numbers::pi, radius = 0.15;
  auto hill = [](double x, double y) {
    const double r = std::hypot(x - 0.5, y - 0.75);
    return r < radius ? 0.5 * (1.0 + std::cos(std::numbers::pi * r / radius)) : 0.0;
  };
  for (const int n : ns) {
    const double h = 1.0 / n;
    const double u_max = omega * std::sqrt(0.5);
    const int steps = static_cast<int>(std::ceil(1.0 * u_max / (0.5 * h)));
    const double dt = 1.0 / steps;
    out.push_back(run(
        n, jitter, steps, dt, hill,
        [](double x, double y, double& u, double& v) {
          u = -omega * (y - 0.5);
          v = omega * (x - 0.5);
        },
        hill, opt));
  }
  return out;
}

constexpr double kJitter = 0.25;  // ±0.25 Δr uniform in x and y

}  // namespace

// ---------------------------------------------------------------------------------------------
// Unit tests

TEST(FluidMafl, QuadraticFieldConvectedExactlyWhenUnlimited) {
  const TestCloud tc = make_cloud(24, 0.3, 7u);
  const std::size_t np = tc.x.size();
  const double h = tc.s[0];
  auto quad = [](double x, double y) {
    return 1.0 + 2.0 * x - y + 3.0 * x * x - 1.5 * x * y + 0.5 * y * y;
  };
  std::vector<double> ua(np, 0.7), va(np, -0.4), f(np), g(np);
  for (std::size_t i = 0; i < np; ++i) f[i] = quad(tc.x[i], tc.y[i]);
  const double dt = 0.6 * h / std::hypot(0.7, 0.4);
  {
    MaflOptions opt;
    opt.limiter = MaflOptions::Limiter::none;
    mafl_convect(tc.cloud(), {}, ua, va, dt, f, g, opt);
    double err = 0.0;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < np; ++i) {
      // Within ~4Δr of the edge the one-sided fits give way to first-order positive weights.
      const double d = std::min({tc.x[i], tc.y[i], 1.0 - tc.x[i], 1.0 - tc.y[i]});
      if (d < 6.0 * h) continue;
      ++checked;
      err = std::max(err, std::abs(g[i] - quad(tc.x[i] - dt * ua[i], tc.y[i] - dt * va[i])));
    }
    EXPECT_GT(checked, 100u);
    EXPECT_LT(err, 1.0e-10);
  }
}

TEST(FluidMafl, CourantAboveLimitIsRejected) {
  const TestCloud tc = make_cloud(10, 0.0, 1u);
  const std::size_t np = tc.x.size();
  const double h = tc.s[0];
  std::vector<double> ua(np, 1.0), va(np, 0.0), f(np, 1.0), g(np);
  EXPECT_DOUBLE_EQ(mafl_max_courant(tc.s, ua, va, 1.01 * h), 1.01);
  MaflConvection op;
  EXPECT_THROW(op.build(tc.cloud(), {}, ua, va, 1.01 * h), std::invalid_argument);
  MaflOptions opt;
  opt.max_courant = 0.5;
  EXPECT_THROW(op.build(tc.cloud(), {}, ua, va, 0.6 * h, opt), std::invalid_argument);
  EXPECT_NO_THROW(op.build(tc.cloud(), {}, ua, va, 1.0 * h));
}

TEST(FluidMafl, ZeroAdvectionVelocityIsIdentity) {
  const TestCloud tc = make_cloud(12, 0.3, 2u);
  const std::size_t np = tc.x.size();
  std::vector<double> ua(np, 0.0), va(np, 0.0), f(np), g(np);
  for (std::size_t i = 0; i < np; ++i) f[i] = std::sin(7.0 * tc.x[i]) * tc.y[i];
  mafl_convect(tc.cloud(), {}, ua, va, 0.1, f, g);
  for (std::size_t i = 0; i < np; ++i) EXPECT_EQ(g[i], f[i]);
}

TEST(FluidMafl, OnlySamePhaseNeighboursAreUsed) {
  // Phase 0 (x < 0.5) carries f = 0, phase 1 carries f = 1; advection across the interface.
  const TestCloud tc = make_cloud(20, 0.3, 3u);
  const std::size_t np = tc.x.size();
  const double h = tc.s[0];
  std::vector<std::int32_t> phase(np);
  std::vector<double> ua(np, 1.0), va(np, 0.3), f(np), g(np);
  for (std::size_t i = 0; i < np; ++i) {
    phase[i] = tc.x[i] < 0.5 ? 0 : 1;
    f[i] = phase[i];
  }
  MaflOptions opt;
  opt.limiter = MaflOptions::Limiter::none;
  mafl_convect(tc.cloud(), phase, ua, va, 0.8 * h, f, g, opt);
  double err = 0.0;
  for (std::size_t i = 0; i < np; ++i) err = std::max(err, std::abs(g[i] - f[i]));
  EXPECT_LT(err, 1.0e-12);
  mafl_convect(tc.cloud(), {}, ua, va, 0.8 * h, f, g, opt);  // single phase: the jump is convected
  err = 0.0;
  for (std::size_t i = 0; i < np; ++i) err = std::max(err, std::abs(g[i] - f[i]));
  EXPECT_GT(err, 0.1);
}

TEST(FluidMafl, OperatorConvectsSeveralFields) {
  // One build, several fields: identical to one-shot calls.
  const TestCloud tc = make_cloud(16, 0.25, 4u);
  const std::size_t np = tc.x.size();
  std::vector<double> ua(np), va(np), f1(np), f2(np), g(np), ref(np);
  for (std::size_t i = 0; i < np; ++i) {
    ua[i] = std::cos(3.0 * tc.y[i]);
    va[i] = 0.5 * std::sin(2.0 * tc.x[i]);
    f1[i] = std::exp(-10.0 * tc.x[i] * tc.y[i]);
    f2[i] = tc.x[i] - tc.y[i];
  }
  const double dt = 0.9 * tc.s[0];
  MaflConvection op;
  op.build(tc.cloud(), {}, ua, va, dt);
  for (const auto* f : {&f1, &f2}) {
    op.apply(*f, g);
    mafl_convect(tc.cloud(), {}, ua, va, dt, *f, ref);
    for (std::size_t i = 0; i < np; ++i) EXPECT_EQ(g[i], ref[i]);
  }
}

// ---------------------------------------------------------------------------------------------
// Verification: pure advection on fixed points

TEST(FluidMafl, TranslatingGaussian) {
  const auto lattice = gaussian_series(0.0);
  const auto jittered = gaussian_series(kJitter);
  print_table("MAFL, translating Gaussian (sigma = 0.06, |u| t = 0.5, q = 0.5, Eulerian points)",
              {{"lattice", lattice}, {"jittered ±0.25Δr", jittered}});
  for (const auto* rs : {&lattice, &jittered})
    for (const auto& r : *rs) expect_no_new_extrema(r);
  EXPECT_GE(order(lattice[1], lattice[2]), 1.5);
  EXPECT_GE(order(lattice[0], lattice[1]), 1.5);
  EXPECT_GE(order(jittered[1], jittered[2]), 1.5);
  EXPECT_GT(lattice[2].peak, 0.97);
  EXPECT_GT(jittered[2].peak, 0.97);
}

TEST(FluidMafl, RotatingCosineHill) {
  const auto lattice = hill_series(0.0);
  const auto jittered = hill_series(kJitter);
  print_table("MAFL, rotating cosine hill (radius 0.15, one revolution, q_max = 0.5, Eulerian points)",
              {{"lattice", lattice}, {"jittered ±0.25Δr", jittered}});
  for (const auto* rs : {&lattice, &jittered}) {
    for (const auto& r : *rs) expect_no_new_extrema(r);
    EXPECT_LT((*rs)[2].l2, (*rs)[1].l2);
    EXPECT_LT((*rs)[1].l2, (*rs)[0].l2);
    EXPECT_GE(order((*rs)[1], (*rs)[2]), 1.0);
  }
}

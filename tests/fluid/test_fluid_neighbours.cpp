// Cell-linked-list neighbour search against the O(N²) oracle on uniform, jittered and graded
// clouds, with and without periodicity in x; exact set equality is required.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "particles/neighbour_search.hpp"

using namespace boilcht::fluid;

namespace {
struct CloudData {
  std::vector<double> x, y, s;
};

// nx × ny lattice of spacing dr(x), jittered by ±jitter·dr, search radius k·dr_i.
CloudData make_cloud(int nx, int ny, double jitter, bool graded, double k, unsigned seed) {
  CloudData c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double x = 0.0;
  for (int i = 0; i < nx; ++i) {
    const double dr = graded ? 0.5 + 1.5 * i / (nx - 1.0) : 1.0;  // spacing grades 0.5 → 2
    for (int j = 0; j < ny; ++j) {
      c.x.push_back(x + 0.5 * dr + jitter * dr * u(rng));
      c.y.push_back((j + 0.5) * dr + jitter * dr * u(rng));
      c.s.push_back(k * dr);
    }
    x += dr;
  }
  return c;
}

void expect_same_as_brute_force(const CloudData& c, const Periodicity& p) {
  NeighbourList list;
  list.build(c.x, c.y, c.s, p);
  const auto ref = brute_force_neighbours(c.x, c.y, c.s, p);
  ASSERT_EQ(list.size(), ref.size());
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const auto got = list.of(i);
    ASSERT_EQ(std::vector<std::int32_t>(got.begin(), got.end()), ref[i]) << "particle " << i;
    pairs += ref[i].size();
  }
  std::printf("N = %zu, pairs = %zu (mean %.2f neighbours): identical to brute force\n", ref.size(),
              pairs, static_cast<double>(pairs) / ref.size());
  EXPECT_GT(pairs, 0u);
}
}  // namespace

TEST(FluidNeighbours, UniformLattice) {
  expect_same_as_brute_force(make_cloud(30, 20, 0.0, false, 3.1, 1), Periodicity{});
}

TEST(FluidNeighbours, JitteredCloud) {
  expect_same_as_brute_force(make_cloud(30, 25, 0.3, false, 2.1, 2), Periodicity{});
  expect_same_as_brute_force(make_cloud(30, 25, 0.45, false, 4.0, 3), Periodicity{});
}

TEST(FluidNeighbours, GradedCloud) {
  expect_same_as_brute_force(make_cloud(40, 30, 0.2, true, 3.1, 4), Periodicity{});
}

TEST(FluidNeighbours, PeriodicX) {
  const CloudData c = make_cloud(24, 20, 0.3, false, 3.1, 5);
  Periodicity p{true, 0.0, 24.0};
  // Wrap the jittered positions into the strip.
  CloudData w = c;
  for (auto& x : w.x) x = p.wrap(x);
  expect_same_as_brute_force(w, p);
  // A particle at the left edge sees one at the right edge.
  NeighbourList list;
  list.build(w.x, w.y, w.s, p);
  bool across = false;
  for (std::size_t i = 0; i < w.x.size() && !across; ++i)
    for (auto j : list.of(i)) across = across || std::abs(w.x[i] - w.x[static_cast<std::size_t>(j)]) > 12.0;
  EXPECT_TRUE(across);
}

TEST(FluidNeighbours, NarrowPeriodicStripDoesNotDuplicate) {
  const CloudData c = make_cloud(7, 10, 0.0, false, 3.1, 6);  // 7 cells wide, radius 3.1: 2 grid cells
  expect_same_as_brute_force(c, Periodicity{true, 0.0, 7.0});
}

// The wall mapping alone: a constant temperature is reproduced exactly, heat is conserved to
// round-off for particle spacing / face cell width = 0.3, 1 and 2.7 (and with periodic wrap),
// and the two maps are transposes of each other (Σ T_j Q_j identical on both sides).
#include <gtest/gtest.h>

#include <boilcht/coupling/interface_mapping.hpp>

#include <cmath>
#include <numeric>
#include <random>

namespace {

using boilcht::coupling::InterfaceMapping;
using boilcht::coupling::MappingError;

struct Wall {
  std::vector<double> faces, x, width;
};

// nx cells over [0, W]; particles of spacing ratio·(W/nx) laid from x = Δr/2, as the fluid does.
Wall make_wall(int nx, double ratio, double W = 2.0e-3) {
  Wall w;
  for (int i = 0; i <= nx; ++i) w.faces.push_back(W * i / nx);
  const double dr = ratio * W / nx;
  for (double x = 0.5 * dr; x < W; x += dr) {
    w.x.push_back(x);
    w.width.push_back(dr);
  }
  return w;
}

class Ratios : public ::testing::TestWithParam<double> {};

TEST_P(Ratios, HeatIsConservedToRoundOffAndConstantsAreExact) {
  for (bool periodic : {false, true}) {
    const Wall w = make_wall(7, GetParam());
    const InterfaceMapping map(w.faces, w.x, w.width, periodic);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> heat(-1.0, 3.0);
    std::vector<double> q(map.points());
    for (auto& v : q) v = heat(rng);
    std::vector<double> cells(map.cells());
    map.to_cells(q, cells);
    const double sum_points = std::accumulate(q.begin(), q.end(), 0.0);
    const double sum_cells = std::accumulate(cells.begin(), cells.end(), 0.0);
    const double scale = std::accumulate(q.begin(), q.end(), 0.0, [](double a, double b) { return a + std::abs(b); });
    EXPECT_LE(std::abs(sum_points - sum_cells), 1e-14 * scale) << "ratio " << GetParam() << " periodic " << periodic;

    std::vector<double> temperature(map.cells(), 373.15);
    std::vector<double> at_points(map.points());
    map.to_points(temperature, at_points);
    for (double t : at_points) EXPECT_DOUBLE_EQ(t, 373.15);

    // Transpose (duality): Σ_j T_j Q_j = Σ_i T_i Q_i for any cell temperature field.
    for (std::size_t i = 0; i < temperature.size(); ++i) temperature[i] = 300.0 + 10.0 * std::sin(1.0 + i);
    map.to_points(temperature, at_points);
    const double fluid_side = std::inner_product(at_points.begin(), at_points.end(), q.begin(), 0.0);
    const double heater_side = std::inner_product(temperature.begin(), temperature.end(), cells.begin(), 0.0);
    EXPECT_NEAR(fluid_side, heater_side, 1e-12 * std::abs(heater_side));
  }
}

INSTANTIATE_TEST_SUITE_P(SpacingOverCellWidth, Ratios, ::testing::Values(0.3, 1.0, 2.7));

TEST(InterfaceMapping, MatchingGridIsTheIdentity) {
  const Wall w = make_wall(5, 1.0);
  const InterfaceMapping map(w.faces, w.x, w.width, false);
  std::vector<double> q = {1, 2, 3, 4, 5}, cells(5);
  map.to_cells(q, cells);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(cells[i], q[i], 1e-15 * q[i]);
}

TEST(InterfaceMapping, PeriodicSegmentWrapsAround) {
  // One particle centred on x = 0 of a periodic wall: half its heat goes to the last cell.
  const std::vector<double> faces = {0.0, 1.0, 2.0, 3.0, 4.0};
  const std::vector<double> x = {0.0}, width = {1.0};
  const InterfaceMapping periodic(faces, x, width, true);
  std::vector<double> q = {2.0}, cells(4);
  periodic.to_cells(q, cells);
  EXPECT_DOUBLE_EQ(cells[0], 1.0);
  EXPECT_DOUBLE_EQ(cells[3], 1.0);
  // Without periodicity the part outside the heater is folded back onto the cells it overlaps.
  const InterfaceMapping clipped(faces, x, width, false);
  clipped.to_cells(q, cells);
  EXPECT_DOUBLE_EQ(cells[0], 2.0);
  EXPECT_DOUBLE_EQ(cells[3], 0.0);
}

TEST(InterfaceMapping, ParticleOffTheHeaterIsAnError) {
  const std::vector<double> faces = {0.0, 1.0};
  const std::vector<double> x = {3.0}, width = {0.5};
  EXPECT_THROW(InterfaceMapping(faces, x, width, false), MappingError);
}

}  // namespace

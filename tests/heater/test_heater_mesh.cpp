// Unit: layered grid with geometric grading.
#include <gtest/gtest.h>

#include <numeric>

#include "heater_mesh.hpp"
#include "heater_test_support.hpp"

namespace boilcht::heater {
namespace {

using testing::layer;

TEST(HeaterMesh, GradedLayerSumsToThicknessWithTheRatio) {
  for (double r : {1.0, 1.1, 1.5, 0.8}) {
    const auto d = graded_cell_thicknesses(2.5e-4, 12, r);
    ASSERT_EQ(d.size(), 12u);
    EXPECT_NEAR(std::accumulate(d.begin(), d.end(), 0.0), 2.5e-4, 1e-15 * 2.5e-4 * 12) << r;
    for (std::size_t k = 1; k < d.size(); ++k) EXPECT_NEAR(d[k] / d[k - 1], r, 1e-12) << r;
  }
}

TEST(HeaterMesh, LayersStackFromTheBottomAndGradeTowardTheWettedFace) {
  HeaterConfig c;
  c.width_m = 2e-3;
  c.cells_x = 4;
  c.layers = {layer("foil", 1e-4, 5, 1, 1, 1, true, 1.2), layer("substrate", 5e-4, 10, 1, 1, 1, false)};
  const HeaterMesh m = build_heater_mesh(c);
  EXPECT_EQ(m.nx, 4);
  EXPECT_EQ(m.ny, 15);
  EXPECT_EQ(m.cells(), 60);
  EXPECT_EQ(m.cell(3, 2), 11);
  EXPECT_DOUBLE_EQ(m.x_faces_m.back(), 2e-3);
  EXPECT_EQ(m.y_faces_m.front(), 0.0);
  EXPECT_DOUBLE_EQ(m.y_faces_m[10], 5e-4);  // substrate top pinned exactly
  EXPECT_DOUBLE_EQ(m.y_faces_m.back(), 6e-4);
  for (int j = 0; j < 10; ++j) EXPECT_EQ(m.layer_of_row[j], 1);
  for (int j = 10; j < 15; ++j) EXPECT_EQ(m.layer_of_row[j], 0);
  // Foil graded 1.2 away from the wetted face: the top cell is the thinnest.
  for (int j = 11; j < 15; ++j) {
    const double below = m.y_faces_m[j] - m.y_faces_m[j - 1];
    const double here = m.y_faces_m[j + 1] - m.y_faces_m[j];
    EXPECT_NEAR(below / here, 1.2, 1e-9);
  }
}

}  // namespace
}  // namespace boilcht::heater

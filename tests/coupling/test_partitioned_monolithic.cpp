// Partitioned against monolithic: the conjugate-contact stack with a finite liquid layer (60 µm,
// free top = adiabatic), once through the exchanger (heater + MPS fluid) and once by the heater
// module alone with the liquid as its top layer (same cells as particles). Temperature profiles in
// both bodies must agree within 0.5 % of the rise (100 K), for both coupling schemes.
#include <gtest/gtest.h>

#include <boilcht/coupling/coupling_scheme.hpp>
#include <boilcht/coupling/wall_exchanger.hpp>
#include <boilcht/fluid/fluid.hpp>
#include <boilcht/heater/heater.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "scene.hpp"

namespace {

constexpr double layer_m = 6e-5, spacing_m = 5e-6, end_s = 0.02;

class PartitionedMonolithic : public ::testing::TestWithParam<std::string> {};

TEST_P(PartitionedMonolithic, ProfilesAgreeWithinHalfAPercentOfTheRise) {
  const boilcht::Scene scene = boilcht::load_scene(
      std::filesystem::path(CASES_DIR) / "conjugate_contact.toml",
      {fmt::format("fluid.domain.y_max_m={}", layer_m),  // the block is the whole domain
       "coupling.scheme=\"" + GetParam() + "\""});
  namespace bh = boilcht::heater;
  bh::HeaterSolver heater(*scene.heater);
  boilcht::fluid::FluidSolver fluid(*scene.fluid);
  const boilcht::coupling::WallExchanger exchanger(heater, fluid);
  auto scheme = boilcht::coupling::make_coupling_scheme(scene.coupling, heater, fluid, exchanger);
  for (double t = 0.0; t < end_s;) {
    const double t_end = std::min(end_s, t + fluid.max_dt());
    scheme->advance(t_end);
    t = t_end;
  }

  bh::HeaterConfig mono = *scene.heater;
  const auto& liquid = scene.fluid->liquid;
  bh::Layer water;
  water.name = "water";
  water.thickness_m = layer_m;
  water.cells = static_cast<int>(std::lround(layer_m / spacing_m));
  water.density_kg_m3 = liquid.density_kg_m3;
  water.specific_heat_J_kgK = liquid.specific_heat_J_kgK;
  water.conductivity_W_mK = liquid.conductivity_W_mK;
  water.initial_temperature_K = scene.fluid->blocks.front().temperature_K;
  mono.layers.insert(mono.layers.begin(), water);
  mono.top.bc = bh::FaceBc::adiabatic;
  bh::HeaterSolver monolithic(mono);
  monolithic.advance_to(end_s);

  // Heater: the same cells in both (the monolithic stack has the water rows on top).
  const double rise = 100.0;
  double worst_solid = 0.0;
  const auto& part = heater.temperature();
  const auto& mono_T = monolithic.temperature();
  for (std::size_t c = 0; c < part.size(); ++c) worst_solid = std::max(worst_solid, std::abs(part[c] - mono_T[c]));
  // Liquid: row averages of the fluid particles against the water cells at the same height.
  const auto& p = fluid.particles();
  std::map<long, std::pair<double, int>> rows;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] != boilcht::fluid::Kind::fluid) continue;
    auto& r = rows[std::lround(p.y[k] / spacing_m - 0.5)];
    r.first += p.temperature[k];
    r.second += 1;
  }
  const auto& mesh = monolithic.mesh();
  const double wall_y = mesh.y_faces_m.back() - layer_m;
  double worst_liquid = 0.0;
  int compared = 0;
  for (int j = 0; j < mesh.ny; ++j) {
    const double yc = 0.5 * (mesh.y_faces_m[j] + mesh.y_faces_m[j + 1]) - wall_y;
    if (yc < 0.0) continue;
    const auto it = rows.find(std::lround(yc / spacing_m - 0.5));
    ASSERT_NE(it, rows.end()) << "no particle row at y = " << yc;
    const double row_mean = it->second.first / it->second.second;
    worst_liquid = std::max(worst_liquid, std::abs(row_mean - mono_T[static_cast<std::size_t>(mesh.cell(0, j))]));
    ++compared;
  }
  EXPECT_EQ(compared, water.cells);
  std::printf("[partitioned] %s: worst |dT| solid %.4f K, liquid %.4f K (rise %.0f K) at t = %.3g s\n",
              GetParam().c_str(), worst_solid, worst_liquid, rise, end_s);
  EXPECT_LE(worst_solid, 0.005 * rise);
  EXPECT_LE(worst_liquid, 0.005 * rise);
}

INSTANTIATE_TEST_SUITE_P(Schemes, PartitionedMonolithic, ::testing::Values("serial-explicit", "serial-implicit"));

}  // namespace

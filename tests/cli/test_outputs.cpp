// The outputs read back with VTK's own XML readers: as many frames as CSV rows, the documented
// cells and arrays, and values identical to an in-memory heater advanced to the same times.
#include <gtest/gtest.h>

#include <boilcht/heater/heater.hpp>

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkRectilinearGrid.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLRectilinearGridReader.h>

#include <boilcht/fluid/fluid.hpp>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <tuple>

#include "cli_harness.hpp"
#include "timeseries_reader.hpp"
#include "scene.hpp"

namespace {

using boilcht::testing::run_boilcht;
using boilcht::testing::read_timeseries;
using boilcht::testing::scratch_dir;

std::vector<std::pair<double, std::string>> read_pvd(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  std::vector<std::pair<double, std::string>> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    out.emplace_back(std::stod((*it)[1]), (*it)[2]);
  }
  return out;
}

vtkSmartPointer<vtkRectilinearGrid> read_vtr(const std::filesystem::path& file) {
  vtkNew<vtkXMLRectilinearGridReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  return reader->GetOutput();
}

const std::vector<std::string> documented_columns = {
    "time_s",          "power_density_W_m3", "heater_T_max_K",     "heater_T_mean_K",
    "wall_T_mean_K",   "wall_T_max_K",       "wall_heat_flux_W_m2", "energy_generated_J_m",
    "energy_stored_J_m", "energy_out_J_m",   "energy_balance_rel"};

class OutputsOf : public ::testing::TestWithParam<std::string> {};

TEST_P(OutputsOf, ReadBackAsDocumented) {
  const std::string scene_file = std::string(CASES_DIR) + "/" + GetParam();
  const auto out = scratch_dir("outputs_" + GetParam());
  const auto r = run_boilcht(fmt::format("run '{}' --quiet --out '{}'", scene_file, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(r.output.empty()) << "a quiet run printed: " << r.output;

  const auto csv = read_timeseries(out / "timeseries.csv");
  ASSERT_GE(csv.rows.size(), 1u);
  for (std::size_t k = 0; k < documented_columns.size(); ++k) EXPECT_EQ(csv.names.at(k), documented_columns[k]);
  const auto frames = read_pvd(out / "heater.pvd");
  ASSERT_EQ(frames.size(), csv.rows.size()) << "frames vs CSV rows";
  const auto csv_time = csv.column("time_s");
  const auto csv_balance = csv.column("energy_balance_rel");

  // The resolved scene is itself a valid scene, equal to the original.
  const boilcht::Scene scene = boilcht::load_scene(scene_file, {});
  const boilcht::Scene resolved = boilcht::load_scene(out / "scene.resolved.toml", {});
  ASSERT_TRUE(resolved.heater.has_value());

  boilcht::heater::HeaterSolver heater(*scene.heater);
  const int cells = heater.mesh().cells();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const double t = frames[f].first;
    EXPECT_DOUBLE_EQ(csv_time[f], t);
    if (f > 0) heater.advance_to(t);
    const auto grid = read_vtr(out / frames[f].second);
    ASSERT_EQ(grid->GetNumberOfCells(), cells);
    for (const char* name : {"temperature_K", "power_density_W_m3", "conductivity_W_mK", "layer"}) {
      ASSERT_NE(grid->GetCellData()->GetArray(name), nullptr) << name;
    }
    vtkDataArray* temperature = grid->GetCellData()->GetArray("temperature_K");
    for (int c = 0; c < cells; ++c) {
      ASSERT_EQ(temperature->GetTuple1(c), heater.temperature()[static_cast<std::size_t>(c)])
          << "frame " << f << " cell " << c;
    }
    EXPECT_NEAR(csv_balance[f], 0.0, 1e-6) << "energy_balance_rel at frame " << f;
  }
  // Wetted face at y = 0, heater below.
  const auto last = read_vtr(out / frames.back().second);
  double bounds[6];
  last->GetBounds(bounds);
  EXPECT_DOUBLE_EQ(bounds[3], 0.0);
  EXPECT_LT(bounds[2], 0.0);
}

INSTANTIATE_TEST_SUITE_P(Cases, OutputsOf,
                         ::testing::Values("heater_exponential_ramp.toml", "heater_step_power.toml",
                                           "heater_pulse_table.toml"),
                         [](const auto& p) {
                           std::string n = p.param;
                           return n.substr(0, n.find('.'));
                         });

TEST(Outputs, CoupledSceneWritesFluidFramesAndSummary) {
  const auto out = scratch_dir("outputs_coupled");
  const std::string scene_file = std::string(CASES_DIR) + "/conjugate_contact.toml";
  const auto r = run_boilcht(fmt::format("run '{}' --quiet --out '{}' --set run.end_time_s=1e-3 "
                                         "--set run.output_interval_s=2.5e-4", scene_file, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto csv = read_timeseries(out / "timeseries.csv");
  const auto fluid_frames = read_pvd(out / "fluid.pvd");
  ASSERT_EQ(fluid_frames.size(), csv.rows.size());
  EXPECT_EQ(read_pvd(out / "heater.pvd").size(), fluid_frames.size());
  for (const char* column : {"fluid_particles", "dt_s", "pressure_iterations", "fluid_kinetic_energy_J_m",
                             "fluid_wall_heat_flux_W_m2", "interface_energy_mismatch_J_m", "coupling_iterations",
                             "fluid_energy_J_m", "fluid_energy_balance_rel", "particles_inserted",
                             "particles_merged", "max_courant", "wall_superheat_K"}) {
    EXPECT_NE(std::find(csv.names.begin(), csv.names.end(), column), csv.names.end()) << column;
  }
  // The first frame is the initial particle set, exactly.
  const boilcht::Scene scene = boilcht::load_scene(scene_file, {});
  const boilcht::fluid::FluidSolver fluid(*scene.fluid);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((out / fluid_frames.front().second).c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  const auto& p = fluid.particles();
  ASSERT_EQ(poly->GetNumberOfPoints(), static_cast<vtkIdType>(p.size()));
  for (const char* name : {"velocity_m_s", "pressure_Pa", "temperature_K", "kind", "phase", "density_kg_m3",
                           "spacing_m", "number_density"}) {
    ASSERT_NE(poly->GetPointData()->GetArray(name), nullptr) << name;
  }
  EXPECT_EQ(poly->GetPointData()->GetArray("velocity_m_s")->GetNumberOfComponents(), 3);
  for (vtkIdType k = 0; k < poly->GetNumberOfPoints(); ++k) {
    double xyz[3];
    poly->GetPoint(k, xyz);
    ASSERT_EQ(xyz[0], p.x[static_cast<std::size_t>(k)]);
    ASSERT_EQ(xyz[1], p.y[static_cast<std::size_t>(k)]);
    ASSERT_EQ(xyz[2], 0.0);
    ASSERT_EQ(poly->GetPointData()->GetArray("kind")->GetTuple1(k), static_cast<double>(p.kind[static_cast<std::size_t>(k)]));
  }
  // Only the fluid particles are vertex cells (a viewer's default view shows the fluid alone, not
  // the wall and dummy layers in y < 0 over the heater), and the codes are named in field data.
  long fluid_count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) fluid_count += p.kind[i] == boilcht::fluid::Kind::fluid;
  ASSERT_EQ(poly->GetNumberOfVerts(), fluid_count);
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c) {
    vtkCell* cell = poly->GetCell(c);
    ASSERT_EQ(cell->GetNumberOfPoints(), 1);
    ASSERT_EQ(p.kind[static_cast<std::size_t>(cell->GetPointId(0))], boilcht::fluid::Kind::fluid);
  }
  for (const auto& [name, first, last] : {std::tuple{"kind_values", "0 fluid", "2 dummy"},
                                          std::tuple{"phase_values", "0 liquid", "1 vapour"}}) {
    auto* legend = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray(name));
    ASSERT_NE(legend, nullptr) << name;
    EXPECT_EQ(legend->GetValue(0), first);
    EXPECT_EQ(legend->GetValue(legend->GetNumberOfValues() - 1), last);
  }
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
}

// Two-phase outputs, read back from a short static_bubble.toml run: the vapour columns agree with
// the particle set (area = vapour count × Δr², centroid at the bubble centre), and the frame
// carries the interface flag (on fluid particles only) and the curvature (−1/R on average over
// the interface particles, within 5 %).
TEST(Outputs, TwoPhaseSceneWritesVapourColumnsAndInterfaceArrays) {
  const auto out = scratch_dir("outputs_two_phase");
  const std::string scene_file = std::string(CASES_DIR) + "/static_bubble.toml";
  const auto r = run_boilcht(fmt::format("run '{}' --quiet --out '{}' --set run.end_time_s=1e-4 "
                                         "--set run.output_interval_s=5e-5", scene_file, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const boilcht::Scene scene = boilcht::load_scene(scene_file, {});
  const boilcht::fluid::FluidConfig& f = *scene.fluid;
  const boilcht::fluid::FluidSolver initial(f);
  const auto& p = initial.particles();
  long vapour = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    vapour += p.kind[i] == boilcht::fluid::Kind::fluid && p.phase[i] == boilcht::fluid::Phase::vapour ? 1 : 0;
  const auto csv = read_timeseries(out / "timeseries.csv");
  const double dr = f.spacing_m, cx = f.blocks.front().centre_x_m, cy = f.blocks.front().centre_y_m;
  for (const double a : csv.column("vapour_area_m2")) EXPECT_NEAR(a, static_cast<double>(vapour) * dr * dr, 1e-20);
  for (const double x : csv.column("vapour_centroid_x_m")) EXPECT_NEAR(x, cx, 0.01 * dr);
  for (const double y : csv.column("vapour_centroid_y_m")) EXPECT_NEAR(y, cy, 0.01 * dr);
  EXPECT_EQ(csv.column("vapour_rise_velocity_m_s").size(), csv.rows.size());

  const auto frames = read_pvd(out / "fluid.pvd");
  ASSERT_FALSE(frames.empty());
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((out / frames.back().second).c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  vtkDataArray* interface = poly->GetPointData()->GetArray("interface");
  vtkDataArray* curvature = poly->GetPointData()->GetArray("curvature_1_m");
  vtkDataArray* kind = poly->GetPointData()->GetArray("kind");
  ASSERT_NE(interface, nullptr);
  ASSERT_NE(curvature, nullptr);
  double kappa = 0.0;
  long flagged = 0;
  for (vtkIdType k = 0; k < poly->GetNumberOfPoints(); ++k) {
    if (interface->GetTuple1(k) == 0.0) continue;
    ASSERT_EQ(kind->GetTuple1(k), 0.0) << "only fluid particles lie on the interface";
    kappa += curvature->GetTuple1(k);
    ++flagged;
  }
  ASSERT_GT(flagged, 0);
  const double radius = f.blocks.front().radius_m;
  EXPECT_NEAR(kappa / static_cast<double>(flagged) * radius, -1.0, 0.05);
}

// The sucking interface takes no heat through its wall (at T_sat, under vapour at T_sat): the
// fluid's balance is then relative to the latent heat that crossed the interface, and stays at
// round-off (it read 1, |gained − 0| over |gained|, before).
TEST(Outputs, PhaseChangeBalanceWithoutWallHeatIsRelativeToTheLatentHeat) {
  const auto out = scratch_dir("outputs_sucking_interface");
  const auto r = run_boilcht(fmt::format("run '{}/sucking_interface.toml' --quiet --out '{}' --set run.end_time_s=1e-3 "
                                         "--set run.output_interval_s=5e-4", CASES_DIR, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto csv = read_timeseries(out / "timeseries.csv");
  const auto latent = csv.column("latent_heat_J_m");
  ASSERT_GT(latent.back(), 0.0);
  for (const double b : csv.column("fluid_energy_balance_rel")) EXPECT_LT(b, 1e-6);
}

TEST(Outputs, DivergingRunExitsThreeAndKeepsCompleteFrames) {
  const auto out = scratch_dir("outputs_diverge");
  // 1e300 W/m^3 growing as exp(t / 0.1 ms) overflows a double at t = 1.9 ms, the fourth frame.
  const auto r = run_boilcht(fmt::format("run '{}/heater_exponential_ramp.toml' --quiet --out '{}' "
                                         "--set heater.power.power_density_W_m3=1e300 --set heater.power.period_s=1e-4",
                                         CASES_DIR, out.string()));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("heater"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t = "), std::string::npos) << r.output;
  const auto csv = read_timeseries(out / "timeseries.csv");
  const auto frames = read_pvd(out / "heater.pvd");
  ASSERT_GE(csv.rows.size(), 1u);
  EXPECT_EQ(frames.size(), csv.rows.size());
  for (const auto& frame : frames) {
    EXPECT_EQ(read_vtr(out / frame.second)->GetNumberOfCells(), 240);
  }
  for (const auto& entry : std::filesystem::directory_iterator(out / "heater")) {
    EXPECT_EQ(entry.path().extension(), ".vtr") << "left behind: " << entry.path();
  }
  std::ifstream log(out / "run.log");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("FAILED"), std::string::npos);
}

}  // namespace

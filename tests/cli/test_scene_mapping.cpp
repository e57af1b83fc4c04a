// Every scene key lands in the field it names: each key is set through --set to a value unlike
// its default, and the typed configuration is checked. A mis-wired key would otherwise be read,
// validated, echoed in scene.resolved.toml and silently not used.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lid_driven_cavity.hpp"
#include "errors.hpp"
#include "scene.hpp"

using namespace boilcht::fluid;

namespace {

boilcht::Scene load(const std::string& name, const std::vector<std::string>& sets) {
  return boilcht::load_scene(std::filesystem::path(CASES_DIR) / name, sets);
}

TEST(SceneMapping, FluidKeysReachFluidConfig) {
  const boilcht::Scene s = load(
      "conjugate_contact.toml",
      {"fluid.re_number_density_ratio=2.3", "fluid.re_laplacian_ratio=3.3", "fluid.re_source_density_ratio=2.0",
       "fluid.source_kernel=\"wendland\"",
       "fluid.laplacian_normalisation=\"local\"", "fluid.walls=\"free_slip\"", "fluid.bottom.kind=\"no_slip\"", "fluid.gravity_x_m_s2=0.5",
       "fluid.gravity_y_m_s2=-1.5", "fluid.bottom.tangential_velocity_m_s=0.25", "fluid.top.bc=\"temperature\"",
       "fluid.top.temperature_K=310.0", "fluid.liquid.sound_speed_m_s=1200.0", "fluid.pressure.solver=\"cholmod\"",
       "fluid.pressure.tolerance=1e-9", "fluid.pressure.max_iterations=77", "fluid.pressure.source_relaxation=0.3",
       "fluid.pressure.wall_pressure=\"truncated\"",
       "fluid.pressure.source_density=\"divergence_potential\"",
       "fluid.free_surface.beta=0.95",
       "fluid.free_surface.asymmetry=0.3", "fluid.free_surface.asymmetry_min=0.07",
       "fluid.free_surface.beta_isolated=0.7", "fluid.collision.distance_ratio=0.4", "fluid.collision.restitution=0.3",
       "fluid.time_step.courant=0.1", "fluid.time_step.diffusion_factor=0.4", "fluid.time_step.max_s=1e-3",
       "fluid.blocks[0].velocity_x_m_s=0.01", "fluid.blocks[0].velocity_y_m_s=-0.02", "fluid.motion=\"ale\"",
       "fluid.ale.max_courant=0.7", "fluid.ale.shift_coefficient=0.02", "fluid.ale.max_shift_ratio=0.15",
       "fluid.ale.insert_spacing_ratio=1.8", "fluid.ale.merge_spacing_ratio=0.4",
       "fluid.ale.shift_scaling=\"flow\"",
       "fluid.ale.wall_extension=\"slip\"",
       "fluid.pressure.laplacian=\"conservative\"", "fluid.pressure.first_moment=\"hydrostatic\"",
       "fluid.spacing.kind=\"graded\"", "fluid.spacing.wall=\"top\"", "fluid.spacing.spacing_max_m=1e-5",
       "fluid.spacing.growth_ratio=1.3"});
  ASSERT_TRUE(s.fluid.has_value());
  const boilcht::fluid::FluidConfig& f = *s.fluid;
  EXPECT_EQ(f.re_number_density, 2.3);
  EXPECT_EQ(f.re_laplacian, 3.3);
  EXPECT_EQ(f.re_source_density, 2.0);
  EXPECT_EQ(f.source_kernel, KernelType::wendland);
  EXPECT_EQ(f.laplacian_normalisation, LaplacianNormalisation::local);
  // [fluid] walls is the default of every side; a side's own kind overrides it.
  EXPECT_EQ(f.bottom.kind, boilcht::fluid::WallKind::no_slip);
  EXPECT_EQ(f.top.kind, boilcht::fluid::WallKind::free_slip);
  EXPECT_EQ(f.gravity_x_m_s2, 0.5);
  EXPECT_EQ(f.gravity_y_m_s2, -1.5);
  EXPECT_TRUE(f.bottom.present);
  EXPECT_EQ(f.bottom.thermal, boilcht::fluid::WallThermal::temperature);  // coupled
  EXPECT_EQ(f.bottom.tangential_velocity_m_s, 0.25);
  EXPECT_TRUE(f.top.present);
  EXPECT_EQ(f.top.thermal, boilcht::fluid::WallThermal::temperature);
  EXPECT_EQ(f.top.temperature_K, 310.0);
  EXPECT_FALSE(f.left.present);  // periodic
  EXPECT_EQ(f.liquid.sound_speed_m_s, 1200.0);
  EXPECT_EQ(f.liquid.conductivity_W_mK, 0.6097396362519268);
  EXPECT_EQ(f.pressure.solver, PressureSolver::cholmod);
  EXPECT_EQ(f.pressure.tolerance, 1e-9);
  EXPECT_EQ(f.pressure.max_iterations, 77);
  EXPECT_EQ(f.pressure.source_relaxation, 0.3);
  EXPECT_EQ(f.pressure.wall_pressure, WallPressure::truncated);
  EXPECT_EQ(f.pressure.source_density, boilcht::fluid::SourceDensity::divergence_potential);
  EXPECT_EQ(f.free_surface.beta, 0.95);
  EXPECT_EQ(f.free_surface.asymmetry, 0.3);
  EXPECT_EQ(f.free_surface.asymmetry_min, 0.07);
  EXPECT_EQ(f.free_surface.beta_isolated, 0.7);
  EXPECT_EQ(f.collision.distance_ratio, 0.4);
  EXPECT_EQ(f.collision.restitution, 0.3);
  EXPECT_EQ(f.time_step.courant, 0.1);
  EXPECT_EQ(f.time_step.diffusion_factor, 0.4);
  EXPECT_EQ(f.time_step.max_s, 1e-3);
  ASSERT_EQ(f.blocks.size(), 1u);
  EXPECT_EQ(f.blocks[0].temperature_K, 300.0);
  EXPECT_EQ(f.blocks[0].velocity_x_m_s, 0.01);
  EXPECT_EQ(f.blocks[0].velocity_y_m_s, -0.02);
  EXPECT_EQ(f.spacing_m, 5e-6);
  EXPECT_EQ(f.domain.y_max, 4e-4);
  EXPECT_EQ(f.motion, Motion::ale);
  EXPECT_EQ(f.ale.max_courant, 0.7);
  EXPECT_EQ(f.ale.shift_coefficient, 0.02);
  EXPECT_EQ(f.ale.max_shift_ratio, 0.15);
  EXPECT_EQ(f.ale.insert_spacing_ratio, 1.8);
  EXPECT_EQ(f.ale.merge_spacing_ratio, 0.4);
  EXPECT_EQ(f.ale.shift_scaling, ShiftScaling::flow);
  EXPECT_EQ(f.ale.wall_extension, WallExtension::slip);
  EXPECT_EQ(f.pressure.laplacian, PressureLaplacian::conservative);
  EXPECT_EQ(f.pressure.first_moment, FirstMoment::hydrostatic);
  EXPECT_EQ(f.spacing_field.kind, SpacingLayout::graded);
  EXPECT_EQ(f.spacing_field.wall, GradedFrom::top);
  EXPECT_EQ(f.spacing_field.spacing_max_m, 1e-5);
  EXPECT_EQ(f.spacing_field.growth_ratio, 1.3);
}

// cases/cavity_re100.toml is the configuration that tests/fluid/test_cavity_re100.cpp verifies
// against Ghia et al. (its 40 × 40 run): the same geometry, walls, properties and motion.
TEST(SceneMapping, CavitySceneIsTheVerifiedCavity) {
  const boilcht::Scene s = load("cavity_re100.toml", {});
  ASSERT_TRUE(s.fluid.has_value());
  const boilcht::fluid::FluidConfig& f = *s.fluid;
  boilcht::fluid::FluidConfig t = boilcht::fluid::testing::lid_driven_cavity(40, 100.0, boilcht::fluid::Motion::eulerian);
  t.liquid.sound_speed_m_s = 1.0;
  EXPECT_EQ(f.motion, t.motion);
  EXPECT_DOUBLE_EQ(f.spacing_m, t.spacing_m);
  EXPECT_EQ(f.domain.x_min, t.domain.x_min);
  EXPECT_EQ(f.domain.x_max, t.domain.x_max);
  EXPECT_EQ(f.domain.y_min, t.domain.y_min);
  EXPECT_EQ(f.domain.y_max, t.domain.y_max);
  for (const auto* side : {&f.bottom, &f.left, &f.right, &f.top}) EXPECT_TRUE(side->present);
  EXPECT_EQ(f.top.tangential_velocity_m_s, t.top.tangential_velocity_m_s);
  EXPECT_EQ(f.bottom.tangential_velocity_m_s, 0.0);
  EXPECT_EQ(f.left.tangential_velocity_m_s, 0.0);
  EXPECT_EQ(f.right.tangential_velocity_m_s, 0.0);
  EXPECT_EQ(f.bottom.kind, t.bottom.kind);
  EXPECT_EQ(f.top.kind, t.top.kind);
  EXPECT_EQ(f.left.kind, t.left.kind);
  EXPECT_EQ(f.right.kind, t.right.kind);
  EXPECT_EQ(f.gravity_x_m_s2, 0.0);
  EXPECT_EQ(f.gravity_y_m_s2, 0.0);
  EXPECT_EQ(f.liquid.density_kg_m3, t.liquid.density_kg_m3);
  EXPECT_DOUBLE_EQ(f.liquid.viscosity_Pa_s, t.liquid.viscosity_Pa_s);
  EXPECT_EQ(f.liquid.sound_speed_m_s, t.liquid.sound_speed_m_s);
  EXPECT_EQ(f.time_step.courant, t.time_step.courant);
  EXPECT_EQ(f.ale.max_courant, t.ale.max_courant);
  EXPECT_EQ(f.pressure.solver, t.pressure.solver);
  EXPECT_EQ(f.pressure.wall_pressure, t.pressure.wall_pressure);
  ASSERT_EQ(f.blocks.size(), 1u);
  EXPECT_EQ(f.blocks[0].region.x_max, t.domain.x_max);
  EXPECT_EQ(f.blocks[0].region.y_max, t.domain.y_max);
  EXPECT_EQ(s.run.end_time_s, 12.0);
}

TEST(SceneMapping, TwoPhaseKeysReachFluidConfig) {
  const boilcht::Scene s = load(
      "static_bubble.toml",
      {"fluid.surface_tension_N_m=0.07", "fluid.vapour.density_kg_m3=1.5", "fluid.vapour.viscosity_Pa_s=2e-5",
       "fluid.vapour.conductivity_W_mK=0.03", "fluid.vapour.specific_heat_J_kgK=2100.0",
       "fluid.vapour.sound_speed_m_s=400.0", "fluid.blocks[0].centre_x_m=9e-4", "fluid.blocks[0].centre_y_m=1.1e-3",
       "fluid.blocks[0].radius_m=4e-4", "fluid.blocks[1].phase=\"liquid\"", "fluid.blocks[1].shape=\"rectangle\"",
       "fluid.contact_angle_deg=45.0", "fluid.viscous_stress=\"full\""});
  ASSERT_TRUE(s.fluid.has_value());
  const boilcht::fluid::FluidConfig& f = *s.fluid;
  EXPECT_EQ(f.surface_tension_N_m, 0.07);
  EXPECT_EQ(f.contact_angle_deg, 45.0);
  EXPECT_EQ(f.viscous_stress, ViscousStress::full);
  EXPECT_EQ(f.vapour.density_kg_m3, 1.5);
  EXPECT_EQ(f.vapour.viscosity_Pa_s, 2e-5);
  EXPECT_EQ(f.vapour.conductivity_W_mK, 0.03);
  EXPECT_EQ(f.vapour.specific_heat_J_kgK, 2100.0);
  EXPECT_EQ(f.vapour.sound_speed_m_s, 400.0);
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_EQ(f.blocks[0].phase, boilcht::fluid::Phase::vapour);
  EXPECT_EQ(f.blocks[0].shape, boilcht::fluid::FluidBlock::Shape::circle);
  EXPECT_EQ(f.blocks[0].centre_x_m, 9e-4);
  EXPECT_EQ(f.blocks[0].centre_y_m, 1.1e-3);
  EXPECT_EQ(f.blocks[0].radius_m, 4e-4);
  EXPECT_EQ(f.blocks[1].phase, boilcht::fluid::Phase::liquid);
  EXPECT_EQ(f.blocks[1].shape, boilcht::fluid::FluidBlock::Shape::rectangle);
}

// Without the key there is no wall-adhesion condition (FluidConfig's 0), and a circle may be cut
// by the domain's edge (a bubble resting on the bottom wall).
TEST(SceneMapping, ContactAngleAbsentMeansNoAdhesion) {
  const boilcht::Scene s = load("static_bubble.toml", {"fluid.blocks[0].centre_y_m=0.0"});
  ASSERT_TRUE(s.fluid.has_value());
  EXPECT_EQ(s.fluid->contact_angle_deg, 0.0);
  EXPECT_EQ(s.fluid->blocks[0].centre_y_m, 0.0);
}

// amg_setup_interval belongs to amg_cg (the default solver) alone; default 8.
TEST(SceneMapping, AmgSetupIntervalReachesFluidConfig) {
  EXPECT_EQ(load("dam_break.toml", {}).fluid->pressure.amg_setup_interval, 8);
  const boilcht::Scene s = load("dam_break.toml", {"fluid.pressure.amg_setup_interval=6"});
  ASSERT_TRUE(s.fluid.has_value());
  EXPECT_EQ(s.fluid->pressure.amg_setup_interval, 6);
}

TEST(SceneMapping, CouplingKeysReachCouplingConfig) {
  const boilcht::Scene s = load("conjugate_contact.toml",
                                {"coupling.scheme=\"serial-implicit\"", "coupling.tolerance_K=2e-3",
                                 "coupling.max_iterations=9", "coupling.initial_relaxation=0.7"});
  EXPECT_EQ(s.coupling.scheme, "serial-implicit");
  EXPECT_EQ(s.coupling.tolerance_K, 2e-3);
  EXPECT_EQ(s.coupling.max_iterations, 9);
  EXPECT_EQ(s.coupling.initial_relaxation, 0.7);
  EXPECT_EQ(s.heater->top.bc, boilcht::heater::FaceBc::coupled);
  EXPECT_TRUE(s.heater->periodic_sides);
}

TEST(SceneMapping, HeaterKeysReachHeaterConfig) {
  namespace bh = boilcht::heater;
  const boilcht::Scene s = load(
      "heater_exponential_ramp.toml",
      {"heater.bottom.bc=\"heat_flux\"", "heater.bottom.heat_flux_W_m2=1e4", "heater.sides.bc=\"periodic\"",
       "heater.layers[1].grading_ratio=1.3", "heater.layers[1].initial_temperature_K=320.0",
       "heater.solver.linear_solver=\"spgmr\"", "heater.solver.max_step_s=1e-4", "heater.solver.rtol=1e-8",
       "heater.solver.atol_K=1e-7"});
  const bh::HeaterConfig& h = *s.heater;
  EXPECT_EQ(h.width_m, 2e-3);
  EXPECT_EQ(h.cells_x, 8);
  EXPECT_EQ(h.top.bc, bh::FaceBc::convection);
  EXPECT_EQ(h.top.htc_W_m2K, 5000.0);
  EXPECT_EQ(h.top.ambient_K, 300.0);
  EXPECT_EQ(h.bottom.bc, bh::FaceBc::heat_flux);
  EXPECT_EQ(h.bottom.heat_flux_W_m2, 1e4);
  EXPECT_TRUE(h.periodic_sides);
  ASSERT_EQ(h.layers.size(), 2u);
  EXPECT_EQ(h.layers[0].name, "platinum_film");
  EXPECT_TRUE(h.layers[0].heated);
  EXPECT_FALSE(h.layers[1].heated);
  EXPECT_EQ(h.layers[0].initial_temperature_K, 300.0);  // the heater's, filled in
  EXPECT_EQ(h.layers[1].grading_ratio, 1.3);
  EXPECT_EQ(h.layers[1].initial_temperature_K, 320.0);
  EXPECT_EQ(h.power.shape, bh::PowerShape::exponential);
  EXPECT_EQ(h.power.period_s, 5e-3);
  EXPECT_EQ(h.solver.linear_solver, bh::LinearSolver::spgmr);
  EXPECT_EQ(h.solver.max_step_s, 1e-4);
  EXPECT_EQ(h.solver.rtol, 1e-8);
  EXPECT_EQ(h.solver.atol_K, 1e-7);

  const boilcht::Scene linear = load("heater_step_power.toml", {"heater.power.shape=\"linear\"",
                                                                "heater.power.ramp_rate_W_m3_s=1e12"});
  EXPECT_EQ(linear.heater->power.shape, bh::PowerShape::linear);
  EXPECT_EQ(linear.heater->power.ramp_rate_W_m3_s, 1e12);
  const boilcht::Scene fixed = load("heater_step_power.toml", {"heater.bottom.bc=\"temperature\"",
                                                               "heater.bottom.temperature_K=310.0"});
  EXPECT_EQ(fixed.heater->bottom.bc, bh::FaceBc::temperature);
  EXPECT_EQ(fixed.heater->bottom.temperature_K, 310.0);
  const boilcht::Scene table = load("heater_pulse_table.toml", {});
  EXPECT_EQ(table.heater->power.table_time_s.size(), 7u);
  EXPECT_EQ(table.heater->power.table_power_density_W_m3[1], 4e10);
}

}  // namespace

namespace {

// Keys that must agree are derived: a coupled fluid spans the heater's wetted face unless the
// scene sets its x edges, and a rectangular block without edges is the whole domain, so
// coarsening a coupled scene is one --set on the heater (conjugate_contact.toml sets neither).
TEST(SceneMapping, CoupledFluidWidthFollowsTheHeater) {
  const boilcht::Scene s = boilcht::load_scene(std::string(CASES_DIR) + "/conjugate_contact.toml",
                                               {"heater.width_m=1e-4", "heater.cells_x=20", "fluid.spacing_m=1e-5"});
  ASSERT_TRUE(s.fluid.has_value());
  const boilcht::fluid::Rect& d = s.fluid->domain;
  EXPECT_EQ(d.x_min, 0.0);
  EXPECT_EQ(d.x_max, 1e-4);
  EXPECT_EQ(d.y_min, 0.0);
  EXPECT_EQ(d.y_max, 4e-4);
  const boilcht::fluid::Rect& b = s.fluid->blocks.at(0).region;
  EXPECT_EQ(b.x_min, d.x_min);
  EXPECT_EQ(b.x_max, d.x_max);
  EXPECT_EQ(b.y_min, d.y_min);
  EXPECT_EQ(b.y_max, d.y_max);
  // The resolved scene writes the derived values out.
  EXPECT_EQ(s.resolved["fluid"]["domain"]["x_max_m"].value<double>(), 1e-4);
  EXPECT_EQ(s.resolved["fluid"]["blocks"][0]["x_max_m"].value<double>(), 1e-4);
}

// A block's edges, given, win over the domain's; they come all four or none.
TEST(SceneMapping, BlockEdgesGivenOverrideTheDomain) {
  const boilcht::Scene s = boilcht::load_scene(
      std::string(CASES_DIR) + "/conjugate_contact.toml",
      {"fluid.blocks[0].x_min_m=0.0", "fluid.blocks[0].x_max_m=5e-5", "fluid.blocks[0].y_min_m=0.0",
       "fluid.blocks[0].y_max_m=2e-4"});
  EXPECT_EQ(s.fluid->blocks.at(0).region.y_max, 2e-4);
  EXPECT_EQ(s.fluid->blocks.at(0).region.x_max, 5e-5);
  EXPECT_THROW(boilcht::load_scene(std::string(CASES_DIR) + "/conjugate_contact.toml", {"fluid.blocks[0].y_max_m=2e-4"}),
               boilcht::InputError);
}

// [fluid.nucleation]: a site spacing puts the sites at the centres of equal intervals of the
// wall (0.3 mm at 0.1 mm: 0.05, 0.15, 0.25 mm), and the reported wall layer is the key's.
TEST(SceneMapping, NucleationSiteSpacingAndWallLayerReachTheSites) {
  const auto dir = std::filesystem::temp_directory_path() / "boilcht_scene_mapping_nucleation";
  std::filesystem::create_directories(dir);
  std::ifstream in(std::string(CASES_DIR) + "/rapid_transient_nucleate.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  const std::string sites = "sites_x_m = [1.5e-4]";
  ASSERT_NE(scene.find(sites), std::string::npos);
  scene.replace(scene.find(sites), sites.size(), "site_spacing_m = 1.0e-4");
  std::ofstream(dir / "scene.toml") << scene;
  std::filesystem::copy_file(std::filesystem::path(CASES_DIR) / "rapid_transient_nucleate_power.csv",
                             dir / "rapid_transient_nucleate_power.csv",
                             std::filesystem::copy_options::overwrite_existing);
  const boilcht::Scene s = boilcht::load_scene(dir / "scene.toml", {"fluid.nucleation.wall_layer_thickness_m=3e-5"});
  ASSERT_TRUE(s.nucleation);
  ASSERT_EQ(s.nucleation->sites_x_m.size(), 3u);
  EXPECT_NEAR(s.nucleation->sites_x_m[0], 0.5e-4, 1e-15);
  EXPECT_NEAR(s.nucleation->sites_x_m[1], 1.5e-4, 1e-15);
  EXPECT_NEAR(s.nucleation->sites_x_m[2], 2.5e-4, 1e-15);
  EXPECT_EQ(s.nucleation->wall_layer_m, 3e-5);
}

}  // namespace

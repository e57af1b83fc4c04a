// Scene loading for [fluid] (physics.fluid = "mps") and [coupling]: keys documented in
// cases/README.md, defaults from boilcht::fluid::FluidConfig (liquid water at 293.15 K, 1 atm,
// shared/reference/liquid_water_1atm.csv).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <numbers>

#include "errors.hpp"
#include "scene.hpp"
#include "scene_reader.hpp"

namespace boilcht {

namespace {

// A key's range, as the fluid library defines it (boilcht/fluid/config_limits.hpp).
Range range(const fluid::Interval& i) {
  Range r;
  if (std::isfinite(i.min)) r.min = i.min;
  if (std::isfinite(i.max)) r.max = i.max;
  r.min_exclusive = i.min_open;
  r.max_exclusive = i.max_open;
  return r;
}

// A rectangle; an edge left out takes its value in `fallback` (NaN there: the edge is required).
// A coupled domain without x edges spans the heater. all_or_none (a block): its edges come all or
// none, and none is the whole domain (the fallback); a partial set names the missing edge.
fluid::Rect read_rect(const SceneTable& t, const fluid::Rect& fallback, bool all_or_none) {
  t.expect({"x_min_m", "x_max_m", "y_min_m", "y_max_m"});
  const std::optional<double> given[] = {t.optional_real("x_min_m", Range{}), t.optional_real("x_max_m", Range{}),
                                         t.optional_real("y_min_m", Range{}), t.optional_real("y_max_m", Range{})};
  const bool none = !given[0] && !given[1] && !given[2] && !given[3];
  const auto edge = [&](int k, const char* key, double v) {
    if (given[k]) return *given[k];
    return std::isnan(v) || (all_or_none && !none) ? t.real(key, Range{}) : t.real(key, v, Range{});
  };
  fluid::Rect r;
  r.x_min = edge(0, "x_min_m", fallback.x_min);
  r.x_max = edge(1, "x_max_m", fallback.x_max);
  r.y_min = edge(2, "y_min_m", fallback.y_min);
  r.y_max = edge(3, "y_max_m", fallback.y_max);
  if (!(r.x_max > r.x_min)) t.fail("x_max_m", fmt::format("must exceed x_min_m = {}", r.x_min));
  if (!(r.y_max > r.y_min)) t.fail("y_max_m", fmt::format("must exceed y_min_m = {}", r.y_min));
  return r;
}

// Properties of one phase ([fluid.liquid], [fluid.vapour]).
fluid::PhaseProperties read_phase(const SceneTable& t, const fluid::PhaseProperties& defaults) {
  fluid::PhaseProperties p;
  p.density_kg_m3 = t.real("density_kg_m3", defaults.density_kg_m3, Range::positive());
  p.viscosity_Pa_s = t.real("viscosity_Pa_s", defaults.viscosity_Pa_s, Range::positive());
  p.conductivity_W_mK = t.real("conductivity_W_mK", defaults.conductivity_W_mK, Range::positive());
  p.specific_heat_J_kgK = t.real("specific_heat_J_kgK", defaults.specific_heat_J_kgK, Range::positive());
  p.sound_speed_m_s = t.real("sound_speed_m_s", defaults.sound_speed_m_s, Range::positive());
  return p;
}

fluid::WallKind read_wall_kind(const SceneTable& t, const std::string& key, const std::string& fallback) {
  return t.text(key, fallback, {"no_slip", "free_slip"}) == "no_slip" ? fluid::WallKind::no_slip
                                                                    : fluid::WallKind::free_slip;
}

// One side of the tank; `kind` ([fluid] walls) is the default of its velocity condition.
// Returns true when the side is coupled to the heater.
bool read_side(const SceneTable& t, fluid::WallSide& side, const std::string& fallback, bool may_couple,
               const std::string& kind) {
  std::vector<std::string> choices = {"none", "adiabatic", "temperature"};
  if (may_couple) choices.push_back("coupled");
  const std::string bc = t.text("bc", fallback, choices);
  side.present = bc != "none";
  if (!side.present) return false;
  side.kind = read_wall_kind(t, "kind", kind);
  side.tangential_velocity_m_s = t.real("tangential_velocity_m_s", 0.0, Range{});
  if (bc == "temperature") {
    side.thermal = fluid::WallThermal::temperature;
    side.temperature_K = t.real("temperature_K", Range::positive());
  } else if (bc == "coupled") {
    // The exchanger sets these particles' temperatures every window.
    side.thermal = fluid::WallThermal::temperature;
  } else {
    side.thermal = fluid::WallThermal::adiabatic;
  }
  return bc == "coupled";
}

// The uniform lattice's sites along one side: lo + (i + 1/2) Δr for i in [0, n) up to hi. Does
// one lie strictly inside (a, b)? (The fluid places a block's particles on these sites.)
bool site_between(double lo, double hi, double dr, double a, double b) {
  const double n = std::ceil((hi - lo) / dr - 1e-9);
  const double first = std::max(0.0, std::floor((a - lo) / dr - 0.5));
  for (double i = first; i < std::min(n, first + 3.0); i += 1.0) {
    const double x = lo + (i + 0.5) * dr;
    if (x > a && x < b && x <= hi) return true;
  }
  return false;
}

// The site nearest to (cx, cy) is the nearest in x and the nearest in y: inside the circle or none is.
bool site_in_circle(const fluid::Rect& d, double dr, double cx, double cy, double r) {
  const auto nearest = [dr](double lo, double hi, double c) {
    const double n = std::ceil((hi - lo) / dr - 1e-9);
    const double i = std::clamp(std::round((c - lo) / dr - 0.5), 0.0, std::max(0.0, n - 1.0));
    return lo + (i + 0.5) * dr;
  };
  return std::hypot(nearest(d.x_min, d.x_max, cx) - cx, nearest(d.y_min, d.y_max, cy) - cy) < r;
}

}  // namespace

fluid::FluidConfig read_fluid(const SceneTable& t, std::optional<double> heater_width_m, bool& bottom_coupled) {
  const bool heater_present = heater_width_m.has_value();
  fluid::FluidConfig f;
  const fluid::FluidConfig defaults;
  f.spacing_m = t.real("spacing_m", Range::positive());
  // Graded initial spacing (method.md §2 variable particle size): spacing_m is then the finest row.
  const SceneTable spacing = t.table("spacing");
  f.spacing_field.kind = spacing.choice("kind", defaults.spacing_field.kind);
  if (f.spacing_field.kind == fluid::SpacingLayout::graded) {
    f.spacing_field.wall = spacing.choice("wall", defaults.spacing_field.wall);
    f.spacing_field.spacing_max_m = spacing.real("spacing_max_m", Range::positive());
    if (f.spacing_field.spacing_max_m < f.spacing_m)
      spacing.fail("spacing_max_m", fmt::format("must be at least fluid.spacing_m = {}", f.spacing_m));
    f.spacing_field.growth_ratio =
        spacing.real("growth_ratio", defaults.spacing_field.growth_ratio, range(fluid::limits::growth_ratio));
  }
  f.re_number_density = t.real("re_number_density_ratio", defaults.re_number_density, range(fluid::limits::kernel_radius_ratio));
  f.re_laplacian = t.real("re_laplacian_ratio", defaults.re_laplacian, range(fluid::limits::kernel_radius_ratio));
  f.re_source_density =
      t.real("re_source_density_ratio", f.re_number_density, range(fluid::limits::kernel_radius_ratio));
  if (*f.re_source_density > f.re_number_density)
    t.fail("re_source_density_ratio",
           fmt::format("must not exceed re_number_density_ratio = {}", f.re_number_density));
  f.source_kernel = t.choice("source_kernel", defaults.source_kernel);
  f.laplacian_normalisation = t.choice("laplacian_normalisation", defaults.laplacian_normalisation);
  // Velocity condition of every wall unless its side table says otherwise ([fluid.left] kind).
  const std::string walls = t.text("walls", "no_slip", {"no_slip", "free_slip"});
  f.periodic_x = t.boolean("periodic_x", false);
  f.gravity_x_m_s2 = t.real("gravity_x_m_s2", defaults.gravity_x_m_s2, Range{});
  f.gravity_y_m_s2 = t.real("gravity_y_m_s2", defaults.gravity_y_m_s2, Range{});

  const SceneTable domain = t.table("domain");
  // Coupled: the fluid spans the heater's wetted face, x from 0 to heater.width_m, unless the
  // scene says otherwise (and then it must agree: check_heater_meets_fluid). Its heights are the
  // scene's own.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.domain = read_rect(domain, heater_width_m ? fluid::Rect{0.0, 0.0, *heater_width_m, nan} : fluid::Rect{nan, nan, nan, nan}, false);
  if (f.periodic_x) {
    const double cells = (f.domain.x_max - f.domain.x_min) / f.spacing_m;
    if (std::abs(cells - std::round(cells)) > 1e-9 * cells) {
      t.fail("periodic_x", fmt::format("the domain width must be a whole number of spacing_m (it is {:.6g})", cells));
    }
    // The solver's own bound (fluid/src/particles/setup.cpp): a particle must not see its periodic image
    // twice, so the width holds two kernel radii and half a spacing (uniform layout; a graded
    // one is checked on its coarsest row when `check` builds the solver).
    const double radius_ratio = std::max(f.re_laplacian, f.re_number_density);
    const double needed = (2.0 * radius_ratio + 0.5) * f.spacing_m;
    const double width = f.domain.x_max - f.domain.x_min;
    if (f.spacing_field.kind == fluid::SpacingLayout::uniform && std::round(cells) * f.spacing_m < needed) {
      t.fail("spacing_m", fmt::format("with periodic_x = true the domain width {:.6g} m must be at least two kernel "
                                      "radii and half a spacing, (2 x {} + 0.5) x spacing_m = {:.6g} m: use "
                                      "spacing_m <= {:.6g} m or a wider domain",
                                      width, radius_ratio, needed, width / (2.0 * radius_ratio + 0.5)));
    }
  }
  bottom_coupled =
      read_side(t.table("bottom"), f.bottom, heater_present ? "coupled" : "adiabatic", heater_present, walls);
  read_side(t.table("top"), f.top, "none", false, walls);
  read_side(t.table("left"), f.left, f.periodic_x ? "none" : "adiabatic", false, walls);
  read_side(t.table("right"), f.right, f.periodic_x ? "none" : "adiabatic", false, walls);
  if (f.periodic_x && (f.left.present || f.right.present)) {
    t.table("left").fail("bc", "a periodic fluid (periodic_x = true) has no left or right wall: use \"none\"");
  }
  if (heater_present && !bottom_coupled) {
    t.table("bottom").fail("bc", "with a heater the bottom wall must be \"coupled\" (the heater's wetted face)");
  }

  const auto blocks = t.array_of_tables("blocks");
  if (blocks.empty()) t.fail("blocks", "at least one [[fluid.blocks]] of liquid is required");
  for (const SceneTable& b : blocks) {
    fluid::FluidBlock block;
    const fluid::Rect& d = f.domain;
    block.phase = b.text("phase", "liquid", {"liquid", "vapour"}) == "vapour" ? fluid::Phase::vapour
                                                                               : fluid::Phase::liquid;
    const std::string shape = b.text("shape", "rectangle", {"rectangle", "circle", "film"});
    if (shape == "film") {
      // The seed's eq. 15 across the whole domain width (wavelength L = the width).
      block.shape = fluid::FluidBlock::Shape::film;
      b.expect({"film_height_m", "film_amplitude_m"});
      block.film_height_m = b.real("film_height_m", Range::positive());
      block.film_amplitude_m = b.real("film_amplitude_m", Range{});
      const double lowest = block.film_height_m + std::min(0.0, 1.125 * block.film_amplitude_m);
      const double highest = block.film_height_m + std::max(0.0, 1.125 * block.film_amplitude_m);
      if (lowest <= 0.5 * f.spacing_m)
        b.fail("film_amplitude_m", fmt::format("the film's surface y_c + ε[cos(2πx/L) + sin(πx/L)] comes down to {} "
                                               "m above the bottom, below the first row of particles (spacing_m / 2 "
                                               "= {} m): the film would be empty there", lowest, 0.5 * f.spacing_m));
      if (d.y_min + highest >= d.y_max)
        b.fail("film_amplitude_m", fmt::format("the film's surface reaches y = {} m, above the domain's top y_max_m "
                                               "= {} m", d.y_min + highest, d.y_max));
    } else if (shape == "circle") {
      block.shape = fluid::FluidBlock::Shape::circle;
      b.expect({"centre_x_m", "centre_y_m", "radius_m"});
      block.centre_x_m = b.real("centre_x_m", Range{});
      block.centre_y_m = b.real("centre_y_m", Range{});
      block.radius_m = b.real("radius_m", Range::positive());
      // The domain's edges may cut the disc (a bubble resting on a wall is a disc segment).
      if (block.centre_x_m < d.x_min || block.centre_x_m > d.x_max)
        b.fail("centre_x_m", "the circle's centre must lie inside [fluid.domain]");
      if (block.centre_y_m < d.y_min || block.centre_y_m > d.y_max)
        b.fail("centre_y_m", "the circle's centre must lie inside [fluid.domain]");
    } else {
      block.region = read_rect(b, d, true);  // no edge at all: the whole domain
      // Blame the edge that leaves the domain, with both numbers.
      const fluid::Rect& r = block.region;
      const auto outside = [&](const char* key, double v, double edge, const char* side) {
        b.fail(key, fmt::format("the block must lie inside [fluid.domain]: {} = {} m is {} the domain's {} m", key, v,
                                side, edge));
      };
      if (r.x_min < d.x_min) outside("x_min_m", r.x_min, d.x_min, "left of");
      if (r.x_max > d.x_max) outside("x_max_m", r.x_max, d.x_max, "right of");
      if (r.y_min < d.y_min) outside("y_min_m", r.y_min, d.y_min, "below");
      if (r.y_max > d.y_max) outside("y_max_m", r.y_max, d.y_max, "above");
    }
    if (f.spacing_field.kind == fluid::SpacingLayout::uniform) {
      const double dr = f.spacing_m;
      const char* hint = "the block holds no particle: no site of the spacing_m lattice lies inside it";
      // A film's surface lies above the first row everywhere (checked above): it holds sites.
      if (block.shape == fluid::FluidBlock::Shape::circle) {
        if (!site_in_circle(d, dr, block.centre_x_m, block.centre_y_m, block.radius_m)) b.fail("radius_m", hint);
      } else if (block.shape == fluid::FluidBlock::Shape::rectangle) {
        if (!site_between(d.x_min, d.x_max, dr, block.region.x_min, block.region.x_max)) b.fail("x_max_m", hint);
        if (!site_between(d.y_min, d.y_max, dr, block.region.y_min, block.region.y_max)) b.fail("y_max_m", hint);
      }
    }
    // A circle's temperature may follow a radial profile about its centre instead (its last row
    // beyond it); "" is none.
    const std::string profile = block.shape == fluid::FluidBlock::Shape::circle
                                    ? b.text("radial_profile_file", "", {})
                                    : std::string();
    if (profile.empty()) {
      block.temperature_K = b.real("temperature_K", fluid::FluidBlock{}.temperature_K, Range::positive());
    } else {
      if (b.optional_real("temperature_K", Range::positive()))
        b.fail("temperature_K", "a block with a radial_profile_file takes its temperature from the profile: leave "
                                "temperature_K out");
      std::filesystem::path path(profile);
      if (path.is_relative()) path = std::filesystem::absolute(b.reader().file()).parent_path() / path;
      b.set_resolved("radial_profile_file", path.lexically_normal().string());
      try {
        read_radial_profile(path, block.profile);
      } catch (const InputError& e) {
        b.fail("radial_profile_file", e.what());
      }
      block.temperature_K = block.profile.temperature_K.back();
    }
    block.velocity_x_m_s = b.real("velocity_x_m_s", 0.0, Range{});
    block.velocity_y_m_s = b.real("velocity_y_m_s", 0.0, Range{});
    f.blocks.push_back(block);
  }

  f.liquid = read_phase(t.table("liquid"), defaults.liquid);
  // The second phase's keys act only where a block of vapour exists (the solver's two-phase
  // switch) or where nucleation sites will place it; in a single-phase scene they are unused, hence rejected.
  const bool two_phase =
      std::any_of(f.blocks.begin(), f.blocks.end(), [](const auto& b) { return b.phase == fluid::Phase::vapour; }) ||
      t.table("nucleation").boolean("enabled", false);
  if (two_phase) {
    // Saturated steam at 1 atm unless given (IAPWS-95, shared/reference/sat_water_1atm.csv);
    // "iapws": k, c_p, μ and ρ at each particle's temperature from the steam table instead.
    const SceneTable vapour = t.table("vapour");
    f.vapour_properties = vapour.choice("properties", defaults.vapour_properties);
    if (f.vapour_properties == fluid::VapourProperties::iapws) {
      for (const char* key : {"density_kg_m3", "conductivity_W_mK", "specific_heat_J_kgK", "viscosity_Pa_s"})
        if (vapour.optional_real(key, Range{}))
          vapour.fail(key, "is taken from the steam table at each particle's temperature with properties = \"iapws\": "
                           "leave it out, or use properties = \"constant\"");
      f.vapour.sound_speed_m_s = vapour.real("sound_speed_m_s", defaults.vapour.sound_speed_m_s, Range::positive());
      // The table ends at 800 K: a vapour block or a held wall beyond it would stop the run at once.
      const double t_max = fluid::water::vapour_table_range().max_K;
      const auto beyond = [&](const SceneTable& table, const char* what, double temperature) {
        table.fail("temperature_K", fmt::format("{} at {} K is beyond the steam table's {} K of "
                                                "[fluid.vapour] properties = \"iapws\"", what, temperature, t_max));
      };
      for (std::size_t k = 0; k < f.blocks.size(); ++k)
        if (f.blocks[k].phase == fluid::Phase::vapour && f.blocks[k].temperature_K > t_max)
          beyond(blocks[k], "a vapour block", f.blocks[k].temperature_K);
      const std::pair<const char*, const fluid::WallSide*> sides[] = {
          {"bottom", &f.bottom}, {"top", &f.top}, {"left", &f.left}, {"right", &f.right}};
      for (const auto& [name, side] : sides)
        if (side->present && side->thermal == fluid::WallThermal::temperature && side->temperature_K > t_max &&
            !(bottom_coupled && side == &f.bottom))
          beyond(t.table(name), "the wall", side->temperature_K);
    } else {
      f.vapour = read_phase(vapour, defaults.vapour);
    }
    f.surface_tension_N_m = t.real("surface_tension_N_m", defaults.surface_tension_N_m, Range::non_negative());
    // Absent: no wall-adhesion condition (and absent from the resolved scene). Given: θ through
    // the liquid, strictly inside (0, 180) (Brackbill wall adhesion, method.md §4).
    f.contact_angle_deg = t.optional_real("contact_angle_deg", range(fluid::limits::contact_angle_deg))
                              .value_or(defaults.contact_angle_deg);
    // Evaporation and condensation at the interface (method.md §5); off unless enabled.
    const SceneTable change = t.table("phase_change");
    f.phase_change.enabled = change.boolean("enabled", defaults.phase_change.enabled);
    if (f.phase_change.enabled) {
      f.phase_change.saturation_temperature_K =
          change.real("saturation_temperature_K", defaults.phase_change.saturation_temperature_K, Range::positive());
      f.phase_change.latent_heat_J_kg = change.real("latent_heat_J_kg", defaults.phase_change.latent_heat_J_kg, Range::positive());
      // A phase that cannot exist where it starts: vapour below saturation would condense at once,
      // liquid beyond the limit of superheat flash at once (neither is what a scene means).
      const double t_sat = f.phase_change.saturation_temperature_K;
      for (std::size_t k = 0; k < f.blocks.size(); ++k) {
        const fluid::FluidBlock& b = f.blocks[k];
        const std::vector<double>& q = b.profile.temperature_K;
        const char* key = q.empty() ? "temperature_K" : "radial_profile_file";
        const double lo = q.empty() ? b.temperature_K : *std::min_element(q.begin(), q.end());
        const double hi = q.empty() ? b.temperature_K : *std::max_element(q.begin(), q.end());
        if (b.phase == fluid::Phase::vapour && lo < t_sat)
          blocks[k].fail(key, fmt::format("a vapour block at {} K is below saturation ({} K) with phase change on", lo,
                                          t_sat));
        if (b.phase == fluid::Phase::liquid && hi > fluid::water::kLimitOfSuperheat1atm_K)
          blocks[k].fail(key, fmt::format("a liquid block at {} K is beyond the limit of superheat ({} K at 1 atm, "
                                          "Lienhard 1976)", hi, fluid::water::kLimitOfSuperheat1atm_K));
      }
    }
  }
  f.viscous_stress = t.choice("viscous_stress", defaults.viscous_stress);

  const SceneTable pressure = t.table("pressure");
  f.pressure.solver = pressure.choice("solver", defaults.pressure.solver);
  f.pressure.tolerance = pressure.real("tolerance", defaults.pressure.tolerance, range(fluid::limits::pressure_tolerance));
  f.pressure.max_iterations =
      static_cast<int>(pressure.integer("max_iterations", defaults.pressure.max_iterations, range(fluid::limits::pressure_max_iterations)));
  if (f.pressure.solver == fluid::PressureSolver::amg_cg)  // the only solver that keeps anything between solves
    f.pressure.amg_setup_interval =
        static_cast<int>(pressure.integer("amg_setup_interval", defaults.pressure.amg_setup_interval, range(fluid::limits::amg_setup_interval)));
  f.pressure.source_relaxation = pressure.real("source_relaxation", defaults.pressure.source_relaxation, range(fluid::limits::source_relaxation));

  f.pressure.wall_pressure = pressure.choice("wall_pressure", defaults.pressure.wall_pressure);
  f.pressure.source_density = pressure.choice("source_density", defaults.pressure.source_density);
  f.pressure.laplacian = pressure.choice("laplacian", defaults.pressure.laplacian);
  f.pressure.first_moment = pressure.choice("first_moment", defaults.pressure.first_moment);

  const SceneTable surface = t.table("free_surface");
  f.free_surface.beta = surface.real("beta", defaults.free_surface.beta, range(fluid::limits::surface_beta));
  f.free_surface.asymmetry = surface.real("asymmetry", defaults.free_surface.asymmetry, range(fluid::limits::surface_asymmetry));
  f.free_surface.asymmetry_min = surface.real("asymmetry_min", defaults.free_surface.asymmetry_min, range(fluid::limits::surface_asymmetry_min));
  f.free_surface.beta_isolated = surface.real("beta_isolated", defaults.free_surface.beta_isolated, range(fluid::limits::surface_beta_isolated));

  const SceneTable collision = t.table("collision");
  f.collision.distance_ratio =
      collision.real("distance_ratio", defaults.collision.distance_ratio, range(fluid::limits::collision_distance_ratio));
  f.collision.restitution = collision.real("restitution", defaults.collision.restitution, range(fluid::limits::collision_restitution));

  const SceneTable step = t.table("time_step");
  f.time_step.courant = step.real("courant", defaults.time_step.courant, range(fluid::limits::courant));
  f.time_step.diffusion_factor = step.real("diffusion_factor", defaults.time_step.diffusion_factor, range(fluid::limits::diffusion_factor));
  f.time_step.max_s = step.real("max_s", defaults.time_step.max_s, range(fluid::limits::positive));

  // Computing-point motion (method.md §3 steps R and C); the [fluid.ale] keys only where they act.
  f.motion = t.choice("motion", defaults.motion);
  // The convection phase carries T between points but not mass: a point whose T it changed would
  // expand as if heated.
  if (f.motion != fluid::Motion::lagrangian && f.vapour_properties == fluid::VapourProperties::iapws)
    t.fail("motion", "only \"lagrangian\" with [fluid.vapour] properties = \"iapws\" (the convection phase carries "
                     "temperature but not mass, so a convected point would expand as if heated)");
  if (f.motion != fluid::Motion::lagrangian) {
    const SceneTable ale = t.table("ale");
    f.ale.max_courant = ale.real("max_courant", defaults.ale.max_courant, range(fluid::limits::mafl_max_courant));
    f.ale.wall_extension = ale.choice("wall_extension", defaults.ale.wall_extension);
    if (f.motion == fluid::Motion::ale) {
      f.ale.shift_coefficient = ale.real("shift_coefficient", defaults.ale.shift_coefficient, range(fluid::limits::shift_coefficient));
      f.ale.max_shift_ratio = ale.real("max_shift_ratio", defaults.ale.max_shift_ratio, range(fluid::limits::max_shift_ratio));
      if (f.ale.max_shift_ratio > f.ale.max_courant)
        ale.fail("max_shift_ratio", fmt::format("must not exceed max_courant = {} (q of a shifted point is "
                                                "|δr|/Δr)", f.ale.max_courant));
      f.ale.shift_scaling = ale.choice("shift_scaling", defaults.ale.shift_scaling);
      // Point insertion and merging (fluid/src/point_population.hpp): a square lattice of the
      // target spacing has diagonal gaps of √2 Δr_t, and the halves of a split point are Δr_t/√2
      // apart, so insertion needs a ratio above √2 and merging one below 1/√2.
      f.ale.insert_spacing_ratio = ale.real("insert_spacing_ratio", defaults.ale.insert_spacing_ratio, range(fluid::limits::insert_spacing_ratio));
      if (f.ale.insert_spacing_ratio != 0.0 && f.ale.insert_spacing_ratio <= fluid::limits::kInsertSpacingRatioMin)
        ale.fail("insert_spacing_ratio", "must be 0 (off) or above √2 = 1.414 (the diagonal gap of a square lattice)");
      f.ale.merge_spacing_ratio =
          ale.real("merge_spacing_ratio", defaults.ale.merge_spacing_ratio, range(fluid::limits::merge_spacing_ratio));
    }
  }
  return f;
}

CouplingConfig read_coupling(const SceneTable& t) {
  CouplingConfig c;
  c.scheme = t.text("scheme", "serial-explicit", {"serial-explicit", "serial-implicit"});
  if (c.scheme == "serial-implicit") {
    c.tolerance_K = t.real("tolerance_K", CouplingConfig{}.tolerance_K, Range::positive());
    c.max_iterations =
        static_cast<int>(t.integer("max_iterations", CouplingConfig{}.max_iterations, Range::between(1, 10000)));
    c.initial_relaxation = t.real("initial_relaxation", CouplingConfig{}.initial_relaxation, Range{0.0, 1.0, true, false});
  }
  return c;
}

}  // namespace boilcht

// Scene loading for [fluid.nucleation] (issue #24): nucleation sites on the bottom wall, keys
// documented in cases/README.md, defaults from boilcht::coupling::NucleationConfig (seed Table 1:
// r_init = 50 µm, contact angle 45°).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "scene.hpp"
#include "scene_reader.hpp"

namespace boilcht {

namespace {

// The rows next to the bottom wall: the finest of a layout graded from the bottom, else the
// coarsest (graded from the top) or the only one.
double bottom_spacing_m(const fluid::FluidConfig& f) {
  if (f.spacing_field.kind == fluid::SpacingLayout::graded && f.spacing_field.wall == fluid::GradedFrom::top)
    return f.spacing_field.spacing_max_m;
  return f.spacing_m;
}

}  // namespace

std::optional<coupling::NucleationConfig> read_nucleation(const SceneTable& t, const fluid::FluidConfig& f) {
  if (!t.boolean("enabled", false)) return std::nullopt;
  const coupling::NucleationConfig defaults;
  coupling::NucleationConfig n;
  if (!f.phase_change.enabled)
    t.fail("enabled", "nucleation sites need [fluid.phase_change] enabled = true (a seed bubble must grow and condense)");
  if (!f.bottom.present) t.fail("enabled", "nucleation sites lie on the bottom wall: fluid.bottom must be a wall");
  n.criterion = t.choice("criterion", defaults.criterion);
  if (n.criterion == coupling::NucleationCriterion::superheat) n.superheat_K = t.real("superheat_K", Range::non_negative());
  if (n.criterion == coupling::NucleationCriterion::time) n.time_s = t.real("time_s", Range::non_negative());

  const double x_min = f.domain.x_min, x_max = f.domain.x_max;
  t.expect({"sites_x_m", "site_spacing_m"});
  const std::optional<std::vector<double>> sites = t.optional_reals("sites_x_m", Range::between(x_min, x_max));
  const std::optional<double> spacing = t.optional_real("site_spacing_m", Range::positive());
  if (sites && spacing) t.fail("site_spacing_m", "give sites_x_m or site_spacing_m, not both");
  if (!sites && !spacing) t.fail("sites_x_m", "missing: give the sites' positions (sites_x_m) or their spacing (site_spacing_m)");
  if (sites) n.sites_x_m = *sites;
  if (spacing) {  // sites at the centres of equal intervals of the wall
    const double count = std::floor((x_max - x_min) / *spacing + 1e-9);
    if (count < 1.0)
      t.fail("site_spacing_m", fmt::format("wider than the wall ({} m): no site fits", x_max - x_min));
    for (double k = 0.0; k < count; k += 1.0) n.sites_x_m.push_back(x_min + (k + 0.5) * *spacing);
  }

  n.initial_radius_m = t.real("initial_radius_m", defaults.initial_radius_m, Range::positive());
  n.contact_angle_deg = t.real("contact_angle_deg", defaults.contact_angle_deg, Range{0.0, 180.0, true, true});
  n.wall_layer_m = t.real("wall_layer_thickness_m", defaults.wall_layer_m, Range::positive());
  // Seed Table 1 / issue #24: the seed bubble resolved by at least 10 particles across its radius.
  const double dr = bottom_spacing_m(f);
  constexpr double min_particles = 10.0;
  if (n.initial_radius_m < min_particles * dr * (1.0 - 1e-12))
    t.fail("initial_radius_m", fmt::format("{} m is {:.3g} particle spacings at the bottom wall (fluid.spacing_m "
                                           "{} m): a seed bubble needs at least {:g} across its radius",
                                           n.initial_radius_m, n.initial_radius_m / dr, dr, min_particles));
  const double height = n.initial_radius_m * (1.0 + std::cos(n.contact_angle_deg * std::numbers::pi / 180.0));
  if (height >= f.domain.y_max - f.domain.y_min)
    t.fail("initial_radius_m", fmt::format("the cap ({:.6g} m high) does not fit in the domain ({:.6g} m high)", height,
                                           f.domain.y_max - f.domain.y_min));
  if (n.wall_layer_m > f.domain.y_max - f.domain.y_min)
    t.fail("wall_layer_thickness_m", fmt::format("exceeds the domain height {:.6g} m", f.domain.y_max - f.domain.y_min));
  return n;
}

}  // namespace boilcht

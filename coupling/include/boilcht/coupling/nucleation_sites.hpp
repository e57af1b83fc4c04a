// Nucleation sites on the fluid's bottom wall (issue #24): each activates when its local wall
// superheat passes the scene's criterion and then places a seed bubble, a vapour cap of radius
// r_init at the scene's contact angle (fluid::FluidSolver::place_vapour_cap); it activates again
// once its bubble has departed or collapsed and the criterion holds again.
// The local wall state is read from the fluid's bottom-wall particles, so one code path serves a
// heater-coupled wall (the exchanger gives them the heater's face temperature) and a fluid-only
// wall at a prescribed temperature.
#pragma once

#include <array>
#include <cstdint>
#include <cstddef>
#include <string_view>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "boilcht/fluid/schemes.hpp"
#include "boilcht/fluid/water_properties.hpp"

namespace boilcht::coupling {

// When a site activates: the Hsu (1962) or Davis–Anderson (1966) onset superheat of its local
// wall (boiling_onset.hpp), a fixed wall superheat, or a fixed time.
enum class NucleationCriterion { hsu_1962, davis_anderson_1966, superheat, time };

constexpr auto choices(NucleationCriterion) {
  using C = fluid::NamedChoice<NucleationCriterion>;
  return std::array{C{"hsu", NucleationCriterion::hsu_1962}, C{"davis_anderson", NucleationCriterion::davis_anderson_1966},
                    C{"superheat", NucleationCriterion::superheat}, C{"time", NucleationCriterion::time}};
}
constexpr std::string_view name_of(NucleationCriterion value) {
  for (const auto& c : choices(NucleationCriterion{}))
    if (c.value == value) return c.name;
  return {};
}

struct NucleationConfig {
  NucleationCriterion criterion = NucleationCriterion::hsu_1962;
  double superheat_K = 0.0;   // NucleationCriterion::superheat: T_w − T_sat at activation
  double time_s = 0.0;        // NucleationCriterion::time: activation time
  std::vector<double> sites_x_m;
  double initial_radius_m = 50.0e-6;
  double contact_angle_deg = 45.0;  // through the liquid
  double wall_layer_m = 1.0e-4;     // thickness of the wall layer whose void fraction is reported
};

// What happened at one site in a window.
enum class SiteEvent { none, nucleated, departed, collapsed };

// The local wall under a site: its wall-layer particles within the cap's foot.
struct SiteWall {
  double temperature_K = 0.0;
  double heat_flux_W_m2 = 0.0;  // into the fluid over the last step
};

class NucleationSites {
 public:
  // bulk_temperature_K and liquid_conductivity_W_mK enter the Hsu and Davis–Anderson bounds.
  NucleationSites(const NucleationConfig& config, const fluid::FluidConfig& fluid_config,
                  const fluid::FluidSolver& fluid, double bulk_temperature_K, const fluid::water::Saturation& saturation);

  // The site's local wall after a step of dt.
  SiteWall wall_at(std::size_t site, const fluid::FluidSolver& fluid, double dt_s) const;
  // Whether the criterion holds at time t on that wall.
  bool criterion_met(double t_s, const SiteWall& wall) const;
  // Whether vapour covers the site's foot (a fluid particle of vapour in the first row over it).
  bool covered(std::size_t site, const fluid::ParticleSet& ps) const;

  // After each step: departures and collapses of attached bubbles, then activation where the
  // criterion holds on an uncovered site. One event per site. An attached site whose foot has
  // dried has seen its bubble depart when vapour is left within 3 r_init of it off the wall (a
  // bubble lifted or slid away), collapse when none is.
  std::vector<SiteEvent> after_step(double t_s, double dt_s, fluid::FluidSolver& fluid);

  std::size_t size() const { return config_.sites_x_m.size(); }
  bool attached(std::size_t site) const { return attached_[site] != 0; }
  // For a checkpoint: which sites hold a bubble (0/1), and back.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  NucleationConfig config_;
  fluid::water::Saturation saturation_;
  double bulk_temperature_K_;
  double liquid_conductivity_W_mK_;
  double wall_y_m_, periodic_length_m_, foot_half_width_m_;
  std::vector<std::vector<std::size_t>> wall_particles_;   // wall layer under each site's foot
  std::vector<std::vector<std::size_t>> solid_particles_;  // wall and dummy layers under it (heat)
  std::vector<double> foot_width_m_;                       // wall-layer columns × their spacing
  std::vector<std::uint8_t> attached_;
};

}  // namespace boilcht::coupling

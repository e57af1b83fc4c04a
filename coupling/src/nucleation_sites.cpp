#include "boilcht/coupling/nucleation_sites.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

#include "boilcht/coupling/boiling_onset.hpp"

namespace boilcht::coupling {

NucleationSites::NucleationSites(const NucleationConfig& config, const fluid::FluidConfig& fluid_config,
                                 const fluid::FluidSolver& fluid, double bulk_temperature_K,
                                 const fluid::water::Saturation& saturation)
    : config_(config), saturation_(saturation), bulk_temperature_K_(bulk_temperature_K),
      liquid_conductivity_W_mK_(fluid_config.liquid.conductivity_W_mK), wall_y_m_(fluid_config.domain.y_min),
      periodic_length_m_(fluid_config.periodic_x ? fluid_config.domain.x_max - fluid_config.domain.x_min : 0.0),
      foot_half_width_m_(std::max(config.initial_radius_m * std::sin(config.contact_angle_deg * std::numbers::pi / 180.0),
                                  0.5 * fluid_config.spacing_m)),
      attached_(config.sites_x_m.size(), 0) {
  const fluid::ParticleSet& ps = fluid.particles();
  for (double x_site : config_.sites_x_m) {
    std::vector<std::size_t> wall, solid;
    std::size_t nearest = ps.size();
    double nearest_dx = 0.0;
    double width = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] == fluid::Kind::fluid || ps.side[i] != fluid::Side::bottom) continue;
      const double dx = std::abs(fluid::wall_distance_x(ps.x[i], x_site, periodic_length_m_));
      if (ps.kind[i] == fluid::Kind::wall && (nearest == ps.size() || dx < nearest_dx)) nearest = i, nearest_dx = dx;
      if (dx > foot_half_width_m_) continue;
      solid.push_back(i);
      if (ps.kind[i] == fluid::Kind::wall) wall.push_back(i), width += ps.spacing[i];
    }
    if (nearest == ps.size()) throw std::invalid_argument("nucleation sites need a bottom wall");
    if (wall.empty()) {  // a foot narrower than a column: the column under the site
      wall.push_back(nearest);
      width = ps.spacing[nearest];
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid::Kind::dummy && ps.side[i] == fluid::Side::bottom &&
            std::abs(ps.x[i] - ps.x[nearest]) < 0.5 * ps.spacing[nearest])
          solid.push_back(i);
      solid.push_back(nearest);
    }
    wall_particles_.push_back(std::move(wall));
    solid_particles_.push_back(std::move(solid));
    foot_width_m_.push_back(width);
  }
}

SiteWall NucleationSites::wall_at(std::size_t site, const fluid::FluidSolver& fluid, double dt_s) const {
  const fluid::ParticleSet& ps = fluid.particles();
  const std::span<const double> heat = fluid.wall_heat_J_m();
  SiteWall w;
  for (std::size_t i : wall_particles_[site]) w.temperature_K += ps.temperature[i];
  w.temperature_K /= static_cast<double>(wall_particles_[site].size());
  double q = 0.0;
  for (std::size_t i : solid_particles_[site]) q += heat[i];
  w.heat_flux_W_m2 = dt_s > 0.0 ? q / (foot_width_m_[site] * dt_s) : 0.0;
  return w;
}

bool NucleationSites::criterion_met(double t_s, const SiteWall& wall) const {
  switch (config_.criterion) {
    case NucleationCriterion::time:
      return t_s >= config_.time_s;
    case NucleationCriterion::superheat:
      return wall.temperature_K - saturation_.temperature_K >= config_.superheat_K;
    case NucleationCriterion::hsu_1962:
    case NucleationCriterion::davis_anderson_1966: {
      const OnsetIndicators o = boiling_onset(wall.temperature_K, bulk_temperature_K_, wall.heat_flux_W_m2,
                                              liquid_conductivity_W_mK_, saturation_);
      return config_.criterion == NucleationCriterion::hsu_1962 ? o.hsu_met : o.davis_anderson_met;
    }
  }
  return false;
}

bool NucleationSites::covered(std::size_t site, const fluid::ParticleSet& ps) const {
  const double x_site = config_.sites_x_m[site];
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != fluid::Kind::fluid || ps.phase[i] != fluid::Phase::vapour) continue;
    if (ps.y[i] - wall_y_m_ >= ps.spacing[i]) continue;
    if (std::abs(fluid::wall_distance_x(ps.x[i], x_site, periodic_length_m_)) <= foot_half_width_m_) return true;
  }
  return false;
}

std::vector<SiteEvent> NucleationSites::after_step(double t_s, double dt_s, fluid::FluidSolver& fluid) {
  std::vector<SiteEvent> events(size(), SiteEvent::none);
  std::vector<fluid::Bubble> bubbles;
  bool bubbles_found = false;
  for (std::size_t s = 0; s < size(); ++s) {
    const bool wet = !covered(s, fluid.particles());
    if (attached_[s] && wet) {
      if (!bubbles_found) bubbles = fluid::find_bubbles(fluid.particles(), wall_y_m_, periodic_length_m_);
      bubbles_found = true;
      const bool left = std::any_of(bubbles.begin(), bubbles.end(), [&](const fluid::Bubble& b) {
        return !b.on_wall && std::abs(fluid::wall_distance_x(b.centroid_x_m, config_.sites_x_m[s], periodic_length_m_)) <
                                 3.0 * config_.initial_radius_m;
      });
      events[s] = left ? SiteEvent::departed : SiteEvent::collapsed;
      attached_[s] = 0;
      continue;
    }
    if (attached_[s] || !wet || !criterion_met(t_s, wall_at(s, fluid, dt_s))) continue;
    const fluid::WallCap cap{config_.sites_x_m[s], config_.initial_radius_m, config_.contact_angle_deg};
    if (fluid.place_vapour_cap(cap) > 0) {
      attached_[s] = 1;
      events[s] = SiteEvent::nucleated;
      bubbles_found = false;  // the set changed
    }
  }
  return events;
}

std::vector<double> NucleationSites::state() const { return {attached_.begin(), attached_.end()}; }

void NucleationSites::restore(const std::vector<double>& state) {
  if (state.size() != attached_.size()) throw std::invalid_argument("corrupt (nucleation sites)");
  for (std::size_t s = 0; s < state.size(); ++s) attached_[s] = state[s] != 0.0 ? 1 : 0;
}

}  // namespace boilcht::coupling

#include "nucleation_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boilcht/coupling/boiling_onset.hpp>


namespace boilcht {

namespace {
constexpr double never = std::numeric_limits<double>::quiet_NaN();  // summary.json null, CSV nan
}  // namespace

double fluid_mass_balance_rel(const fluid::FluidSolver& fluid, double initial_mass_kg_m) {
  const fluid::NucleationLedger& n = fluid.nucleation();
  return std::abs(fluid.fluid_mass_kg_m() - initial_mass_kg_m - (n.vapour_inserted_kg_m - n.liquid_removed_kg_m)) /
         initial_mass_kg_m;
}

coupling::BoilingMode boiling_mode_of(const WallRegime& w) {
  using coupling::BoilingMode;
  if (w.first_row_void_fraction >= 0.9) return BoilingMode::film;
  if (w.first_row_void_fraction >= 0.5) return BoilingMode::transition;
  if (w.vapour_on_wall) return BoilingMode::nucleate;
  return w.peclet > 1.0 ? BoilingMode::natural_convection : BoilingMode::conduction;
}

NucleationRun::NucleationRun(const coupling::NucleationConfig& config, const fluid::FluidConfig& fluid_config,
                             const fluid::FluidSolver& fluid, double bulk_temperature_K, bool heater_present)
    : config_(config), fluid_config_(fluid_config),
      sites_(config, fluid_config, fluid, bulk_temperature_K, fluid::water::kSaturation1atm),
      bulk_temperature_K_(bulk_temperature_K), heater_present_(heater_present),
      initial_mass_kg_m_(fluid.fluid_mass_kg_m()), first_nucleation_s_(never), first_departure_s_(never),
      first_collapse_s_(never), last_departure_s_(never), last_collapse_s_(never), onset_s_(never), film_s_(never),
      largest_superheat_K_(-std::numeric_limits<double>::infinity()) {}

void NucleationRun::after_step(double t_s, double dt_s, fluid::FluidSolver& fluid) {
  for (const coupling::SiteEvent e : sites_.after_step(t_s, dt_s, fluid)) {
    switch (e) {
      case coupling::SiteEvent::none:
        break;
      case coupling::SiteEvent::nucleated:
        nucleations_ += 1.0;
        if (std::isnan(first_nucleation_s_)) first_nucleation_s_ = t_s;
        break;
      case coupling::SiteEvent::departed:
        departures_ += 1.0;
        last_departure_s_ = t_s;
        if (std::isnan(first_departure_s_)) first_departure_s_ = t_s;
        break;
      case coupling::SiteEvent::collapsed:
        collapses_ += 1.0;
        last_collapse_s_ = t_s;
        if (std::isnan(first_collapse_s_)) first_collapse_s_ = t_s;
        break;
    }
  }
}

std::vector<std::string> NucleationRun::columns() const {
  // A coupled scene has wall_superheat_K (the heater face's mean) among its coupling columns.
  std::vector<std::string> c;
  if (!heater_present_) c.emplace_back("wall_superheat_K");
  for (const char* name : {"wall_superheat_max_K", "wall_void_fraction", "bubble_count", "bubbles_on_wall",
                           "bubble_radius_max_m", "bubble_radius_mean_m", "nucleation_events", "bubble_departures",
                           "bubble_collapses", "last_departure_time_s", "last_collapse_time_s", "nucleation_mass_kg_m",
                           "nucleation_energy_J_m", "fluid_mass_balance_rel"})
    c.emplace_back(name);
  return c;
}

std::vector<double> NucleationRun::row(const fluid::FluidSolver& fluid, double wall_flux_W_m2,
                                       std::optional<WallTemperatures> face) {
  const fluid::ParticleSet& ps = fluid.particles();
  const double wall_y = fluid_config_.domain.y_min;
  const double period = fluid_config_.periodic_x ? fluid_config_.domain.x_max - fluid_config_.domain.x_min : 0.0;
  // The wall layer of the bottom wall: the heater's face temperature in a coupled scene.
  double sum = 0.0, hottest = -std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != fluid::Kind::wall || ps.side[i] != fluid::Side::bottom) continue;
    sum += ps.temperature[i];
    hottest = std::max(hottest, ps.temperature[i]);
    ++count;
  }
  double mean_T = count ? sum / static_cast<double>(count) : never;
  if (face) mean_T = face->mean_K, hottest = face->max_K;
  const double t_sat = saturation_.temperature_K;
  largest_superheat_K_ = std::max(largest_superheat_K_, hottest - t_sat);

  const std::vector<fluid::Bubble> bubbles = fluid::find_bubbles(ps, wall_y, period);
  double on_wall = 0.0, radius_sum = 0.0;
  for (const fluid::Bubble& b : bubbles) {
    on_wall += b.on_wall ? 1.0 : 0.0;
    radius_sum += b.equivalent_radius_m;
  }
  const double radius_max = bubbles.empty() ? 0.0 : bubbles.front().equivalent_radius_m;
  largest_radius_m_ = std::max(largest_radius_m_, radius_max);
  const double void_fraction = fluid::wall_void_fraction(ps, wall_y, config_.wall_layer_m);
  largest_void_fraction_ = std::max(largest_void_fraction_, void_fraction);

  WallRegime w;
  w.first_row_void_fraction = fluid::wall_void_fraction(ps, wall_y, fluid_config_.spacing_m);
  w.vapour_on_wall = on_wall > 0.0;
  const coupling::OnsetIndicators o = coupling::boiling_onset(mean_T, bulk_temperature_K_, wall_flux_W_m2,
                                                              fluid_config_.liquid.conductivity_W_mK, saturation_);
  const fluid::PhaseProperties& l = fluid_config_.liquid;
  const double alpha = l.conductivity_W_mK / (l.density_kg_m3 * l.specific_heat_J_kgK);
  w.peclet = std::isfinite(o.thermal_layer_m) ? fluid::largest_fluid_speed(ps) * o.thermal_layer_m / alpha : 0.0;
  mode_ = boiling_mode_of(w);
  most_advanced_mode_ = std::max(most_advanced_mode_, mode_);
  if (std::isnan(onset_s_) && mode_ >= coupling::BoilingMode::nucleate) onset_s_ = fluid.time_s();
  if (std::isnan(film_s_) && mode_ == coupling::BoilingMode::film) film_s_ = fluid.time_s();

  const fluid::NucleationLedger& n = fluid.nucleation();
  const double nucleation_mass = n.vapour_inserted_kg_m - n.liquid_removed_kg_m;
  const double mass_balance = fluid_mass_balance_rel(fluid, initial_mass_kg_m_);
  std::vector<double> r;
  if (!heater_present_) r.push_back(mean_T - t_sat);
  r.insert(r.end(), {hottest - t_sat, void_fraction, static_cast<double>(bubbles.size()), on_wall, radius_max,
                     bubbles.empty() ? 0.0 : radius_sum / static_cast<double>(bubbles.size()), nucleations_,
                     departures_, collapses_, last_departure_s_, last_collapse_s_, nucleation_mass, n.enthalpy_J_m,
                     mass_balance});
  return r;
}

void NucleationRun::summarise(output::Summary& s) const {
  s.set("nucleation_events", nucleations_);
  s.set("bubble_departures", departures_);
  s.set("bubble_collapses", collapses_);
  s.set("first_nucleation_time_s", first_nucleation_s_);
  s.set("first_departure_time_s", first_departure_s_);
  s.set("first_collapse_time_s", first_collapse_s_);
  s.set("onset_time_s", onset_s_);
  s.set("film_boiling_time_s", film_s_);
  s.set("bubble_radius_largest_m", largest_radius_m_);
  s.set("wall_void_fraction_max", largest_void_fraction_);
  s.set("wall_superheat_max_K", largest_superheat_K_);
  s.set_text("boiling_mode", coupling::boiling_mode_name(mode_));
  s.set_text("boiling_mode_most_advanced", coupling::boiling_mode_name(most_advanced_mode_));
}

std::vector<double> NucleationRun::state() const {
  std::vector<double> v = {initial_mass_kg_m_, static_cast<double>(mode_), nucleations_, departures_, collapses_,
                           first_nucleation_s_, first_departure_s_, first_collapse_s_, last_departure_s_,
                           last_collapse_s_, onset_s_, film_s_, largest_radius_m_, largest_void_fraction_,
                           largest_superheat_K_, static_cast<double>(most_advanced_mode_)};
  const std::vector<double> sites = sites_.state();
  v.insert(v.end(), sites.begin(), sites.end());
  return v;
}

std::size_t NucleationRun::state_size() const { return 16 + sites_.size(); }

void NucleationRun::restore(const std::vector<double>& v) {
  if (v.size() != state_size()) throw std::invalid_argument("corrupt (nucleation state)");
  initial_mass_kg_m_ = v[0];
  mode_ = static_cast<coupling::BoilingMode>(static_cast<int>(v[1]));
  nucleations_ = v[2], departures_ = v[3], collapses_ = v[4];
  first_nucleation_s_ = v[5], first_departure_s_ = v[6], first_collapse_s_ = v[7];
  last_departure_s_ = v[8], last_collapse_s_ = v[9], onset_s_ = v[10], film_s_ = v[11];
  largest_radius_m_ = v[12], largest_void_fraction_ = v[13], largest_superheat_K_ = v[14];
  most_advanced_mode_ = static_cast<coupling::BoilingMode>(static_cast<int>(v[15]));
  sites_.restore({v.begin() + 16, v.end()});
}

}  // namespace boilcht

#include "boiling_curve_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "errors.hpp"
#include "face_average.hpp"
#include "first_crossing_time.hpp"

namespace boilcht {

using coupling::BoilingMode;

BoilingCurveRun::BoilingCurveRun(const coupling::BoilingCurveConfig& config, heater::HeaterSolver& heater,
                                 double melting_K)
    : curve_(config, heater.mesh().nx), heater_(heater), melting_K_(melting_K) {
  heater_.set_top_face_law(curve_);
  note_wall_peak();
}

BoilingMode BoilingCurveRun::mode_now() const {
  const std::vector<double> wall = heater_.top_face_temperature();
  BoilingMode most = BoilingMode::conduction;
  for (std::size_t i = 0; i < wall.size(); ++i)
    most = std::max(most, curve_.at(wall[i], heater_.time(), static_cast<int>(i)).mode);
  return most;
}

bool BoilingCurveRun::superheat_limit_passed() const {
  const std::vector<double> wall = heater_.top_face_temperature();
  for (std::size_t i = 0; i < wall.size(); ++i) {
    const BoilingMode m = curve_.at(wall[i], heater_.time(), static_cast<int>(i)).mode;
    if (m <= BoilingMode::natural_convection && wall[i] >= coupling::kLimitOfSuperheat1atm_K) return true;
  }
  return false;
}

void BoilingCurveRun::note_wall_peak() {
  const std::vector<double> wall = heater_.top_face_temperature();
  wall_T_max_K_ = std::max(wall_T_max_K_, *std::max_element(wall.begin(), wall.end()));
}

void BoilingCurveRun::advance_to(double t_end) {
  const heater::HeaterCheckpoint start = heater_.checkpoint();
  heater_.advance_to(t_end);

  // Regime milestones, dated inside this advance; the state at t_end is put back afterwards.
  const BoilingMode reached = mode_now();
  const struct {
    std::optional<double>* when;
    BoilingMode mode;
  } milestones[] = {{&onset_s_, BoilingMode::nucleate}, {&critical_s_, BoilingMode::transition}, {&film_s_, BoilingMode::film}};
  std::optional<heater::HeaterCheckpoint> end;
  for (const auto& m : milestones) {
    if (*m.when || reached < m.mode) continue;
    if (!end) end = heater_.checkpoint();
    *m.when = first_crossing_time(heater_, start, t_end, [&] { return mode_now() >= m.mode; });
    note_wall_peak();
  }
  if (end) heater_.restore(*end);

  if (heater_.max_temperature() >= melting_K_) {
    const double t = first_crossing_time(heater_, start, t_end, [&] { return heater_.max_temperature() >= melting_K_; });
    note_wall_peak();
    throw RunFailure(fmt::format("the heater reached its melting temperature {} K (heater.melting_temperature_K) "
                                 "at t = {:.9g} s",
                                 melting_K_, t));
  }
  if (superheat_limit_passed()) {
    const double t = first_crossing_time(heater_, start, t_end, [&] { return superheat_limit_passed(); });
    note_wall_peak();
    throw RunFailure(fmt::format("the wall reached the limit of superheat of water, {:.2f} K (Lienhard 1976), before "
                                 "boiling onset at t = {:.9g} s: homogeneous nucleation, beyond the boiling curve",
                                 coupling::kLimitOfSuperheat1atm_K, t));
  }
  curve_.remember(heater_.top_face_temperature(), t_end);
  note_wall_peak();
}

coupling::OnsetIndicators BoilingCurveRun::onset_indicators() const {
  const double wall = area_mean(heater_.top_face_temperature(), heater_.mesh().x_faces_m);
  return coupling::boiling_onset(wall, curve_.config().liquid_temperature_K, heater_.wall_heat_flux_W_m2(),
                                 curve_.bulk_liquid_conductivity_W_mK(), curve_.saturation());
}

std::vector<std::string> BoilingCurveRun::columns() {
  return {"wall_superheat_K", "wall_htc_W_m2K", "onset_superheat_K"};
}

std::vector<std::string> BoilingCurveRun::text_columns() { return {"boiling_mode"}; }

std::vector<double> BoilingCurveRun::row() const {
  const double t_sat = curve_.saturation().temperature_K;
  const double wall = area_mean(heater_.top_face_temperature(), heater_.mesh().x_faces_m);
  const double dT = wall - curve_.config().liquid_temperature_K;
  // The heat-transfer coefficient against the bulk liquid: defined in every regime (nan at ΔT = 0).
  const double htc = dT != 0.0 ? heater_.wall_heat_flux_W_m2() / dT : std::numeric_limits<double>::quiet_NaN();
  return {wall - t_sat, htc, curve_.anchors(heater_.time()).onset_K - t_sat};
}

std::vector<std::string> BoilingCurveRun::text_row() const { return {coupling::boiling_mode_name(mode_now())}; }

void BoilingCurveRun::summarise(output::Summary& summary) const {
  constexpr double never = std::numeric_limits<double>::quiet_NaN();  // written as null
  summary.set("wall_T_max_K", wall_T_max_K_);
  summary.set("onset_time_s", onset_s_.value_or(never));
  summary.set("critical_heat_flux_time_s", critical_s_.value_or(never));
  summary.set("film_boiling_time_s", film_s_.value_or(never));
  const coupling::CurveAnchors a = curve_.anchors(heater_.time());
  summary.set("critical_heat_flux_W_m2", a.critical_heat_flux_W_m2);
  summary.set("minimum_film_boiling_T_K", a.minimum_film_K);
}

}  // namespace boilcht

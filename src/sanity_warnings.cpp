#include "sanity_warnings.hpp"

#include <boilcht/fluid/water_properties.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace boilcht {

std::vector<std::string> SanityWarnings::heater(double t_s, const heater::HeaterSolver& h) {
  std::vector<std::string> out;
  layer_warned_.resize(layer_melting_K_.size(), false);
  std::vector<double> peak(layer_melting_K_.size(), -std::numeric_limits<double>::infinity());
  const std::vector<int> layer = h.cell_layer();
  const std::vector<double>& temperature = h.temperature();
  for (std::size_t c = 0; c < temperature.size(); ++c) {
    const auto l = static_cast<std::size_t>(layer[c]);
    if (l < peak.size()) peak[l] = std::max(peak[l], temperature[c]);
  }
  for (std::size_t l = 0; l < peak.size(); ++l) {
    if (layer_warned_[l] || !(peak[l] >= layer_melting_K_[l])) continue;
    layer_warned_[l] = true;
    out.push_back(fmt::format("heater.layers[{}] (\"{}\") is at {:.6g} K at t = {:.6g} s, above its "
                              "melting_temperature_K = {:.6g} K: the solid model no longer describes it",
                              l, h.config().layers[l].name, peak[l], t_s, layer_melting_K_[l]));
  }
  return out;
}

std::vector<std::string> SanityWarnings::fluid(double t_s, const fluid::ParticleSet& p, bool phase_change,
                                               bool vapour_follows_T) {
  namespace water = fluid::water;
  std::vector<std::string> out;
  const double t_sat = water::kSaturation1atm.temperature_K;
  // Liquid: from the liquid table's lowest point to saturation (where the saturated-liquid values
  // take over); vapour: from saturation to the superheated-steam table's highest point. A margin
  // of 1 mK keeps a scene set at T_sat (the static bubble, 373.124 K) quiet.
  const double liquid_min = water::liquid_table_range().min_K, vapour_max = water::steam_table_range().max_K;
  const double margin = 1e-3;
  double liquid_lo = std::numeric_limits<double>::infinity(), liquid_hi = -liquid_lo;
  double vapour_lo = liquid_lo, vapour_hi = -liquid_lo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != fluid::Kind::fluid) continue;
    const double T = p.temperature[i];
    if (p.phase[i] == fluid::Phase::liquid) {
      liquid_lo = std::min(liquid_lo, T);
      liquid_hi = std::max(liquid_hi, T);
    } else {
      vapour_lo = std::min(vapour_lo, T);
      vapour_hi = std::max(vapour_hi, T);
    }
  }
  const bool liquid_out = liquid_lo < liquid_min - margin || liquid_hi > t_sat + margin;
  const bool vapour_out = std::isfinite(vapour_lo) && (vapour_lo < t_sat - margin || vapour_hi > vapour_max + margin);
  // A phase the scene itself puts outside its table (Hysing's non-water fluids at 293 K, or the
  // scene's own property values) is the scene's choice: only leaving the table during the run is
  // reported.
  if (first_) {
    first_ = false;
    liquid_warned_ = liquid_out;
    vapour_warned_ = vapour_out;
    return out;
  }
  // Once per phase; without [fluid.phase_change] nothing turns the out-of-table particles either.
  const auto report = [&](bool& warned, bool is_out, const char* phase, double lo, double hi, const std::string& table,
                          const char* held, const char* no_change) {
    if (warned || !is_out) return;
    warned = true;
    out.push_back(fmt::format("{} particles span {:.6g}–{:.6g} K at t = {:.6g} s, outside the {}: their "
                              "properties {}{}",
                              phase, lo, hi, t_s, table, held, phase_change ? "" : no_change));
  };
  const char* constants = "stay the scene's constants";
  report(liquid_warned_, liquid_out, "liquid", liquid_lo, liquid_hi,
         fmt::format("liquid water table ({:.6g} K to saturation, {:.6g} K, at 1 atm)", liquid_min, t_sat), constants,
         " and no phase change happens");
  report(vapour_warned_, vapour_out, "vapour", vapour_lo, vapour_hi,
         fmt::format("steam table (saturation, {:.6g} K, to {:.6g} K, at 1 atm)", t_sat, vapour_max),
         vapour_follows_T ? "are saturated steam's below saturation" : constants, " and no condensation happens");
  return out;
}

}  // namespace boilcht

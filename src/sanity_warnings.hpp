// Warnings, not errors: a run that goes on but has left what its inputs describe. A heater layer
// above its melting temperature ([[heater.layers]] melting_temperature_K), a liquid particle
// outside the liquid water table (280 K to saturation; above it the liquid is superheated and its
// properties held constant) or a vapour particle outside the steam table (saturation to 800 K).
// Each is reported once, at the first output time it holds; a fluid outside its table from
// the start (the scene's choice) is not reported.
#pragma once

#include <boilcht/fluid/particles.hpp>
#include <boilcht/heater/heater.hpp>

#include <string>
#include <vector>

namespace boilcht {

class SanityWarnings {
 public:
  explicit SanityWarnings(std::vector<double> layer_melting_K) : layer_melting_K_(std::move(layer_melting_K)) {}
  // The new warnings at output time t (empty: none).
  std::vector<std::string> heater(double t_s, const heater::HeaterSolver& h);
  // phase_change: [fluid.phase_change] is enabled (the message then does not say that nothing changes phase);
  // vapour_follows_T: [fluid.vapour] properties = "iapws" (vapour below saturation takes saturated steam's).
  std::vector<std::string> fluid(double t_s, const fluid::ParticleSet& p, bool phase_change, bool vapour_follows_T = false);

 private:
  std::vector<double> layer_melting_K_;
  std::vector<bool> layer_warned_;
  bool first_ = true;
  bool liquid_warned_ = false, vapour_warned_ = false;
};

}  // namespace boilcht

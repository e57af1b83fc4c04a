// Validation of a HeaterConfig with messages that name the scene key.
#include "config_checks.hpp"

#include <cmath>
#include <cstdio>

namespace boilcht::heater {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw ConfigError(message);
}

void positive(double v, const std::string& key) {
  require(std::isfinite(v) && v > 0.0,
          key + " must be finite and > 0 (got " + format_number(v) + ")");
}

void finite(double v, const std::string& key) {
  require(std::isfinite(v), key + " must be finite (got " + format_number(v) + ")");
}

void check_face(const FaceConfig& f, const std::string& key, bool coupled_allowed) {
  switch (f.bc) {
    case FaceBc::adiabatic:
      break;
    case FaceBc::temperature:
      positive(f.temperature_K, key + ".temperature_K");
      break;
    case FaceBc::convection:
      positive(f.htc_W_m2K, key + ".htc_W_m2K");
      positive(f.ambient_K, key + ".ambient_K");
      break;
    case FaceBc::heat_flux:
      finite(f.heat_flux_W_m2, key + ".heat_flux_W_m2");
      break;
    case FaceBc::coupled:
      require(coupled_allowed, key + ".bc = \"coupled\" is only allowed on the top (wetted) face");
      break;
    case FaceBc::law:
      require(coupled_allowed, key + ": a face law is only allowed on the top (wetted) face");
      break;
  }
}

}  // namespace

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void check_heater_config(const HeaterConfig& c) {
  positive(c.width_m, "heater.width_m");
  require(c.cells_x >= 1, "heater.cells_x must be >= 1 (got " + std::to_string(c.cells_x) + ")");
  positive(c.initial_temperature_K, "heater.initial_temperature_K");
  require(!c.layers.empty(), "heater.layers must list at least one layer");
  for (std::size_t l = 0; l < c.layers.size(); ++l) {
    const Layer& layer = c.layers[l];
    const std::string key = "heater.layers[" + std::to_string(l) + "]" +
                            (layer.name.empty() ? "" : " (\"" + layer.name + "\")");
    positive(layer.thickness_m, key + ".thickness_m");
    require(layer.cells >= 1,
            key + ".cells must be >= 1 (got " + std::to_string(layer.cells) + ")");
    positive(layer.density_kg_m3, key + ".density_kg_m3");
    positive(layer.specific_heat_J_kgK, key + ".specific_heat_J_kgK");
    positive(layer.conductivity_W_mK, key + ".conductivity_W_mK");
    positive(layer.grading_ratio, key + ".grading_ratio");
    if (!std::isnan(layer.initial_temperature_K)) positive(layer.initial_temperature_K, key + ".initial_temperature_K");
  }
  check_face(c.top, "heater.top", true);
  check_face(c.bottom, "heater.bottom", false);
  positive(c.solver.rtol, "heater.solver.rtol");
  require(c.solver.rtol < 1.0,
          "heater.solver.rtol must be < 1 (got " + format_number(c.solver.rtol) + ")");
  positive(c.solver.atol_K, "heater.solver.atol_K");
  // SPGMR's line preconditioner is factored from the constant Jacobian; a face law changes it.
  require(c.top.bc != FaceBc::law || c.solver.linear_solver != LinearSolver::spgmr,
          "heater.solver.linear_solver = \"spgmr\" cannot carry a face law on the wetted face: use klu, band or dense");
  require(std::isfinite(c.solver.max_step_s) && c.solver.max_step_s >= 0.0,
          "heater.solver.max_step_s must be finite and >= 0 (got " +
              format_number(c.solver.max_step_s) + ")");
  if (c.power.shape == PowerShape::table && c.power.table_time_s.size() >= 2)
    require(c.power.table_time_s.front() <= 0.0,
            "heater.power table must start at or before t = 0 (first time_s = " +
                format_number(c.power.table_time_s.front()) + ")");
}

}  // namespace boilcht::heater

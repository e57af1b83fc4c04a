// Scene loading for [boiling_curve] (physics.fluid = "boiling_curve"): the wall model's choices
// (cases/README.md), chosen here once as the enums named after their papers.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "scene.hpp"
#include "scene_reader.hpp"

namespace boilcht {

coupling::BoilingCurveConfig read_boiling_curve(const SceneTable& t, const heater::HeaterConfig& heater) {
  coupling::BoilingCurveConfig c;
  const double t_sat = fluid::water::kSaturation1atm.temperature_K;
  c.liquid_temperature_K = t.real("liquid_temperature_K", Range{273.15, t_sat, true, false});
  c.heater_width_m = heater.width_m;
  c.heating_period_s = heater.power.shape == heater::PowerShape::exponential
                           ? heater.power.period_s
                           : std::numeric_limits<double>::infinity();
  c.onset = t.text("onset", "bergles_rohsenow", {"bergles_rohsenow", "davis_anderson"}) == "bergles_rohsenow"
                ? coupling::OnsetCriterion::bergles_rohsenow_1964
                : coupling::OnsetCriterion::davis_anderson_1966;
  c.critical_heat_flux = t.text("critical_heat_flux", "zuber", {"zuber", "lienhard_dhir"}) == "zuber"
                             ? coupling::CriticalHeatFluxModel::zuber_1959
                             : coupling::CriticalHeatFluxModel::lienhard_dhir_1973;
  c.subcooling = t.text("subcooling_factor", "ivey_morris", {"ivey_morris", "none"}) == "ivey_morris"
                     ? coupling::SubcoolingFactor::ivey_morris_1962
                     : coupling::SubcoolingFactor::none;
  c.rohsenow_surface_constant = t.real("rohsenow_surface_constant", 0.013, Range{0.0, 1.0, true, false});
  c.rohsenow_prandtl_exponent = t.real("rohsenow_prandtl_exponent", 1.0, Range{0.0, 3.0, true, false});
  return c;
}

}  // namespace boilcht

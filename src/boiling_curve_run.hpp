// The heater under the boiling-curve wall model (physics.fluid = "boiling_curve"): owns the curve
// the heater integrates as its wetted-face law, advances the heater output by output, dates the
// onset of nucleate boiling, CHF and film boiling inside the advance where they happen, stops the
// run at the limits the curve cannot cross, and gives its timeseries columns and summary entries.
#pragma once

#include <boilcht/coupling/boiling_curve.hpp>
#include <boilcht/coupling/boiling_onset.hpp>
#include <boilcht/heater/heater.hpp>

#include <optional>
#include <string>
#include <vector>

#include "output/summary.hpp"

namespace boilcht {

class BoilingCurveRun {
 public:
  // heater: top.bc = law; it keeps a reference to this object's curve (do not move this object).
  BoilingCurveRun(const coupling::BoilingCurveConfig& config, heater::HeaterSolver& heater, double melting_K);
  BoilingCurveRun(const BoilingCurveRun&) = delete;
  BoilingCurveRun& operator=(const BoilingCurveRun&) = delete;

  // Throws RunFailure (naming the time) when a heater cell reaches the melting temperature, or
  // the wall the limit of superheat before boiling onset (homogeneous nucleation: beyond the curve).
  void advance_to(double t_end_s);

  static std::vector<std::string> columns();        // numeric, after the heater's
  static std::vector<std::string> text_columns();   // boiling_mode
  std::vector<double> row() const;                  // at the heater's time
  std::vector<std::string> text_row() const;
  void summarise(output::Summary& summary) const;
  // The coupled scenes' onset indicators (verification.md §6) for this wall, at the heater's time.
  coupling::OnsetIndicators onset_indicators() const;

 private:
  coupling::BoilingMode mode_now() const;  // the most advanced regime over the wetted face
  bool superheat_limit_passed() const;
  void note_wall_peak();

  coupling::BoilingCurve curve_;
  heater::HeaterSolver& heater_;
  double melting_K_;
  std::optional<double> onset_s_, critical_s_, film_s_;
  double wall_T_max_K_ = 0.0;
};

}  // namespace boilcht

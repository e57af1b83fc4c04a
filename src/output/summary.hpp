// summary.json: the run's key results for scripts and sweeps (interface.md): peak temperatures,
// the first time the wall reaches saturation and each onset criterion is met (null when never),
// energy totals.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace boilcht::output {

class Summary {
 public:
  void note_heater(double heater_T_max_K);
  // Called every coupling window with the wall's state at its end.
  void note_wall(double t_s, double wall_T_mean_K, double heater_T_max_K, double saturation_K, bool hsu_met,
                 bool davis_anderson_met);
  void set(const std::string& key, double value) { values_[key] = value; }
  // A list of numbers (json: an array), written after the values.
  void set_list(const std::string& key, std::vector<double> values) { lists_[key] = std::move(values); }
  // A text entry (a regime's name), written as a JSON string after the numbers.
  void set_text(const std::string& key, const std::string& value) { texts_[key] = value; }
  std::string json() const;
  // A fluid without a heater: only the values set (no heater or wall entries).
  std::string json_fluid() const;
  // The values set, "key value, key value".
  std::string values_text() const;
  // The headline results for the end-of-run line: peak temperatures and the times reached.
  std::string headline() const;
  // For a checkpoint: the running maxima and first times (NaN: not yet), and back.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  std::map<std::string, double> values_;
  std::map<std::string, std::vector<double>> lists_;
  std::map<std::string, std::string> texts_;
  double heater_T_max_K_ = 0.0;
  double wall_T_max_K_ = 0.0;
  std::optional<double> saturation_time_s_, hsu_time_s_, davis_anderson_time_s_;
};

}  // namespace boilcht::output

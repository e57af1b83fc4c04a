#include "summary.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace boilcht::output {

namespace {
std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.12g}", v) : "null"; }
std::string maybe(const std::optional<double>& v) { return v ? number(*v) : "null"; }
}  // namespace

void Summary::note_heater(double heater_T_max_K) { heater_T_max_K_ = std::max(heater_T_max_K_, heater_T_max_K); }

void Summary::note_wall(double t_s, double wall_T_mean_K, double heater_T_max_K, double saturation_K, bool hsu_met,
                        bool davis_anderson_met) {
  note_heater(heater_T_max_K);
  wall_T_max_K_ = std::max(wall_T_max_K_, wall_T_mean_K);
  if (!saturation_time_s_ && wall_T_mean_K >= saturation_K) saturation_time_s_ = t_s;
  if (!hsu_time_s_ && hsu_met) hsu_time_s_ = t_s;
  if (!davis_anderson_time_s_ && davis_anderson_met) davis_anderson_time_s_ = t_s;
}

std::vector<double> Summary::state() const {
  const double none = std::numeric_limits<double>::quiet_NaN();
  return {heater_T_max_K_, wall_T_max_K_, saturation_time_s_.value_or(none), hsu_time_s_.value_or(none),
          davis_anderson_time_s_.value_or(none)};
}

void Summary::restore(const std::vector<double>& s) {
  if (s.size() != 5) throw std::invalid_argument("summary state of the wrong size");
  const auto maybe_time = [](double v) { return std::isnan(v) ? std::optional<double>() : std::optional<double>(v); };
  heater_T_max_K_ = s[0];
  wall_T_max_K_ = s[1];
  saturation_time_s_ = maybe_time(s[2]);
  hsu_time_s_ = maybe_time(s[3]);
  davis_anderson_time_s_ = maybe_time(s[4]);
}

std::string Summary::json() const {
  std::string s = "{\n";
  s += fmt::format("  \"heater_T_max_K\": {},\n", number(heater_T_max_K_));
  s += fmt::format("  \"wall_T_mean_max_K\": {},\n", number(wall_T_max_K_));
  s += fmt::format("  \"wall_saturation_time_s\": {},\n", maybe(saturation_time_s_));
  s += fmt::format("  \"onset_hsu_time_s\": {},\n", maybe(hsu_time_s_));
  s += fmt::format("  \"onset_davis_anderson_time_s\": {}", maybe(davis_anderson_time_s_));
  for (const auto& [k, v] : values_) s += fmt::format(",\n  \"{}\": {}", k, number(v));
  for (const auto& [k, v] : texts_) s += fmt::format(",\n  \"{}\": \"{}\"", k, v);
  s += "\n}\n";
  return s;
}

std::string Summary::json_fluid() const {
  std::string s = "{";
  for (const auto& [k, v] : values_) s += fmt::format("{}\n  \"{}\": {}", s.size() > 1 ? "," : "", k, number(v));
  for (const auto& [k, list] : lists_) {
    std::vector<std::string> items;
    for (const double v : list) items.push_back(number(v));
    s += fmt::format("{}\n  \"{}\": [{}]", s.size() > 1 ? "," : "", k, fmt::join(items, ", "));
  }
  for (const auto& [k, v] : texts_) s += fmt::format("{}\n  \"{}\": \"{}\"", s.size() > 1 ? "," : "", k, v);
  s += "\n}\n";
  return s;
}

std::string Summary::values_text() const {
  std::string s;
  for (const auto& [k, v] : values_) s += fmt::format("{}{} {:.6g}", s.empty() ? "" : ", ", k, v);
  return s;
}

std::string Summary::headline() const {
  std::string s = fmt::format("heater_T_max_K {:.6g}", heater_T_max_K_);
  if (wall_T_max_K_ > 0.0) s += fmt::format(", wall_T_mean_max_K {:.6g}", wall_T_max_K_);
  const auto time = [&](const char* name, const std::optional<double>& t) {
    if (t) s += fmt::format(", {} {:.6g}", name, *t);
  };
  time("wall_saturation_time_s", saturation_time_s_);
  time("onset_hsu_time_s", hsu_time_s_);
  time("onset_davis_anderson_time_s", davis_anderson_time_s_);
  return s;
}

}  // namespace boilcht::output

// PowerRamp: the volumetric power q'''(t) of the heated layers and its exact time integral.
// The integral is closed-form for every shape, so tests can compare the ODE's generated-energy
// component (integrated by CVODE) against it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "boilcht/heater/heater.hpp"

namespace boilcht::heater {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw ConfigError(message);
}

}  // namespace

PowerRamp::PowerRamp(const PowerConfig& config) : config_(config) {
  const double q0 = config.power_density_W_m3;
  require(std::isfinite(q0) && q0 >= 0.0,
          "heater.power.power_density_W_m3 must be finite and >= 0 (got " + num(q0) + ")");
  switch (config.shape) {
    case PowerShape::constant:
      break;
    case PowerShape::linear:
      require(std::isfinite(config.ramp_rate_W_m3_s),
              "heater.power.ramp_rate_W_m3_s must be finite (got " + num(config.ramp_rate_W_m3_s) + ")");
      break;
    case PowerShape::exponential:
      require(std::isfinite(config.period_s) && config.period_s > 0.0,
              "heater.power.period_s must be finite and > 0 (got " + num(config.period_s) + ")");
      break;
    case PowerShape::table: {
      const auto& t = config.table_time_s;
      const auto& q = config.table_power_density_W_m3;
      require(t.size() == q.size(), "heater.power table: " + std::to_string(t.size()) +
                                        " times but " + std::to_string(q.size()) + " power densities");
      require(t.size() >= 2, "heater.power table needs at least 2 rows (got " +
                                 std::to_string(t.size()) + ")");
      for (std::size_t k = 0; k < t.size(); ++k) {
        require(std::isfinite(t[k]), "heater.power table: time_s in row " + std::to_string(k + 1) +
                                         " is not finite");
        require(std::isfinite(q[k]) && q[k] >= 0.0,
                "heater.power table: power_density_W_m3 in row " + std::to_string(k + 1) +
                    " must be finite and >= 0 (got " + num(q[k]) + ")");
        if (k > 0)
          require(t[k] > t[k - 1], "heater.power table: time_s must be strictly increasing (row " +
                                       std::to_string(k + 1) + ": " + num(t[k]) + " after " +
                                       num(t[k - 1]) + ")");
      }
      break;
    }
  }
  const double q_max = config.max_power_density_W_m3;
  require(std::isfinite(q_max) && q_max >= 0.0,
          "heater.power.max_power_density_W_m3 must be finite and >= 0 (got " + num(q_max) + ")");
  if (q_max > 0.0) {
    require(config.shape == PowerShape::linear || config.shape == PowerShape::exponential,
            "heater.power.max_power_density_W_m3 applies to a linear or exponential ramp");
    require(q_max > q0, "heater.power.max_power_density_W_m3 = " + num(q_max) +
                            " must exceed power_density_W_m3 = " + num(q0) + " (the level the ramp starts from)");
    if (config.shape == PowerShape::linear) {
      require(config.ramp_rate_W_m3_s > 0.0, "heater.power.max_power_density_W_m3 needs a rising ramp, "
                                             "ramp_rate_W_m3_s > 0 (got " + num(config.ramp_rate_W_m3_s) + ")");
      hold_time_s_ = (q_max - q0) / config.ramp_rate_W_m3_s;
    } else {
      require(q0 > 0.0, "heater.power.max_power_density_W_m3 needs an exponential that rises, power_density_W_m3 > 0");
      hold_time_s_ = config.period_s * std::log(q_max / q0);
    }
  }
}

double PowerRamp::ramp_density(double t_s) const {
  const PowerConfig& c = config_;
  return c.shape == PowerShape::linear ? c.power_density_W_m3 + c.ramp_rate_W_m3_s * t_s
                                       : c.power_density_W_m3 * std::exp(t_s / c.period_s);
}

double PowerRamp::ramp_integral(double t0_s, double t1_s) const {
  const PowerConfig& c = config_;
  if (c.shape == PowerShape::linear)
    return c.power_density_W_m3 * (t1_s - t0_s) + 0.5 * c.ramp_rate_W_m3_s * (t1_s * t1_s - t0_s * t0_s);
  // q0 tau (e^{t1/tau} - e^{t0/tau}); expm1 keeps the digits for short intervals.
  return c.power_density_W_m3 * c.period_s * std::exp(t0_s / c.period_s) * std::expm1((t1_s - t0_s) / c.period_s);
}

double PowerRamp::power_density(double t_s) const {
  const PowerConfig& c = config_;
  switch (c.shape) {
    case PowerShape::constant:
      return c.power_density_W_m3;
    case PowerShape::linear:
    case PowerShape::exponential:
      return held() && t_s >= hold_time_s_ ? c.max_power_density_W_m3 : ramp_density(t_s);
    case PowerShape::table: {
      const auto& t = c.table_time_s;
      const auto& q = c.table_power_density_W_m3;
      if (!(t_s >= t.front() && t_s <= t.back()))
        throw ConfigError("heater.power table: time " + num(t_s) + " s is outside the table [" +
                          num(t.front()) + ", " + num(t.back()) + "] s");
      // Row k with t[k] <= t_s < t[k+1] (the last row is closed on the right).
      auto it = std::upper_bound(t.begin(), t.end(), t_s);
      std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - t.begin() - 1, 0));
      if (k + 1 >= t.size()) k = t.size() - 2;
      const double w = (t_s - t[k]) / (t[k + 1] - t[k]);
      return q[k] + w * (q[k + 1] - q[k]);
    }
  }
  return 0.0;
}

double PowerRamp::integral(double t0_s, double t1_s) const {
  const PowerConfig& c = config_;
  switch (c.shape) {
    case PowerShape::constant:
      return c.power_density_W_m3 * (t1_s - t0_s);
    case PowerShape::linear:
    case PowerShape::exponential: {
      if (!held()) return ramp_integral(t0_s, t1_s);
      if (t1_s < t0_s) return -integral(t1_s, t0_s);
      const double th = hold_time_s_;  // the ramp before th, the held level after it
      const double ramp = t0_s < th ? ramp_integral(t0_s, std::min(t1_s, th)) : 0.0;
      return ramp + c.max_power_density_W_m3 * std::max(0.0, t1_s - std::max(t0_s, th));
    }
    case PowerShape::table: {
      if (t1_s < t0_s) return -integral(t1_s, t0_s);
      // Trapezoids are exact for a piecewise-linear q; split at the rows inside (t0, t1).
      double sum = 0.0;
      double ta = t0_s;
      double qa = power_density(t0_s);  // throws outside the table
      for (double tc : c.table_time_s) {
        if (tc <= t0_s || tc >= t1_s) continue;
        const double qc = power_density(tc);
        sum += 0.5 * (qa + qc) * (tc - ta);
        ta = tc;
        qa = qc;
      }
      sum += 0.5 * (qa + power_density(t1_s)) * (t1_s - ta);
      return sum;
    }
  }
  return 0.0;
}

std::vector<double> PowerRamp::corners(double t0_s, double t1_s) const {
  std::vector<double> out;
  if (held() && hold_time_s_ > t0_s && hold_time_s_ <= t1_s) out.push_back(hold_time_s_);  // dq/dt jumps there
  if (config_.shape != PowerShape::table) return out;
  const auto& t = config_.table_time_s;
  // Interior rows only: the first and last rows bound the table, dq/dt does not jump inside it.
  for (std::size_t k = 1; k + 1 < t.size(); ++k)
    if (t[k] > t0_s && t[k] <= t1_s) out.push_back(t[k]);
  return out;
}

}  // namespace boilcht::heater

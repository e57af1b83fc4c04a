// The boiling curve of boiling_curve.hpp: each regime written once as a template over the scalar
// (double, or Dual for the exact dq/dT_w), the time-dependent corner points found by bisection
// and cached per time (CVODE evaluates many states at one time).
#include "boilcht/coupling/boiling_curve.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "berenson.hpp"
#include "dual_number.hpp"
#include "wall_water_properties.hpp"

namespace boilcht::coupling {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
// Superheat beyond which no onset is sought (the curve is then single phase throughout).
constexpr double kLargestSuperheat_K = 2000.0;
// Corner points are located to this (K): far below any temperature the heater resolves.
constexpr double kCornerTolerance_K = 1e-9;
// Transient conduction is evaluated no earlier than this (its coefficient is infinite at t = 0,
// where the wall is still at the liquid's temperature and carries no flux).
constexpr double kEarliestConduction_s = 1e-9;
constexpr double kPascalPerBar = 1e5;
// The g of the reference correlation values (shared/reference/boiling_constants_water_1atm.csv).
constexpr double kGravity_m_s2 = 9.81;

// A property and its slope d/dT as the scalar type: a Dual carries the slope times dT/dT_w.
inline double with_slope(double value, double, double) { return value; }
inline Dual with_slope(double value, double slope, const Dual& T) { return {value, slope * T.d}; }

using std::pow;
using std::sqrt;

// The first superheat in (lo, largest] at which f turns positive, f(lo) <= 0; inf when none.
template <class F>
double first_crossing(F f, double lo) {
  double hi = std::max(1.0, 2.0 * lo);
  while (f(hi) <= 0.0) {
    lo = hi;
    hi *= 2.0;
    if (hi > kLargestSuperheat_K) return inf;
  }
  while (hi - lo > kCornerTolerance_K * std::max(1.0, hi)) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

const char* boiling_mode_name(BoilingMode mode) {
  switch (mode) {
    case BoilingMode::conduction: return "conduction";
    case BoilingMode::natural_convection: return "natural_convection";
    case BoilingMode::nucleate: return "nucleate";
    case BoilingMode::transition: return "transition";
    case BoilingMode::film: return "film";
  }
  return "?";
}

BoilingCurve::BoilingCurve(const BoilingCurveConfig& config, int faces) : config_(config) {
  const double t_sat = sat_.temperature_K;
  if (!(config.liquid_temperature_K > 273.15 && config.liquid_temperature_K <= t_sat))
    throw std::invalid_argument("liquid_temperature_K must lie in (273.15, T_sat = " + std::to_string(t_sat) + "] K");
  if (!(config.heater_width_m > 0.0)) throw std::invalid_argument("the heater width must be > 0");
  if (!(config.heating_period_s > 0.0)) throw std::invalid_argument("the heating period must be > 0");
  if (!(config.rohsenow_surface_constant > 0.0) || !(config.rohsenow_prandtl_exponent > 0.0))
    throw std::invalid_argument("Rohsenow's surface constant and Prandtl exponent must be > 0");
  if (faces < 1) throw std::invalid_argument("a boiling curve needs at least one face");
  in_film_.assign(static_cast<std::size_t>(faces), 0);

  const double rho_l = sat_.liquid.density_kg_m3, rho_v = sat_.vapour.density_kg_m3;
  const double h_fg = sat_.latent_heat_J_kg, sigma = sat_.surface_tension_N_m, g = kGravity_m_s2;
  // Zuber (1959) / Lienhard & Dhir (1973) hydrodynamic CHF of a large horizontal plate.
  const double c_chf = config.critical_heat_flux == CriticalHeatFluxModel::zuber_1959 ? std::numbers::pi / 24.0 : 0.149;
  critical_heat_flux_ = c_chf * rho_v * h_fg * pow(sigma * g * (rho_l - rho_v) / (rho_v * rho_v), 0.25);
  // Ivey & Morris (1962) subcooling factor.
  if (config.subcooling == SubcoolingFactor::ivey_morris_1962)
    critical_heat_flux_ *= 1.0 + 0.1 * pow(rho_l / rho_v, 0.75) * sat_.liquid.specific_heat_J_kgK *
                                     (t_sat - config.liquid_temperature_K) / h_fg;
  // Zuber (1959) as constant-fitted by Berenson (1961): the minimum film-boiling flux.
  minimum_flux_ = 0.09 * rho_v * h_fg * pow(sigma * g * (rho_l - rho_v) / ((rho_l + rho_v) * (rho_l + rho_v)), 0.25);
  minimum_film_K_ =
      t_sat + first_crossing([&](double dT) { return film_boiling(t_sat + dT) - minimum_flux_; }, 0.0);
}

double BoilingCurve::bulk_liquid_conductivity_W_mK() const {
  return liquid_water(config_.liquid_temperature_K, nullptr).conductivity_W_mK;
}

double BoilingCurve::conduction_htc(double t_s) const {
  const fluid::PhaseProperties p = liquid_water(config_.liquid_temperature_K, nullptr);
  const double alpha = p.conductivity_W_mK / (p.density_kg_m3 * p.specific_heat_J_kgK);
  const double t = std::max(t_s, kEarliestConduction_s);
  const double tau = config_.heating_period_s;
  if (std::isinf(tau)) return 0.5 * std::sqrt(std::numbers::pi) * p.conductivity_W_mK / std::sqrt(alpha * t);
  return p.conductivity_W_mK / (std::sqrt(alpha * tau) * std::erf(std::sqrt(t / tau)));
}

template <class S>
S BoilingCurve::single_phase(const S& T_w, double conduction_htc, bool& conduction) const {
  const S dT = T_w - config_.liquid_temperature_K;
  const S q_conduction = conduction_htc * dT;
  conduction = true;
  if (value_of(dT) <= 0.0) return q_conduction;
  fluid::PhaseProperties slope;
  double beta_slope = 0.0;
  const S T_film = 0.5 * (T_w + config_.liquid_temperature_K);
  const fluid::PhaseProperties p = liquid_water(value_of(T_film), &slope);
  const double beta_value = liquid_expansion_1_K(value_of(T_film), &beta_slope);
  const S k = with_slope(p.conductivity_W_mK, slope.conductivity_W_mK, T_film);
  const S rho = with_slope(p.density_kg_m3, slope.density_kg_m3, T_film);
  const S cp = with_slope(p.specific_heat_J_kgK, slope.specific_heat_J_kgK, T_film);
  const S mu = with_slope(p.viscosity_Pa_s, slope.viscosity_Pa_s, T_film);
  const S beta = with_slope(beta_value, beta_slope, T_film);
  const double L = 0.5 * config_.heater_width_m;
  // Ra / ΔT = g β L³ / (ν α) = g β L³ ρ² c_p / (μ k); q = Nu k ΔT / L.
  const S ra_per_K = kGravity_m_s2 * beta * (L * L * L) * rho * rho * cp / (mu * k);
  const S laminar = 0.54 * k / L * pow(ra_per_K, 0.25) * pow(dT, 1.25);
  const S turbulent = 0.15 * k / L * pow(ra_per_K, 1.0 / 3.0) * pow(dT, 4.0 / 3.0);
  const S q_natural = value_of(laminar) >= value_of(turbulent) ? laminar : turbulent;
  conduction = value_of(q_conduction) >= value_of(q_natural);
  return conduction ? q_conduction : q_natural;
}

template <class S>
S BoilingCurve::nucleate_boiling(const S& T_w) const {
  const S dT = T_w - sat_.temperature_K;
  if (value_of(dT) <= 0.0) return dT * 0.0;
  const double rho_l = sat_.liquid.density_kg_m3, rho_v = sat_.vapour.density_kg_m3;
  const double h_fg = sat_.latent_heat_J_kg;
  const double scale = sat_.liquid.viscosity_Pa_s * h_fg *
                       std::sqrt(kGravity_m_s2 * (rho_l - rho_v) / sat_.surface_tension_N_m);
  const double prandtl = sat_.liquid.viscosity_Pa_s * sat_.liquid.specific_heat_J_kgK / sat_.liquid.conductivity_W_mK;
  const double per_K = sat_.liquid.specific_heat_J_kgK /
                       (config_.rohsenow_surface_constant * h_fg * std::pow(prandtl, config_.rohsenow_prandtl_exponent));
  const S x = per_K * dT;
  return scale * x * x * x;
}

template <class S>
S BoilingCurve::film_boiling(const S& T_w) const {
  const double t_sat = sat_.temperature_K;
  const S dT = T_w - t_sat;
  fluid::PhaseProperties slope;
  const S T_film = 0.5 * (T_w + t_sat);
  const fluid::PhaseProperties v = steam(value_of(T_film), &slope);
  const S k_v = with_slope(v.conductivity_W_mK, slope.conductivity_W_mK, T_film);
  const S rho_v = with_slope(v.density_kg_m3, slope.density_kg_m3, T_film);
  const S cp_v = with_slope(v.specific_heat_J_kgK, slope.specific_heat_J_kgK, T_film);
  const S mu_v = with_slope(v.viscosity_Pa_s, slope.viscosity_Pa_s, T_film);
  return berenson_htc(k_v, rho_v, cp_v, mu_v, dT, sat_, kGravity_m_s2) * dT;
}

double BoilingCurve::onset_flux(double dT) const {
  if (config_.onset == OnsetCriterion::davis_anderson_1966) {
    return sat_.liquid.conductivity_W_mK * sat_.vapour.density_kg_m3 * sat_.latent_heat_J_kg * dT * dT /
           (8.0 * sat_.surface_tension_N_m * sat_.temperature_K);
  }
  const double p_bar = sat_.pressure_Pa / kPascalPerBar;
  return 1082.0 * std::pow(p_bar, 1.156) * std::pow(1.8 * dT, 2.16 / std::pow(p_bar, 0.0234));
}

CurveAnchors BoilingCurve::anchors(double t_s) const {
  if (t_s == cached_t_) return cached_;
  const double t_sat = sat_.temperature_K;
  CurveAnchors a;
  a.conduction_htc_W_m2K = conduction_htc(t_s);
  a.critical_heat_flux_W_m2 = critical_heat_flux_;
  a.minimum_flux_W_m2 = minimum_flux_;
  a.minimum_film_K = minimum_film_K_;
  bool conduction = false;
  const auto q_sp = [&](double T) { return single_phase(T, a.conduction_htc_W_m2K, conduction); };
  a.onset_K = t_sat + first_crossing([&](double dT) { return onset_flux(dT) - q_sp(t_sat + dT); }, 0.0);
  if (std::isinf(a.onset_K)) {
    a.onset_boiling_flux_W_m2 = a.peak_flux_W_m2 = inf;
    a.peak_K = a.film_K = inf;
  } else {
    a.onset_boiling_flux_W_m2 = nucleate_boiling(a.onset_K);
    const double q_onset = q_sp(a.onset_K);
    if (q_onset >= critical_heat_flux_) {
      a.peak_K = a.onset_K;
      a.peak_flux_W_m2 = q_onset;
    } else {
      const auto q_nb = [&](double T) {
        const double b = nucleate_boiling(T) - a.onset_boiling_flux_W_m2;
        return std::hypot(q_sp(T), b);
      };
      a.peak_K = a.onset_K + first_crossing([&](double x) { return q_nb(a.onset_K + x) - critical_heat_flux_; }, 0.0);
      a.peak_flux_W_m2 = critical_heat_flux_;
    }
    a.film_K = std::max(a.peak_K, minimum_film_K_);
  }
  cached_t_ = t_s;
  cached_ = a;
  return a;
}

template <class S>
S BoilingCurve::flux(const S& T_w, const CurveAnchors& a, bool film_memory, BoilingMode& mode) const {
  const double T = value_of(T_w);
  if (T >= a.film_K || (film_memory && T >= a.minimum_film_K)) {
    mode = BoilingMode::film;
    return film_boiling(T_w);
  }
  if (T >= a.peak_K) {
    // log q linear in log ΔT between (ΔT_peak, q_peak) and (ΔT_MFB, q_min).
    mode = BoilingMode::transition;
    const double t_sat = sat_.temperature_K;
    const double m = std::log(a.minimum_flux_W_m2 / a.peak_flux_W_m2) /
                     std::log((a.minimum_film_K - t_sat) / (a.peak_K - t_sat));
    return a.peak_flux_W_m2 * pow((T_w - t_sat) / (a.peak_K - t_sat), m);
  }
  bool conduction = false;
  const S q_sp = single_phase(T_w, a.conduction_htc_W_m2K, conduction);
  if (T < a.onset_K) {
    mode = conduction ? BoilingMode::conduction : BoilingMode::natural_convection;
    return q_sp;
  }
  mode = BoilingMode::nucleate;
  const S b = nucleate_boiling(T_w) - a.onset_boiling_flux_W_m2;
  return sqrt(q_sp * q_sp + b * b);
}

bool BoilingCurve::evaluate(double t_s, const double* T, int faces, double* q, double* dq) const {
  if (faces != static_cast<int>(in_film_.size())) return false;
  const CurveAnchors a = anchors(t_s);
  for (int i = 0; i < faces; ++i) {
    if (!std::isfinite(T[i]) || T[i] <= 0.0) return false;
    BoilingMode mode;
    const Dual r = flux(Dual{T[i], 1.0}, a, in_film_[static_cast<std::size_t>(i)] != 0, mode);
    q[i] = r.v;
    dq[i] = r.d;
  }
  return true;
}

BoilingPoint BoilingCurve::at(double T_w, double t_s, int face) const {
  const CurveAnchors a = anchors(t_s);
  BoilingPoint p;
  const bool memory = face >= 0 && in_film_.at(static_cast<std::size_t>(face)) != 0;
  const Dual r = flux(Dual{T_w, 1.0}, a, memory, p.mode);
  p.flux_W_m2 = r.v;
  p.dflux_dT_W_m2K = r.d;
  return p;
}

void BoilingCurve::remember(const std::vector<double>& face_T, double t_s) {
  const CurveAnchors a = anchors(t_s);
  for (std::size_t i = 0; i < in_film_.size() && i < face_T.size(); ++i) {
    if (face_T[i] >= a.film_K) in_film_[i] = 1;
    if (face_T[i] < a.minimum_film_K) in_film_[i] = 0;
  }
}

}  // namespace boilcht::coupling

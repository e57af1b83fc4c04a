// The boiling curve as the heater's wetted-face law, integrated implicitly by CVODE:
//  - a steady heater: the equilibrium wall superheat at 0.1, 0.5 and 1 MW/m² against Rohsenow's
//    closed form ΔT = (C_sf h_fg Pr/c_p)(q/(μ h_fg √(gΔρ/σ)))^(1/3) (saturated water, 1 atm);
//  - hysteresis under power control: a wall driven past CHF into film and brought back to a power
//    between q_min and q_CHF stays in film boiling, where a wall started cold at that power boils
//    nucleately; lowered slowly, it leaves film at the minimum film-boiling point;
//  - the energy ledger generated − stored − out stays at round-off throughout.
#include <gtest/gtest.h>

#include <boilcht/coupling/boiling_curve.hpp>
#include <boilcht/heater/heater.hpp>

#include <cmath>
#include <cstdio>

namespace {

using namespace boilcht;
using coupling::BoilingMode;

constexpr double t_sat = 373.12429603877786;
constexpr double film_m = 5e-6;  // platinum film, adiabatic underneath

heater::HeaterConfig platinum_film(const heater::PowerConfig& power) {
  heater::HeaterConfig c;
  c.width_m = 2e-3;
  c.cells_x = 1;
  c.initial_temperature_K = t_sat;
  heater::Layer film;
  film.name = "platinum";
  film.thickness_m = film_m;
  film.cells = 4;
  film.density_kg_m3 = 21450.0;
  film.specific_heat_J_kgK = 133.0;
  film.conductivity_W_mK = 71.6;
  film.heated = true;
  c.layers = {film};
  c.power = power;
  c.top.bc = heater::FaceBc::law;
  c.bottom.bc = heater::FaceBc::adiabatic;
  c.solver.rtol = 1e-8;
  c.solver.atol_K = 1e-8;
  return c;
}

coupling::BoilingCurveConfig saturated_pool(double period_s) {
  coupling::BoilingCurveConfig c;
  c.liquid_temperature_K = t_sat;
  c.heater_width_m = 2e-3;
  c.heating_period_s = period_s;
  return c;
}

// Rohsenow (1952), water on platinum, saturation properties of the IAPWS-95 row.
double rohsenow_superheat(double q) {
  const double mu = 0.00028165796231786026, h_fg = 2256471.591902442, rho_l = 958.3674966784074,
               rho_v = 0.5976567734628981, sigma = 0.05891682234780747, cp = 4215.644106850009,
               pr = 1.7533495655996019;
  return 0.013 * h_fg * pr / cp * std::cbrt(q / (mu * h_fg * std::sqrt(9.81 * (rho_l - rho_v) / sigma)));
}

double face_T(const heater::HeaterSolver& h) { return h.top_face_temperature()[0]; }

TEST(BoilingCurveHeater, SteadyWallSuperheatMatchesRohsenowsClosedForm) {
  for (double q : {1e5, 5e5, 1e6}) {
    heater::PowerConfig p;
    p.shape = heater::PowerShape::constant;
    p.power_density_W_m3 = q / film_m;
    heater::HeaterSolver h(platinum_film(p));
    coupling::BoilingCurve curve(saturated_pool(std::numeric_limits<double>::infinity()), 1);
    h.set_top_face_law(curve);
    // Constant flux: the transient-conduction coefficient decays as 1/√t; after 1e3 s it is 46
    // W/m²K, natural convection's share of the curve is what remains of single phase.
    for (double t = 1.0; t <= 1e3; t *= 10.0) {
      h.advance_to(t);
      curve.remember(h.top_face_temperature(), t);
    }
    const double superheat = face_T(h) - t_sat;
    const double closed = rohsenow_superheat(q);
    const coupling::BoilingPoint b = curve.at(face_T(h), h.time());
    std::printf("[steady] q = %.1e W/m2: wall superheat %.5f K, Rohsenow %.5f K (%+.3f %%), mode %s, "
                "wall flux %.6e, balance %.2e, steps %ld\n",
                q, superheat, closed, 100.0 * (superheat / closed - 1.0), coupling::boiling_mode_name(b.mode),
                h.wall_heat_flux_W_m2(), h.energy().balance_rel(), h.statistics().steps);
    EXPECT_EQ(b.mode, BoilingMode::nucleate);
    // Steady: the face carries what the film generates.
    EXPECT_NEAR(h.wall_heat_flux_W_m2() / q, 1.0, 1e-7);
    // The curve adds natural convection to Rohsenow (Bergles–Rohsenow partial boiling): at
    // 0.1 MW/m² that lowers the superheat by 0.7 %, less at higher flux; the rest is Rohsenow.
    EXPECT_LT(superheat, closed);
    EXPECT_NEAR(superheat / closed, 1.0, 1e-2);
    EXPECT_LE(h.energy().balance_rel(), 1e-9);
  }
}

// Runs the film through a power table, remembering film boiling every 5 ms.
struct Trace {
  double film_temperature_K = 0.0;       // wall at the end of the hold between q_min and q_CHF
  BoilingMode held_mode = BoilingMode::conduction;
  double left_film_T_K = 0.0;            // last film-boiling wall temperature on the way down
  double left_film_generated_W_m2 = 0.0; // generated flux then
  double balance = 0.0;
  long convergence_failures = 0;
};

Trace run(const std::vector<double>& times, const std::vector<double>& flux, double hold_end, double end) {
  heater::PowerConfig p;
  p.shape = heater::PowerShape::table;
  p.table_time_s = times;
  for (double q : flux) p.table_power_density_W_m3.push_back(q / film_m);
  heater::HeaterConfig config = platinum_film(p);
  config.solver.rtol = 1e-6;
  config.solver.atol_K = 1e-6;
  heater::HeaterSolver h(config);
  coupling::BoilingCurve curve(saturated_pool(std::numeric_limits<double>::infinity()), 1);
  h.set_top_face_law(curve);
  Trace tr;
  bool held = false;
  for (int k = 1; k * 5e-3 <= end + 1e-12; ++k) {
    const double t = k * 5e-3;
    h.advance_to(t);
    curve.remember(h.top_face_temperature(), t);
    const BoilingMode m = curve.at(face_T(h), t, 0).mode;
    if (!held && t >= hold_end) {
      held = true;
      tr.film_temperature_K = face_T(h);
      tr.held_mode = m;
    }
    if (held && m == BoilingMode::film) {
      tr.left_film_T_K = face_T(h);
      tr.left_film_generated_W_m2 = h.power_density(t) * film_m;
    }
    tr.balance = std::max(tr.balance, h.energy().balance_rel());
  }
  tr.convergence_failures = h.statistics().nonlinear_convergence_failures;
  return tr;
}

TEST(BoilingCurveHeater, FilmBoilingPersistsUnderPowerControlDownToTheMinimumFilmBoilingPoint) {
  const coupling::BoilingCurve curve(saturated_pool(std::numeric_limits<double>::infinity()), 1);
  const coupling::CurveAnchors a = curve.anchors(1.0);
  const double q_held = 1e5;  // between q_min = 19 kW/m² and q_CHF = 1.11 MW/m²
  // Past CHF: ramp to 1.2 MW/m² in 50 ms, hold 5 ms (the wall runs through transition into film),
  // drop to q_held and hold 1 s (film steady), then to 25 kW/m² and down to 15 kW/m² over 10 s.
  const Trace burnt = run({0.0, 0.05, 0.055, 0.056, 1.056, 1.06, 11.06},
                          {1e4, 1.2e6, 1.2e6, q_held, q_held, 2.5e4, 1.5e4}, 1.05, 11.06);
  // Cold start at the same power: it boils nucleately.
  const Trace cold = run({0.0, 1.056}, {q_held, q_held}, 1.05, 1.055);
  std::printf("[hysteresis] at %.0f W/m2: after CHF %.2f K (%s), from cold %.2f K (%s); on the way down film "
              "until T = %.2f K at generated %.0f W/m2 (T_MFB %.2f K, q_min %.0f W/m2); balance %.1e / %.1e\n",
              q_held, burnt.film_temperature_K, coupling::boiling_mode_name(burnt.held_mode), cold.film_temperature_K,
              coupling::boiling_mode_name(cold.held_mode), burnt.left_film_T_K, burnt.left_film_generated_W_m2,
              a.minimum_film_K, a.minimum_flux_W_m2, burnt.balance, cold.balance);
  EXPECT_EQ(burnt.held_mode, BoilingMode::film);
  EXPECT_EQ(cold.held_mode, BoilingMode::nucleate);
  // The film steady state carries q_held: Berenson at ΔT ≈ 530 K (film_boiling_correlations CSV
  // interpolated: 100 kW/m² near 525–550 K), the nucleate one ΔT ≈ 9 K.
  EXPECT_NEAR(curve.at(burnt.film_temperature_K, 1.054).flux_W_m2 / q_held, 1.0, 1e-3);
  EXPECT_LT(cold.film_temperature_K - t_sat, 10.0);
  // Lowered slowly (1 kW/m² per s against a film time constant of 0.08 s: a lag of 80 W/m²), the
  // wall leaves film within a kelvin of T_MFB, with the generated flux within 2 % of q_min.
  EXPECT_NEAR(burnt.left_film_T_K, a.minimum_film_K, 1.0);
  EXPECT_NEAR(burnt.left_film_generated_W_m2 / a.minimum_flux_W_m2, 1.0, 0.02);
  EXPECT_LE(burnt.balance, 1e-9);
  EXPECT_LE(cold.balance, 1e-9);
}

}  // namespace

// The boiling curve, regime by regime, against the correlation each one implements at three
// points, with the reference numbers of shared/reference (verification.md §§1, 5.2, 6):
//   liquid_water_1atm.csv (rows quoted below), sat_water_1atm.csv, onb_criteria_water_1atm.csv,
//   onb_exponential_heating_water_1atm.csv, boiling_constants_water_1atm.csv,
//   film_boiling_correlations_water_1atm.csv.
// Those constants were computed with the IAPWS-IF97 saturation row; the curve uses the IAPWS-95 row
// (as the rest of boilcht): the two differ by up to 2e-4 in the subcooled CHF, 1e-4 elsewhere.
// Then: the curve is continuous in T_w and its dq/dT is the derivative of q; the film memory.
#include <gtest/gtest.h>

#include <boilcht/coupling/boiling_curve.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace boilcht::coupling;

constexpr double t_sat = 373.12429603877786;
constexpr double width = 2e-3;  // heater strip: natural-convection length L = A/P = width/2
constexpr double inf = std::numeric_limits<double>::infinity();

BoilingCurveConfig config(double liquid_K, double period_s) {
  BoilingCurveConfig c;
  c.liquid_temperature_K = liquid_K;
  c.heater_width_m = width;
  c.heating_period_s = period_s;
  return c;
}

// liquid_water_1atm.csv rows: T, rho, cp, k, mu, beta.
struct Row {
  double T, rho, cp, k, mu, beta;
};
constexpr Row row_300_15{300.15, 996.516958272649, 4181.038206710754, 0.6097396362519268, 0.0008509056005156765,
                         0.00027576672920583904};
constexpr Row row_310{310.0, 993.3898474501278, 4178.72653251081, 0.6242773223832514, 0.000693330421370244,
                      0.00036030516970099967};
constexpr Row row_320{320.0, 989.4380330380527, 4178.993470638825, 0.6370091728674984, 0.0005767309454269755,
                      0.00043542136893419994};
constexpr Row row_330{330.0, 984.801087868199, 4181.521103651419, 0.647928324763858, 0.0004891550930279336,
                      0.0005030249096155224};
constexpr Row row_370{370.0, 960.598492848117, 4212.751670198172, 0.6759695144988446, 0.00029117879819649605,
                      0.0007340884046173889};

// Lloyd & Moran (1974), heated plate facing up: Nu = max(0.54 Ra^1/4, 0.15 Ra^1/3) (the two branches
// cross at Ra = 4.7e6, inside their common range), properties at the film temperature.
double lloyd_moran(const Row& p, double dT) {
  const double L = width / 2;
  const double ra = 9.81 * p.beta * dT * L * L * L * p.rho * p.rho * p.cp / (p.mu * p.k);
  return std::max(0.54 * std::pow(ra, 0.25), 0.15 * std::cbrt(ra)) * p.k / L * dT;
}

// Rohsenow (1952), water (n = 1) on platinum (C_sf = 0.013), saturation properties (IAPWS-95 row).
double rohsenow(double dT) {
  const double mu = 0.00028165796231786026, h_fg = 2256471.591902442, rho_l = 958.3674966784074,
               rho_v = 0.5976567734628981, sigma = 0.05891682234780747, cp = 4215.644106850009,
               pr = 1.7533495655996019;
  return mu * h_fg * std::sqrt(9.81 * (rho_l - rho_v) / sigma) * std::pow(cp * dT / (0.013 * h_fg * pr), 3.0);
}

TEST(BoilingCurve, NaturalConvectionIsLloydMoranAtTheFilmTemperature) {
  // Film temperatures 310, 320, 330 K are table rows; after 1e4 s of constant flux the transient
  // conduction coefficient is 14 W/m^2K, far below natural convection's.
  const BoilingCurve curve(config(300.15, inf), 1);
  for (const auto& [wall, p] : {std::pair{319.85, row_310}, std::pair{339.85, row_320}, std::pair{359.85, row_330}}) {
    const BoilingPoint b = curve.at(wall, 1e4);
    EXPECT_EQ(b.mode, BoilingMode::natural_convection) << wall;
    EXPECT_NEAR(b.flux_W_m2 / lloyd_moran(p, wall - 300.15), 1.0, 1e-12) << wall;
  }
}

TEST(BoilingCurve, TransientConductionCarriesTheExponentialFluxOfTheSemiInfiniteLiquid) {
  // verification.md §5.2: a surface flux q0 e^{t/τ} into liquid at T0 raises the surface by
  // (q0 √(α τ)/k) e^{t/τ} erf √(t/τ); at that wall temperature the curve must give q0 e^{t/τ}.
  const double tau = 5e-3, q0 = 1e4;
  const Row& p = row_300_15;
  const double alpha = p.k / (p.rho * p.cp);
  const BoilingCurve curve(config(300.15, tau), 1);
  for (double t : {1e-3, 5e-3, 2.5e-2}) {
    const double rise = q0 * std::sqrt(alpha * tau) / p.k * std::exp(t / tau) * std::erf(std::sqrt(t / tau));
    const BoilingPoint b = curve.at(300.15 + rise, t);
    EXPECT_EQ(b.mode, BoilingMode::conduction) << t;
    EXPECT_NEAR(b.flux_W_m2 / (q0 * std::exp(t / tau)), 1.0, 1e-12) << t;
  }
  // Any other power shape: the constant-flux limit, rise 2 q √(α t / π) / k.
  const BoilingCurve step(config(300.15, inf), 1);
  for (double t : {1e-3, 1e-2, 1e-1}) {
    const double rise = 2.0 * q0 * std::sqrt(alpha * t / std::numbers::pi) / p.k;
    EXPECT_NEAR(step.at(300.15 + rise, t).flux_W_m2 / q0, 1.0, 1e-12) << t;
  }
}

// Saturated liquid under exponential heating, t >> τ: single-phase flux h ΔT with h = k/√(α τ).
// Choosing τ so that h = q_ONB(ΔT)/ΔT puts the onset at ΔT exactly.
double period_for_onset(double dT, double q_onb) {
  // The bulk liquid at T_sat reads the liquid table's last row (370 K).
  const Row& p = row_370;
  const double h = q_onb / dT;
  const double alpha = p.k / (p.rho * p.cp);
  return std::pow(p.k / h, 2.0) / alpha;
}

TEST(BoilingCurve, OnsetFollowsBerglesRohsenowAndDavisAndersonAtTheTabulatedPoints) {
  // onb_criteria_water_1atm.csv: q_BR and q_DA at ΔT_w = 2, 5, 10 K.
  const struct {
    double dT, q_br, q_da;
  } table[] = {{2.0, 17461.4, 20771.6}, {5.0, 126289.0, 129822.0}, {10.0, 564143.0, 519289.0}};
  for (const auto& r : table) {
    for (const auto onset : {OnsetCriterion::bergles_rohsenow_1964, OnsetCriterion::davis_anderson_1966}) {
      const bool br = onset == OnsetCriterion::bergles_rohsenow_1964;
      const double tau = period_for_onset(r.dT, br ? r.q_br : r.q_da);
      BoilingCurveConfig c = config(t_sat, tau);
      c.onset = onset;
      const BoilingCurve curve(c, 1);
      const double found = curve.anchors(40.0 * tau).onset_K - t_sat;
      // The CSV's 6 digits and IF97 against IAPWS-95 (k_l, ρ_v, h_fg): 2e-4.
      EXPECT_NEAR(found / r.dT, 1.0, 2e-4) << (br ? "Bergles-Rohsenow " : "Davis-Anderson ") << r.dT;
      EXPECT_EQ(curve.at(t_sat + 0.999 * found, 40.0 * tau).mode, BoilingMode::conduction);
      EXPECT_EQ(curve.at(t_sat + 1.001 * found, 40.0 * tau).mode, BoilingMode::nucleate);
    }
  }
}

TEST(BoilingCurve, TransientOnsetIsDavisAndersonOnTheThermalLayerOfExponentialHeating) {
  // onb_exponential_heating_water_1atm.csv, saturated liquid, δ_t = √(α τ): ΔT_ONB(DA).
  for (const auto& [tau, dT] : {std::pair{1e-3, 10.074}, std::pair{1e-2, 3.18567}, std::pair{1e-1, 1.0074}}) {
    BoilingCurveConfig c = config(t_sat, tau);
    c.onset = OnsetCriterion::davis_anderson_1966;
    const BoilingCurve curve(c, 1);
    // Liquid properties at 370 K (the table's end) against the CSV's at T_sat: 1e-4.
    EXPECT_NEAR((curve.anchors(40.0 * tau).onset_K - t_sat) / dT, 1.0, 3e-4) << tau;
  }
}

TEST(BoilingCurve, NucleateBoilingIsRohsenowJoinedToNaturalConvection) {
  // Saturated liquid, steady (t = 1e6 s): q = √(q_nc² + (q_R − q_R,ONB)²), Bergles & Rohsenow's
  // partial-boiling interpolation, q_nc by Lloyd & Moran with the 370 K row (film temperature
  // above the table, held there).
  const BoilingCurve curve(config(t_sat, inf), 1);
  const double t = 1e6;
  const double onset = curve.anchors(t).onset_K - t_sat;
  for (double dT : {5.0, 10.0, 15.0}) {
    const BoilingPoint b = curve.at(t_sat + dT, t);
    ASSERT_EQ(b.mode, BoilingMode::nucleate) << dT;
    const double expected = std::hypot(lloyd_moran(row_370, dT), rohsenow(dT) - rohsenow(onset));
    EXPECT_NEAR(b.flux_W_m2 / expected, 1.0, 1e-12) << dT;
    std::printf("[nucleate] dT = %4.1f K: q = %.5g W/m2, Rohsenow alone %.5g (%+.2f %%)\n", dT, b.flux_W_m2,
                rohsenow(dT), 100.0 * (b.flux_W_m2 / rohsenow(dT) - 1.0));
  }
}

TEST(BoilingCurve, CriticalHeatFluxIsZuberLienhardDhirAndIveyMorris) {
  // boiling_constants_water_1atm.csv.
  BoilingCurveConfig zuber = config(t_sat, inf);
  BoilingCurveConfig lienhard = zuber;
  lienhard.critical_heat_flux = CriticalHeatFluxModel::lienhard_dhir_1973;
  const BoilingCurveConfig subcooled = config(300.15, inf);
  EXPECT_NEAR(BoilingCurve(zuber, 1).anchors(1.0).critical_heat_flux_W_m2 / 1.10761e6, 1.0, 1e-4);
  EXPECT_NEAR(BoilingCurve(lienhard, 1).anchors(1.0).critical_heat_flux_W_m2 / 1.26077e6, 1.0, 1e-4);
  EXPECT_NEAR(BoilingCurve(subcooled, 1).anchors(1.0).critical_heat_flux_W_m2 / 4.93506e6, 1.0, 2.5e-4);
  // Subcooling factor off: the saturated value at any subcooling.
  BoilingCurveConfig none = subcooled;
  none.subcooling = SubcoolingFactor::none;
  EXPECT_NEAR(BoilingCurve(none, 1).anchors(1.0).critical_heat_flux_W_m2 / 1.10761e6, 1.0, 1e-4);
}

TEST(BoilingCurve, FilmBoilingIsBerensonWithFilmTemperatureProperties) {
  // film_boiling_correlations_water_1atm.csv, q_Berenson_C0p5 (IAPWS at T_f; the curve
  // interpolates the 10 K steam table: 1e-4).
  const BoilingCurve curve(config(t_sat, inf), 1);
  for (const auto& [dT, q] : {std::pair{100.0, 22477.4}, std::pair{200.0, 40105.1}, std::pair{400.0, 75498.5}}) {
    const BoilingPoint b = curve.at(t_sat + dT, 1.0);
    EXPECT_EQ(b.mode, BoilingMode::film) << dT;
    EXPECT_NEAR(b.flux_W_m2 / q, 1.0, 2e-4) << dT;
  }
}

TEST(BoilingCurve, MinimumFilmBoilingPointCarriesTheZuberBerensonFlux) {
  const BoilingCurve curve(config(t_sat, inf), 1);
  const CurveAnchors a = curve.anchors(1.0);
  EXPECT_NEAR(a.minimum_flux_W_m2 / 19010.9, 1.0, 1e-4);  // boiling_constants_water_1atm.csv
  EXPECT_NEAR(curve.at(a.minimum_film_K + 1e-9, 1.0).flux_W_m2 / a.minimum_flux_W_m2, 1.0, 1e-8);
  // Berenson's own ΔT_min correlation gives 72.85 K (boiling_constants_water_1atm.csv); the film
  // curve reaches q_min a little higher.
  std::printf("[minimum film boiling] dT_MFB = %.3f K (Berenson's dT_min correlation: 72.85 K)\n",
              a.minimum_film_K - t_sat);
  EXPECT_GT(a.minimum_film_K - t_sat, 72.85);
  EXPECT_LT(a.minimum_film_K - t_sat, 100.0);
}

TEST(BoilingCurve, TransitionIsLogLinearBetweenThePeakAndTheMinimumFilmBoilingPoint) {
  for (const BoilingCurveConfig& c : {config(t_sat, inf), config(300.15, 5e-3)}) {
    const BoilingCurve curve(c, 1);
    const CurveAnchors a = curve.anchors(0.05);
    ASSERT_LT(a.peak_K, a.minimum_film_K);
    for (double w : {0.25, 0.5, 0.75}) {
      const double dT = std::exp((1 - w) * std::log(a.peak_K - t_sat) + w * std::log(a.minimum_film_K - t_sat));
      const BoilingPoint b = curve.at(t_sat + dT, 0.05);
      EXPECT_EQ(b.mode, BoilingMode::transition);
      const double expected = std::exp((1 - w) * std::log(a.peak_flux_W_m2) + w * std::log(a.minimum_flux_W_m2));
      EXPECT_NEAR(b.flux_W_m2 / expected, 1.0, 1e-12) << w;
    }
  }
}

TEST(BoilingCurve, IsContinuousInTheWallTemperatureWithItsDerivative) {
  for (const BoilingCurveConfig& c : {config(t_sat, inf), config(300.15, 5e-3), config(300.15, inf), config(350.0, 0.5)}) {
    const BoilingCurve curve(c, 1);
    for (double t : {1e-3, 0.05, 10.0}) {
      const CurveAnchors a = curve.anchors(t);
      // Left and right limits at every corner of the curve.
      for (double corner : {a.onset_K, a.peak_K, a.minimum_film_K}) {
        const double below = curve.at(corner - 1e-7, t).flux_W_m2;
        const double above = curve.at(corner + 1e-7, t).flux_W_m2;
        EXPECT_NEAR(below / above, 1.0, 1e-6) << "corner " << corner << " K at t = " << t;
      }
      // Between corners dq/dT is the derivative of q (central differences, 1e-4 K). The samples
      // avoid the property tables' rows (kinks of the linear interpolation, not of the curve's law).
      double largest_jump = 0.0;
      for (double T = c.liquid_temperature_K + 0.5137; T < 1500.0; T += 0.3711) {
        const double h = 1e-4;
        bool near_corner = false;
        for (double corner : {a.onset_K, a.peak_K, a.minimum_film_K}) near_corner |= std::abs(T - corner) < 2 * h;
        if (near_corner) continue;
        const BoilingPoint p = curve.at(T, t);
        const double fd = (curve.at(T + h, t).flux_W_m2 - curve.at(T - h, t).flux_W_m2) / (2 * h);
        EXPECT_NEAR(p.dflux_dT_W_m2K, fd, 1e-5 * std::abs(fd) + 1e-3) << T << " K, t = " << t;
        // No jump between samples larger than the slope allows.
        const double next = curve.at(T + 0.3711, t).flux_W_m2;
        const double bound =
            0.3711 * std::max(std::abs(p.dflux_dT_W_m2K), std::abs(curve.at(T + 0.3711, t).dflux_dT_W_m2K));
        largest_jump = std::max(largest_jump, std::abs(next - p.flux_W_m2) / std::max(bound, 1e-300));
      }
      // q is piecewise smooth: a step changes by at most a few times slope × step (curvature).
      EXPECT_LT(largest_jump, 3.0) << "t = " << t;
    }
  }
}

TEST(BoilingCurve, FilmMemoryKeepsAFaceInFilmBoilingDownToTheMinimumFilmBoilingPoint) {
  // A very rapid ramp (τ = 10 µs): onset from transient conduction far above CHF's superheat and
  // above the minimum film-boiling point, so heating goes straight from single phase into film.
  BoilingCurve curve(config(300.15, 1e-5), 2);
  const double t = 1e-4;
  const CurveAnchors a = curve.anchors(t);
  ASSERT_GT(a.onset_K, a.minimum_film_K);
  ASSERT_EQ(a.film_K, a.onset_K);
  const double between = 0.5 * (a.minimum_film_K + a.onset_K);
  // Face 0 has been in film; face 1 has not.
  curve.remember({a.film_K + 10.0, a.onset_K - 10.0}, t);
  EXPECT_TRUE(curve.in_film_memory(0));
  EXPECT_FALSE(curve.in_film_memory(1));
  EXPECT_EQ(curve.at(between, t, 0).mode, BoilingMode::film);
  EXPECT_EQ(curve.at(between, t, 1).mode, BoilingMode::conduction);
  EXPECT_EQ(curve.at(between, t).mode, BoilingMode::conduction);
  // Cooled below the minimum film-boiling point, the face leaves film and forgets it.
  curve.remember({a.minimum_film_K - 1.0, a.onset_K - 10.0}, t);
  EXPECT_FALSE(curve.in_film_memory(0));
  EXPECT_EQ(curve.at(between, t, 0).mode, BoilingMode::conduction);
}

}  // namespace

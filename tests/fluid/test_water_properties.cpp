// The one module of water and steam properties at 1 atm (fluid/src/properties) against the IAPWS
// tables it was built from (tests/reference, copies of shared/reference) and against the
// thermodynamic identities the saturation row must satisfy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "boilcht/fluid/water_properties.hpp"

using namespace boilcht::fluid;

namespace {

// Rows of a CSV by column name; the first column may be text (sat_water_1atm.csv: formulation).
std::vector<std::map<std::string, std::string>> read_csv(const std::string& name) {
  std::ifstream in(std::string(BOILCHT_REFERENCE_DIR) + "/" + name);
  if (!in) throw std::runtime_error("cannot open " + name);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> r;
    for (std::size_t k = 0; k < cells.size(); ++k) r[header.at(k)] = cells[k];
    rows.push_back(r);
  }
  return rows;
}

double num(const std::map<std::string, std::string>& r, const std::string& k) { return std::stod(r.at(k)); }

void expect_row(const PhaseProperties& p, const std::map<std::string, std::string>& r, double tol) {
  EXPECT_NEAR(p.density_kg_m3 / num(r, "rho"), 1.0, tol);
  EXPECT_NEAR(p.specific_heat_J_kgK / num(r, "cp"), 1.0, tol);
  EXPECT_NEAR(p.conductivity_W_mK / num(r, "k"), 1.0, tol);
  EXPECT_NEAR(p.viscosity_Pa_s / num(r, "mu"), 1.0, tol);
}

}  // namespace

TEST(WaterProperties, TablesReproduceTheIapwsRowsAtTheirTemperatures) {
  for (const auto& r : read_csv("liquid_water_1atm.csv")) {
    expect_row(water::liquid_at(num(r, "T_K")), r, 1e-14);
    EXPECT_NEAR(water::liquid_expansion_at(num(r, "T_K")) / num(r, "beta"), 1.0, 1e-14);
  }
  for (const auto& r : read_csv("steam_1atm_superheated.csv")) expect_row(water::steam_at(num(r, "T_K")), r, 1e-14);
}

// Linear interpolation between rows 10 K apart: leaving each interior row out and interpolating it
// from its neighbours (twice the table's spacing) bounds the interpolation error of the module's
// rule (linear; log-linear for μ), which falls as the spacing squared, so a quarter of it holds
// between the table's own rows: within 1.5 % for the liquid's μ (0.4 % at 10 K), 0.5 % for its
// other properties, 0.3 % for the steam (its c_p bends near saturation: 0.26 % at 380 K).
TEST(WaterProperties, InterpolationErrorBetweenRowsIsSmall) {
  for (const auto* file : {"liquid_water_1atm.csv", "steam_1atm_superheated.csv"}) {
    const auto rows = read_csv(file);
    const bool liquid = std::string(file).rfind("liquid", 0) == 0;
    for (std::size_t k = 1; k + 1 < rows.size(); ++k) {
      const double ta = num(rows[k - 1], "T_K"), t = num(rows[k], "T_K"), tb = num(rows[k + 1], "T_K");
      const double s = (t - ta) / (tb - ta);
      for (const char* col : {"rho", "cp", "k", "mu"}) {
        const double a = num(rows[k - 1], col), b = num(rows[k + 1], col);
        const double interpolated =
            std::string(col) == "mu" ? std::exp(std::log(a) + s * (std::log(b) - std::log(a))) : a + s * (b - a);
        const double tol = !liquid ? 3e-3 : std::string(col) == "mu" ? 1.5e-2 : 5e-3;
        EXPECT_NEAR(interpolated / num(rows[k], col), 1.0, tol) << file << " " << col << " " << t;
      }
    }
  }
}

TEST(WaterProperties, SaturationRowIsTheIapws95RowAndConsistent) {
  const auto rows = read_csv("sat_water_1atm.csv");
  const auto& s = water::kSaturation1atm;
  for (const auto& r : rows) {
    if (r.at("formulation") != "IAPWS-95") continue;
    EXPECT_DOUBLE_EQ(s.temperature_K, num(r, "T_sat_K"));
    EXPECT_DOUBLE_EQ(s.latent_heat_J_kg, num(r, "h_fg"));
    EXPECT_DOUBLE_EQ(s.surface_tension_N_m, num(r, "sigma"));
    EXPECT_DOUBLE_EQ(s.liquid.density_kg_m3, num(r, "rho_l"));
    EXPECT_DOUBLE_EQ(s.vapour.density_kg_m3, num(r, "rho_v"));
    EXPECT_DOUBLE_EQ(s.vapour.conductivity_W_mK, num(r, "k_v"));
  }
  // h_fg = h_v − h_l.
  EXPECT_NEAR(s.vapour_enthalpy_J_kg - s.liquid_enthalpy_J_kg, s.latent_heat_J_kg, 1e-6);
  // The steam table's first row, 0.026 K above saturation, is the saturated vapour to 1e-3
  // (IF97 against IAPWS-95 and the 0.026 K step).
  const PhaseProperties v = water::steam_at(373.15);
  EXPECT_NEAR(v.density_kg_m3 / s.vapour.density_kg_m3, 1.0, 1e-3);
  EXPECT_NEAR(v.conductivity_W_mK / s.vapour.conductivity_W_mK, 1.0, 1e-3);
  EXPECT_NEAR(v.viscosity_Pa_s / s.vapour.viscosity_Pa_s, 1.0, 1e-3);
  EXPECT_NEAR(v.specific_heat_J_kgK / s.vapour.specific_heat_J_kgK, 1.0, 2e-3);
}

// Superheated steam 300 K above saturation: about half the density and over twice the
// conductivity of saturated steam ([phase-change] item 4: the vapour properties must follow T).
TEST(WaterProperties, SteamPropertiesFollowTemperature) {
  const auto& sat = water::kSaturation1atm.vapour;
  const PhaseProperties hot = water::steam_at(673.15);
  EXPECT_NEAR(hot.density_kg_m3 / sat.density_kg_m3, 373.124 / 673.15, 0.01);  // near-ideal gas
  EXPECT_GT(hot.conductivity_W_mK / sat.conductivity_W_mK, 2.0);
}

TEST(WaterProperties, OutsideTheTablesIsAnError) {
  EXPECT_THROW(water::liquid_at(275.0), std::out_of_range);
  EXPECT_THROW(water::liquid_at(380.0), std::out_of_range);
  EXPECT_THROW(water::steam_at(370.0), std::out_of_range);
  EXPECT_THROW(water::steam_at(900.0), std::out_of_range);
  EXPECT_THROW(water::steam_at(std::nan("")), std::out_of_range);
  EXPECT_EQ(water::liquid_table_range().min_K, 280.0);
  EXPECT_EQ(water::steam_table_range().max_K, 800.0);
}

// The vapour whose properties follow T ([fluid.vapour] properties = "iapws"): the saturated row at
// T_sat, the superheated rows above, the saturated values below T_sat, an error past 800 K.
TEST(WaterProperties, VapourTableRunsFromSaturationThroughTheSteamRows) {
  const water::Saturation& s = water::kSaturation1atm;
  const PhaseProperties at_sat = water::vapour_at(s.temperature_K);
  EXPECT_EQ(at_sat.conductivity_W_mK, s.vapour.conductivity_W_mK);
  EXPECT_EQ(at_sat.specific_heat_J_kgK, s.vapour.specific_heat_J_kgK);
  EXPECT_EQ(water::vapour_at(s.temperature_K - 0.01).viscosity_Pa_s, s.vapour.viscosity_Pa_s);
  for (const auto& r : read_csv("steam_1atm_superheated.csv")) expect_row(water::vapour_at(num(r, "T_K")), r, 1e-14);
  EXPECT_EQ(water::vapour_table_range().min_K, s.temperature_K);
  EXPECT_THROW(water::vapour_at(800.5), std::out_of_range);
  EXPECT_THROW(water::vapour_at(std::nan("")), std::out_of_range);
  EXPECT_THROW(water::vapour_sensible_enthalpy(801.0), std::out_of_range);
  EXPECT_THROW(water::vapour_temperature_at_enthalpy(1e7), std::out_of_range);
}

// H(T) = ∫ c_p dT of the interpolated c_p against the table's own enthalpy h (IAPWS-IF97): the
// difference of the rise from 373.15 K, relative to that rise, is 4.5e-4 at 380 K (c_p bends most
// there: the trapezoid's error over the first row), 4.3e-5 at 800 K; the inverse returns T to 1e-12 K.
TEST(WaterProperties, VapourSensibleEnthalpyIntegratesTheTablesSpecificHeat) {
  const double h0 = water::vapour_sensible_enthalpy(373.15);
  double h_table0 = 0.0, worst = 0.0;
  for (const auto& r : read_csv("steam_1atm_superheated.csv")) {
    const double t = num(r, "T_K");
    if (t == 373.15) h_table0 = num(r, "h");
    if (t < 380.0) continue;
    const double rise = num(r, "h") - h_table0;
    worst = std::max(worst, std::abs(water::vapour_sensible_enthalpy(t) - h0 - rise) / rise);
  }
  std::printf("largest |H - (h - h(373.15 K))| / (h - h(373.15 K)) = %.2e\n", worst);
  EXPECT_LT(worst, 5e-4);
  EXPECT_EQ(water::vapour_sensible_enthalpy(water::kSaturation1atm.temperature_K), 0.0);
  for (double t = 370.0; t <= 800.0; t += 3.7)
    EXPECT_NEAR(water::vapour_temperature_at_enthalpy(water::vapour_sensible_enthalpy(t)), t, 1e-12 * t) << t;
  // dH/dT = c_p (central difference inside a row interval).
  EXPECT_NEAR((water::vapour_sensible_enthalpy(555.001) - water::vapour_sensible_enthalpy(554.999)) / 0.002,
              water::vapour_at(555.0).specific_heat_J_kgK, 1e-5 * water::vapour_at(555.0).specific_heat_J_kgK);
}

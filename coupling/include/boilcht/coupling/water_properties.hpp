// Water and steam at 101325 Pa: the one place the coupling library takes water's properties from.
// All values are IAPWS, computed with Debian's python3-iapws and copied at full precision from
// shared/reference (verification.md §2):
//   saturation      sat_water_1atm.csv, IAPWS-95 row
//   liquid          liquid_water_1atm.csv, 280-370 K (IAPWS-95, 2008 viscosity, 2011 conductivity)
//   steam           steam_1atm_superheated.csv, 373.15-800 K (IF97, 2008 viscosity, 2011 conductivity)
// The fluid library keeps its own copy for now (its refactoring will take these over).
#pragma once

namespace boilcht::coupling {

// The g of the reference correlation values (shared/reference/boiling_constants_water_1atm.csv).
inline constexpr double kGravity_m_s2 = 9.81;

// Saturated water and steam at 101325 Pa, IAPWS-95 row of sat_water_1atm.csv.
struct SaturationProperties {
  double pressure_Pa = 101325.0;
  double saturation_temperature_K = 373.12429603877786;
  double surface_tension_N_m = 0.05891682234780747;
  double vapour_density_kg_m3 = 0.5976567734628981;
  double latent_heat_J_kg = 2256471.591902442;
  double liquid_density_kg_m3 = 958.3674966784074;
  double liquid_specific_heat_J_kgK = 4215.644106850009;
  double liquid_conductivity_W_mK = 0.6772008002788759;
  double liquid_viscosity_Pa_s = 0.00028165796231786026;
  double liquid_prandtl = 1.7533495655996019;
};

// Limit of superheat (homogeneous nucleation) at 1 atm, Lienhard (1976):
// (T_sl − T_sat)/T_c = 0.905 − T_sat/T_c + 0.095 (T_sat/T_c)^8, onb_exponential_heating_water_1atm.csv
// (ΔT = 213.249 K).
inline constexpr double kLimitOfSuperheat1atm_K = 373.12429603877786 + 213.249;

struct LiquidProperties {
  double density_kg_m3 = 0.0;
  double specific_heat_J_kgK = 0.0;
  double conductivity_W_mK = 0.0;
  double viscosity_Pa_s = 0.0;
  double expansion_1_K = 0.0;    // volumetric thermal expansion coefficient β
};

struct SteamProperties {
  double density_kg_m3 = 0.0;
  double specific_heat_J_kgK = 0.0;
  double conductivity_W_mK = 0.0;
  double viscosity_Pa_s = 0.0;
};

// Liquid water at 1 atm, linear between the table's rows and held at the end rows outside
// 280-370 K. slope_per_K (optional) receives d/dT of every property (0 outside the table).
LiquidProperties liquid_water_1atm(double T_K, LiquidProperties* slope_per_K = nullptr);

// Steam at 1 atm, linear between rows; below 373.15 K held at the first row, above 800 K
// extrapolated along the last interval, the density as an ideal gas (ρ T constant): a wall far
// above 1200 K has film temperatures there.
SteamProperties steam_1atm(double T_K, SteamProperties* slope_per_K = nullptr);

}  // namespace boilcht::coupling

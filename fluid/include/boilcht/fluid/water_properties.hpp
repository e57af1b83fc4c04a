// Water and steam at 1 atm, the one source of the fluid's and the coupling's water properties:
// saturation (IAPWS-95 row of shared/reference/sat_water_1atm.csv), the compressed liquid
// 280–370 K and superheated steam 373.15–800 K (IAPWS-IF97 with the IAPWS 2008 viscosity and 2011
// conductivity, shared/reference/liquid_water_1atm.csv, steam_1atm_superheated.csv).
#pragma once

namespace boilcht::fluid {

// Properties of one phase, SI. The sound speed sets the pressure equation's compressibility term.
struct PhaseProperties {
  double density_kg_m3 = 0.0;
  double viscosity_Pa_s = 0.0;
  double conductivity_W_mK = 0.0;
  double specific_heat_J_kgK = 0.0;
  double sound_speed_m_s = 0.0;
};

namespace water {

// Sound speeds (IAPWS-95): liquid at 293.15 K and 0.1 MPa (the compressibility MPS-Basic uses
// too), saturated liquid and saturated vapour at 1 atm (method.md §4 quotes ≈ 470 m/s).
inline constexpr double kLiquidSoundSpeed_m_s = 1482.0;
inline constexpr double kSaturatedLiquidSoundSpeed_m_s = 1543.0;
inline constexpr double kSteamSoundSpeed_m_s = 472.0;

// Saturated water and steam at 101325 Pa (IAPWS-95 row of sat_water_1atm.csv).
struct Saturation {
  double pressure_Pa;
  double temperature_K;
  double surface_tension_N_m;
  double latent_heat_J_kg;        // h_v − h_l
  double liquid_enthalpy_J_kg, vapour_enthalpy_J_kg;
  PhaseProperties liquid, vapour;
};

inline constexpr Saturation kSaturation1atm{
    101325.0,
    373.12429603877786,
    0.05891682234780747,
    2256471.591902442,
    419057.73389986885,
    2675529.325802311,
    {958.3674966784074, 2.8165796231786026e-4, 0.6772008002788759, 4215.644106850009,
     kSaturatedLiquidSoundSpeed_m_s},
    {0.5976567734628981, 1.223125938795241e-05, 0.024567736437490526, 2079.937082832666,
     kSteamSoundSpeed_m_s}};

// Limit of superheat (homogeneous nucleation) at 1 atm, Lienhard (1976):
// (T_sl − T_sat)/T_c = 0.905 − T_sat/T_c + 0.095 (T_sat/T_c)^8, ΔT = 213.249 K
// (shared/reference/onb_exponential_heating_water_1atm.csv).
inline constexpr double kLimitOfSuperheat1atm_K = kSaturation1atm.temperature_K + 213.249;

// Liquid water at 1 atm and T (linear interpolation of the table; throws std::out_of_range
// outside 280–370 K). Exact at the table's temperatures (293.15 K is one).
PhaseProperties liquid_at(double temperature_K);
// Thermal expansion coefficient β of liquid water at 1 atm and T, 1/K (linear interpolation of the
// same table's β column; std::out_of_range outside 280–370 K): natural convection's buoyancy.
double liquid_expansion_at(double temperature_K);
// Superheated steam at 1 atm and T (linear interpolation; std::out_of_range outside 373.15–800 K).
PhaseProperties steam_at(double temperature_K);

// Steam at 1 atm from saturation to the superheated table's end, for vapour particles whose
// properties follow their temperature ([fluid.vapour] properties = "iapws"): the saturated row
// (kSaturation1atm.vapour, IAPWS-95) at T_sat, then the rows of steam_at (IAPWS-IF97), interpolated as steam_at
// (linear in T, μ in log μ). Below T_sat (vapour a few mK under it next to an
// interface held there, or condensing) the saturated values; std::out_of_range above 800 K or NaN.
PhaseProperties vapour_at(double temperature_K);
// Sensible enthalpy of that vapour, H(T) = ∫_{T_sat}^{T} c_p dT of its c_p (piecewise linear, so H
// is exact for it and the conduction's energy closes to round-off), J/kg; c_p,sat (T − T_sat)
// below T_sat. Its rise from 373.15 K is the table's h(T) − h(373.15 K) to 4.5e-4 of it or better
// (test_water_properties). std::out_of_range as vapour_at.
double vapour_sensible_enthalpy(double temperature_K);
// The temperature of a given H (the inverse of vapour_sensible_enthalpy), K.
double vapour_temperature_at_enthalpy(double enthalpy_J_kg);

struct TableRange {
  double min_K, max_K;
};
TableRange liquid_table_range();
TableRange steam_table_range();
TableRange vapour_table_range();  // T_sat to the steam table's end: where vapour_at interpolates

}  // namespace water
}  // namespace boilcht::fluid

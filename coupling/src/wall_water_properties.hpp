// Internal: water's properties where the boiling curve evaluates them, with their slopes d/dT
// (for the exact dq/dT_w), from boilcht::fluid::water, the one source of water properties:
//  - liquid, held at the ends of its 280–370 K table (a film temperature above 370 K reads the
//    370 K row), plus the thermal expansion β, the one property that module does not carry
//    (β column of shared/reference/liquid_water_1atm.csv, IAPWS-95);
//  - steam, extrapolated above its 800 K row along the last interval, the density as an ideal
//    gas (ρ T constant: ρ_ideal/ρ_table = 0.9993 at 800 K), for film temperatures of walls far
//    above 1200 K.
#pragma once

namespace boilcht::coupling {

struct WaterState {
  double density_kg_m3 = 0.0;
  double specific_heat_J_kgK = 0.0;
  double conductivity_W_mK = 0.0;
  double viscosity_Pa_s = 0.0;
  double expansion_1_K = 0.0;  // liquid only
};

WaterState liquid_water(double T_K, WaterState* slope_per_K);
WaterState steam(double T_K, WaterState* slope_per_K);

}  // namespace boilcht::coupling

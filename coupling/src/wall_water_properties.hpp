// Internal: water's properties where the boiling curve evaluates them, with their slopes d/dT
// (for the exact dq/dT_w), from boilcht::fluid::water, the one source of water properties:
//  - liquid, held at the ends of its 280–370 K table (a film temperature above 370 K reads the
//    370 K row), and its thermal expansion β, held likewise;
//  - steam, extrapolated above its 800 K row along the last interval, the density as an ideal
//    gas (ρ T constant: ρ_ideal/ρ_table = 0.9993 at 800 K), for film temperatures of walls far
//    above 1200 K.
#pragma once

#include <boilcht/fluid/water_properties.hpp>

namespace boilcht::coupling {

fluid::PhaseProperties liquid_water(double T_K, fluid::PhaseProperties* slope_per_K);
double liquid_expansion_1_K(double T_K, double* slope_per_K);
fluid::PhaseProperties steam(double T_K, fluid::PhaseProperties* slope_per_K);

}  // namespace boilcht::coupling

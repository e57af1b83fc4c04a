// Vapour properties that follow temperature ([fluid.vapour] properties = "iapws", cases/README.md):
// superheated steam 200–400 K above saturation conducts twice as well as saturated steam, so
// each vapour particle takes k, c_p and μ at its own temperature from the IAPWS steam table
// (water::vapour_at), and its temperature moves with its sensible enthalpy H(T) = ∫c_p dT
// (water::vapour_sensible_enthalpy) rather than with a fixed c_p, so the heat conducted into it
// is what its enthalpy gains, to round-off. The density stays the scene's constant.
#pragma once

#include <cstddef>

#include "boilcht/fluid/particles.hpp"

namespace boilcht::fluid {

// k, c_p and μ of every vapour fluid particle at its temperature. Returns the index of a vapour
// particle above the table's end (800 K), whose properties are left as they were, or −1.
std::ptrdiff_t follow_vapour_temperature(ParticleSet& ps);

// The temperature T' of a vapour particle at T that gains, per unit mass, heat e + b (T_s − T')
// (J/kg; b ≥ 0, J/(kg K), the point-implicit pull of an interface held at T_s):
// H(T') − H(T) = e + b (T_s − T'). NaN when T' would lie beyond the table's end.
double vapour_temperature_after(double t, double e, double b, double t_s);

}  // namespace boilcht::fluid

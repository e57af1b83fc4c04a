// Vapour properties that follow temperature ([fluid.vapour] properties = "iapws", cases/README.md):
// superheated steam 300 K above saturation conducts twice as well as saturated steam and is half
// as dense, so each vapour particle takes k, c_p, μ and ρ at its own temperature from the IAPWS
// steam table (water::vapour_at). Its mass stays: as ρ falls its area m/ρ grows, a volume source
// (V^{n+1} − V^n)/(V^n Δt) of the pressure equation like the phase-change one; its temperature
// moves with its sensible enthalpy H(T) = ∫c_p dT (water::vapour_sensible_enthalpy), so the heat
// conducted into it is what its enthalpy gains, to round-off (at constant pressure the enthalpy
// includes the expansion's work p dV).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "boilcht/fluid/particles.hpp"

namespace boilcht::fluid {

// What a step's expansion writes: the volume source S_i, 1/s, added to (the phase change's may be
// there already) and a mark on each particle whose area changed; Δt; r_e,i/Δr_i.
struct VapourExpansion {
  std::span<double> volume_source;
  std::span<std::uint8_t> changed;
  double dt_s, kernel_ratio;
};

// k, c_p, μ and ρ of every vapour fluid particle at its temperature. Without `expansion` (set-up)
// its mass becomes ρ Δr_i² (a block's particles fill the lattice at the block's temperature);
// with it the mass stays and Δr_i = √(m/ρ). Returns the index of a vapour particle above the
// table's end (800 K), whose properties are left as they were, or −1.
std::ptrdiff_t follow_vapour_temperature(ParticleSet& ps, const VapourExpansion* expansion);

// The temperature T' of a vapour particle at T that gains, per unit mass, heat e + b (T_s − T')
// (J/kg; b ≥ 0, J/(kg K), the point-implicit pull of an interface held at T_s):
// H(T') − H(T) = e + b (T_s − T'). NaN when T' would lie beyond the table's end.
double vapour_temperature_after(double t, double e, double b, double t_s);

}  // namespace boilcht::fluid

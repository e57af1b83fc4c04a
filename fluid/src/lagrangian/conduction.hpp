// The conduction phase of the Lagrangian step (energy equation, method.md §5), a phase of its own:
//   T_i^{n+1} = T_i^n + Δt/(ρ_i c_p,i V_i) Σ_j k_ij ½(V_i N_i + V_j N_j)(T_j − T_i) w_ij
// over the Laplacian pairs, k_ij the harmonic mean (the arithmetic one along a vapour whose k follows T); solids at a prescribed temperature take part
// through the wall mirror (so the flux is that of a Dirichlet wall at the wall surface) with the
// fluid partner's conductivity, adiabatic ones do not. The heat each solid particle gives is the
// sum of exactly these pair terms, so the fluid's energy balance closes to round-off. With phase
// change a pair across the liquid–vapour interface conducts to the interface at T_sat from either
// side (interface_coefficient), point-implicit in T_i^{n+1}: what both sides give it is the heat
// that evaporates (phase_change/evaporation.hpp). With vapour properties that follow temperature
// a vapour particle's heat raises its enthalpy: H(T^{n+1}) = H(T^n) + Δt Q/m.
#pragma once

#include <span>
#include <vector>

#include "boilcht/fluid/particles.hpp"
#include "boilcht/fluid/schemes.hpp"
#include "particles/operators.hpp"
#include "phase_change/interface_geometry.hpp"

namespace boilcht::fluid {

class Conduction {
 public:
  // VapourProperties::iapws: a vapour particle's T^{n+1} from its enthalpy (vapour_properties.hpp).
  explicit Conduction(VapourProperties vapour = VapourProperties::constant)
      : vapour_enthalpy_(vapour == VapourProperties::iapws) {}
  // T^{n+1} of the fluid particles of `ps` at the positions of `lap` (its pairs within the
  // Laplacian radius ratio k_lap); heat_norm = V_i N_i, the volume-weighted normalisation of
  // number_density; adds each solid particle's heat of the step (J/m) to wall_heat. Throws
  // FluidFailure (at time_s) when a vapour particle would leave the steam table.
  void step(ParticleSet& ps, const Cloud& lap, double k_lap, std::span<const double> heat_norm,
            std::span<double> wall_heat, double dt, const InterfaceCondition& interface = {},
            double time_s = 0.0);

 private:
  bool vapour_enthalpy_;
  std::vector<double> t_new_;  // T^{n+1} while the pair sums read T^n
  std::vector<double> wall_vapour_k_;  // "iapws": the vapour's k at each held solid's temperature
};

}  // namespace boilcht::fluid

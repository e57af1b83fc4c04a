// Evaporation and condensation at the liquid–vapour interface (method.md §5, the ALE option with
// variable particle size), two phases of the step:
//   transfer (after conduction): the heat both sides conducted to the interface at T_sat in this
//     step evaporates dm = Q Δt/h_fg (condenses when Q < 0), pair by pair across the interface;
//     each liquid particle gives its pairs' mass to its front vapour particle (the nearest,
//     InterfaceNormals::front), which grows:
//     Δr = √(m/ρ_v). The mass crosses at T_sat (each side keeps its sensible heat), so
//     Σ m c_p (T − T_sat) + h_fg M_vapour changes only by the wall heat. The volume source
//     S = (dV/dt)/V of the pressure equation: +dm/(ρ_v V Δt) on the vapour particle, −dm/(ρ_l V Δt)
//     on the liquid one (the jump ṁ″(1/ρ_v − 1/ρ_l)); the grown particle's larger radius makes the
//     number density's γ correction push its neighbours the same way.
//   make_vapour_particles (after the correction): a vapour particle grown to twice the area of
//     the spacing Δr₀ splits into two of Δr₀, ½Δr₀ either side of it along the normal (it grew
//     towards the liquid); one shrunk below half of it by condensation merges into its nearest vapour
//     neighbour; mass, momentum and heat conserved.
// Solid particles come first in the set ("ale" layout), so a new or removed fluid particle never
// moves a solid's index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "ale/point_population.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/operators.hpp"
#include "phase_change/interface_geometry.hpp"

namespace boilcht::fluid {

class Evaporation {
 public:
  explicit Evaporation(const FluidConfig& config);
  bool enabled() const { return enabled_; }
  double saturation_temperature_K() const { return t_sat_; }
  double latent_heat_J_kg() const { return h_fg_; }
  // Sensible heat of fluid particle i over T_sat, J/kg: c_p (T − T_sat), or H(T) − H(T_sat) for a
  // vapour particle whose properties follow T (properties/vapour_properties.hpp).
  double sensible_heat_J_kg(const ParticleSet& ps, std::size_t i) const {
    if (vapour_enthalpy_ && ps.phase[i] == Phase::vapour) return water::vapour_sensible_enthalpy(ps.temperature[i]) - h_sat_;
    return ps.specific_heat[i] * (ps.temperature[i] - t_sat_);
  }

  // Phase transfer, at T^{n+1}; the same pairs and interface coefficients as the conduction.
  // Returns the net mass evaporated in the step, kg/m.
  double transfer(ParticleSet& ps, const Cloud& lap, double k_lap, std::span<const double> heat_norm,
                  const InterfaceNormals& normals, double dt, double time_s);
  // 1/s on every particle of the last transfer (0 away from the interface).
  std::span<const double> volume_source() const { return source_; }
  // 1 on the particles that exchanged mass in the last transfer: their number density is low or
  // high by the volume they gained or lost, not by compression.
  std::span<const std::uint8_t> growing() const { return growing_; }

  // Phase make_vapour_particles over the neighbour list `nl` (at r^n, enough to find the nearest
  // vapour particle), Δr₀ = spacing. Returns true when the set changed: `origin()` then maps the
  // new indices to the old (new[k] = old[origin[k]]) for the solver's other per-particle arrays.
  bool make_vapour_particles(ParticleSet& ps, const NeighbourList& nl, const Periodicity& periodicity,
                             const InterfaceNormals& normals, double spacing);
  std::span<const std::size_t> origin() const { return origin_; }
  std::size_t created() const { return created_; }
  std::size_t removed() const { return removed_; }

 private:
  // The temperature of a vapour particle whose sensible heat is e J/kg, "iapws" (the inverse of
  // sensible_heat_J_kg).
  double temperature_of(double e) const { return water::vapour_temperature_at_enthalpy(e + h_sat_); }
  // Adds dm (> 0 or < 0) of the other phase's mass at T_sat to particle i, keeping its sensible
  // heat m e and its density: its area follows its mass.
  void exchange_mass(ParticleSet& ps, std::size_t i, double dm) const;

  bool enabled_;
  bool vapour_enthalpy_;  // VapourProperties::iapws
  double t_sat_, h_fg_, kernel_ratio_;
  double h_sat_;          // H(T_sat) of the vapour table, J/kg (0 at 1 atm's T_sat)
  std::vector<double> source_, dm_;
  std::vector<std::uint8_t> growing_, dead_, split_;
  std::vector<std::size_t> origin_;
  std::vector<AddedPoint> new_;
  std::size_t created_ = 0, removed_ = 0;
};

}  // namespace boilcht::fluid

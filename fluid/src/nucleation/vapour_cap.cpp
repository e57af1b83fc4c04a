// FluidSolver::place_vapour_cap: a nucleation site's seed bubble (issue #24). The cap stands for
// the vapour nucleus grown in a wall cavity below the particle resolution: its vapour and latent
// heat enter from outside the resolved fluid, and the liquid it displaces leaves, both booked in
// NucleationLedger so the mass and energy balances close with a nucleation term.
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

std::size_t FluidSolver::place_vapour_cap(const WallCap& cap) {
  Impl& m = *impl_;
  if (!m.evaporation.enabled())
    throw ConfigError("fluid: a nucleation site's vapour cap needs [fluid.phase_change] enabled = true");
  ParticleSet& ps = m.ps;
  const double wall_y = m.cfg.domain.y_min;
  const double period = m.cfg.periodic_x ? m.periodicity.length : 0.0;
  const double t_sat = m.evaporation.saturation_temperature_K(), h_fg = m.evaporation.latent_heat_J_kg();
  std::vector<std::size_t> turned;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::fluid || ps.phase[i] != Phase::liquid) continue;
    if (!in_wall_cap(cap, wall_y, period, ps.x[i], ps.y[i])) continue;
    const double liquid_mass = ps.mass[i];
    const double before = liquid_mass * m.evaporation.sensible_heat_J_kg(ps, i);
    ps.set_phase(i, Phase::vapour, m.cfg.vapour);
    ps.temperature[i] = t_sat;
    const double after = ps.mass[i] * (m.evaporation.sensible_heat_J_kg(ps, i) + h_fg);
    m.nucleation.vapour_inserted_kg_m += ps.mass[i];
    m.nucleation.liquid_removed_kg_m += liquid_mass;
    m.nucleation.enthalpy_J_m += after - before;
    turned.push_back(i);
  }
  if (turned.empty()) return 0;
  // The new interface has no last-step flux for the phase-change time-step limit: bound it from
  // the liquid within three spacings of the cap, ṁ″ = k_l (T_l − T_sat) / (θ_min Δr) / h_fg with
  // the nearest the interface may come to a particle (kInterfaceFractionMin, interface_geometry.hpp);
  // without it a subcooled rim condenses a vapour particle whole in the first step (the
  // rapid-transient scene did at 21.3 ms, and so did an estimate over half a spacing).
  const double centre_y = wall_y + cap.radius_m * std::cos(cap.contact_angle_deg * std::numbers::pi / 180.0);
  const double reach = cap.radius_m + 3.0 * m.cfg.spacing_m;
  double strongest = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::fluid || ps.phase[i] != Phase::liquid) continue;
    if (std::hypot(wall_distance_x(ps.x[i], cap.x_m, period), ps.y[i] - centre_y) > reach) continue;
    const double flux = ps.conductivity[i] * (ps.temperature[i] - t_sat) / (kInterfaceFractionMin * ps.spacing[i]) / h_fg;
    if (std::abs(flux) > std::abs(strongest)) strongest = flux;
  }
  for (std::size_t i : turned) ps.mass_flux[i] = strongest;
  m.nucleation.caps += 1.0;
  m.jump_phase = ps.phase;
  m.find_phases();  // the capillary and phase-change limits of the next stable_step() see the vapour
  m.detect_interface();
  return turned.size();
}

const NucleationLedger& FluidSolver::nucleation() const { return impl_->nucleation; }

}  // namespace boilcht::fluid

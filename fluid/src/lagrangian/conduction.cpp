// FluidSolver, liquid conduction: T^{n+1} from the pair heat flows, and the heat each solid
// particle gives.
#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// ---- Phase: conduction, T^{n+1} = T^n + Δt/(ρ c_p V_i) Σ_j k_ij ½(V_i N_i + V_j N_j)(T_j − T_i) w_ij
// (harmonic-mean k_ij; solid particles at a prescribed temperature take part, adiabatic ones
// do not). The heat entering from each solid particle is the sum of the same pair terms.
// A solid particle shows the fluid particle the mirrored temperature T_w − m (T_i − T_w) (the
// same Morris mirror as the no-slip velocity), so the flux is that of a Dirichlet wall at the
// wall surface; the heat is booked with exactly these pair terms. The mirror stands for the
// fluid's own continuation, so a solid takes the fluid particle's conductivity (with the liquid's
// at the walls, steady conduction across a vapour film read 1.257 / 1.114 / 1.054 times
// k_v ΔT/H at 4 / 8 / 16 Δr: test_wall_conduction).
double FluidSolver::Impl::pair_heat_rate(std::size_t i_fluid, std::size_t j, double w) const {
  const double ti = ps.temperature[i_fluid];
  double tj = ps.temperature[j];
  const double ki = ps.conductivity[i_fluid];
  double kj = ps.conductivity[j];
  if (ps.kind[j] != Kind::fluid) {
    tj -= mirror_ratio(i_fluid, j) * (ti - tj);
    kj = ki;
  }
  return harmonic(ki, kj) * 0.5 * (heat_norm[i_fluid] + heat_norm[j]) * (tj - ti) * w;
}

bool FluidSolver::Impl::conducts(std::size_t j) const {
  return ps.kind[j] == Kind::fluid || ps.wall_thermal[j] == WallThermal::temperature;
}

// Every fluid particle and every wall at a prescribed temperature at the same T (a dam break
// without heater): every pair term is an exact 0 (T_j − T_i = 0, and the mirror T_w − m·0 = T_w),
// so T^{n+1} = T^n + 0 and the wall heat gains +0: the phase would change nothing, bit for bit.
bool FluidSolver::Impl::isothermal() const {
  const std::size_t n = ps.size();
  std::size_t k = 0;
  while (k < n && !conducts(k)) ++k;
  for (std::size_t i = k; i < n; ++i)
    if (conducts(i) && ps.temperature[i] != ps.temperature[k]) return false;  // NaN: never equal
  return true;
}

void FluidSolver::Impl::conduct_heat(double dt) {
  const double t0 = now();
  if (isothermal()) {
    stats.t_operators += now() - t0;
    return;
  }
  const Cloud c = cloud(lap_pairs);  // r^n, as the number density
  const std::size_t n = ps.size();
  auto include = [&](std::size_t j) { return conducts(j); };
  // du is scratch for the new temperature.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    double q = 0.0;
    for_each_pair(c, k_lap, i, include, [&](const Pair& p) { q += pair_heat_rate(i, p.j, p.w); });
    const double cap = ps.density[i] * ps.specific_heat[i] * ps.spacing[i] * ps.spacing[i];
    du[i] = ps.temperature[i] + dt * q / cap;
  }
  // Solid side of the same pair flows (exact accounting, one writer per solid particle).
  auto fluid_only = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j) {
    if (ps.kind[j] == Kind::fluid || ps.wall_thermal[j] != WallThermal::temperature) continue;
    double q = 0.0;
    for_each_pair(c, k_lap, j, fluid_only, [&](const Pair& p) { q += pair_heat_rate(p.j, j, p.w); });
    wall_heat[j] += dt * q;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::fluid) ps.temperature[i] = du[i];
  stats.t_operators += now() - t0;
}

}  // namespace boilcht::fluid

// The conduction phase (lagrangian/conduction.hpp).
#include "lagrangian/conduction.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "boilcht/fluid/fluid.hpp"
#include "particles/wall_mirror.hpp"
#include "properties/vapour_properties.hpp"

namespace boilcht::fluid {

namespace {

bool conducts(const ParticleSet& ps, std::size_t j) {
  return ps.kind[j] == Kind::fluid || ps.wall_thermal[j] == WallThermal::temperature;
}

// Heat rate from j into fluid particle i, W/m. The mirror stands for the fluid's own
// continuation, so a solid takes the fluid particle's conductivity (test_wall_conduction). A
// vapour whose k follows T (vapour_wall_k: its k at each held solid's T; empty otherwise) takes the
// wall's k at the wall and the arithmetic mean along its own smooth k(T), k at the pair's middle
// to second order; the harmonic mean (a series resistance) stays where k jumps, across the phases.
// On the steam film of test_vapour_properties (4 rows, 300 K) the fluid's own k at the wall put the
// first row 7.2 K off the exact profile, and the harmonic mean read the flux 1.6 % low.
double pair_heat_rate(const ParticleSet& ps, const Periodicity& per, std::span<const double> heat_norm,
                      std::span<const double> vapour_wall_k, std::size_t i, std::size_t j, double w) {
  const double ti = ps.temperature[i];
  double tj = ps.temperature[j];
  const double ki = ps.conductivity[i];
  double kj = ps.conductivity[j];
  const bool follows = !vapour_wall_k.empty() && ps.phase[i] == Phase::vapour;
  const bool solid = ps.kind[j] != Kind::fluid;
  if (solid) {
    tj -= wall_mirror_ratio(ps, per, i, j) * (ti - tj);
    kj = follows ? vapour_wall_k[j] : ki;
  }
  const double kij = follows && (solid || ps.phase[j] == Phase::vapour) ? 0.5 * (ki + kj) : harmonic_mean(ki, kj);
  return kij * 0.5 * (heat_norm[i] + heat_norm[j]) * (tj - ti) * w;
}

// Every conducting particle at the same T (a dam break without heater), and that T the
// interface's if one is held: every pair term is an exact 0, so the phase would change nothing,
// bit for bit; it is skipped.
bool isothermal(const ParticleSet& ps, const double* interface_T) {
  const std::size_t n = ps.size();
  std::size_t k = 0;
  while (k < n && !conducts(ps, k)) ++k;
  for (std::size_t i = k; i < n; ++i)
    if (conducts(ps, i) && ps.temperature[i] != ps.temperature[k]) return false;  // NaN: never equal
  return !interface_T || k == n || ps.temperature[k] == *interface_T;
}

}  // namespace

void Conduction::step(ParticleSet& ps, const Cloud& lap, double k_lap, std::span<const double> heat_norm,
                      std::span<double> wall_heat, double dt, const InterfaceCondition& interface, double time_s) {
  const InterfaceNormals* normals = interface.normals;
  const double t_sat = interface.saturation_temperature_K;
  if (isothermal(ps, normals ? &t_sat : nullptr)) return;
  const std::size_t n = ps.size();
  t_new_.resize(n);
  const Periodicity& per = lap.periodicity;
  // A held wall hotter than the table's end conducts with k(800 K) until the vapour beside it
  // passes 800 K and stops the run below.
  wall_vapour_k_.clear();
  if (vapour_enthalpy_) {
    wall_vapour_k_.assign(n, 0.0);
    const double t_max = water::vapour_table_range().max_K;
    for (std::size_t j = 0; j < n; ++j)
      if (ps.kind[j] != Kind::fluid && ps.wall_thermal[j] == WallThermal::temperature)
        wall_vapour_k_[j] = water::vapour_at(std::min(ps.temperature[j], t_max)).conductivity_W_mK;
  }
  const std::span<const double> wall_k = wall_vapour_k_;
  auto include = [&](std::size_t j) { return conducts(ps, j); };
  std::ptrdiff_t beyond = -1;  // a vapour particle that would leave the steam table
#pragma omp parallel for schedule(static) reduction(max : beyond)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    double q = 0.0, a = 0.0;  // a: Σ of the interface coefficients
    for_each_pair(lap, k_lap, i, include, [&](const Pair& p) {
      if (normals && across_interface(ps, i, p.j)) a += interface_coefficient(ps, *normals, heat_norm, i, p);
      else q += pair_heat_rate(ps, per, heat_norm, wall_k, i, p.j, p.w);
    });
    if (vapour_enthalpy_ && ps.phase[i] == Phase::vapour) {
      const double m = ps.mass[i];
      t_new_[i] = vapour_temperature_after(ps.temperature[i], dt * q / m, dt * a / m, t_sat);
      if (std::isnan(t_new_[i])) beyond = std::max(beyond, static_cast<std::ptrdiff_t>(i));
      continue;
    }
    const double cap = ps.density[i] * ps.specific_heat[i] * ps.spacing[i] * ps.spacing[i];
    t_new_[i] = a > 0.0 ? (ps.temperature[i] + dt * (q + a * t_sat) / cap) / (1.0 + dt * a / cap)
                        : ps.temperature[i] + dt * q / cap;
  }
  if (beyond >= 0) {
    const auto b = static_cast<std::size_t>(beyond);
    throw FluidFailure(fmt::format("a vapour particle at {:g} K would pass {:g} K, the end of the steam table of "
                                   "[fluid.vapour] properties = \"iapws\"",
                                   ps.temperature[b], water::vapour_table_range().max_K),
                       beyond, ps.x[b], ps.y[b], time_s);
  }
  // Solid side of the same pair flows (exact accounting, one writer per solid particle).
  auto fluid_only = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j) {
    if (ps.kind[j] == Kind::fluid || ps.wall_thermal[j] != WallThermal::temperature) continue;
    double q = 0.0;
    for_each_pair(lap, k_lap, j, fluid_only, [&](const Pair& p) { q += pair_heat_rate(ps, per, heat_norm, wall_k, p.j, j, p.w); });
    wall_heat[j] += dt * q;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::fluid) ps.temperature[i] = t_new_[i];
}

}  // namespace boilcht::fluid

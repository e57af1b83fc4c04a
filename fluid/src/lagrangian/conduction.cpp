// The conduction phase (lagrangian/conduction.hpp).
#include "lagrangian/conduction.hpp"

#include "particles/wall_mirror.hpp"

namespace boilcht::fluid {

namespace {

bool conducts(const ParticleSet& ps, std::size_t j) {
  return ps.kind[j] == Kind::fluid || ps.wall_thermal[j] == WallThermal::temperature;
}

// Heat rate from j into fluid particle i, W/m. The mirror stands for the fluid's own
// continuation, so a solid takes the fluid particle's conductivity (test_wall_conduction).
double pair_heat_rate(const ParticleSet& ps, const Periodicity& per, std::span<const double> heat_norm,
                      std::size_t i, std::size_t j, double w) {
  const double ti = ps.temperature[i];
  double tj = ps.temperature[j];
  const double ki = ps.conductivity[i];
  double kj = ps.conductivity[j];
  if (ps.kind[j] != Kind::fluid) {
    tj -= wall_mirror_ratio(ps, per, i, j) * (ti - tj);
    kj = ki;
  }
  return harmonic_mean(ki, kj) * 0.5 * (heat_norm[i] + heat_norm[j]) * (tj - ti) * w;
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
                      std::span<double> wall_heat, double dt, const InterfaceCondition& interface) {
  const InterfaceNormals* normals = interface.normals;
  const double t_sat = interface.saturation_temperature_K;
  if (isothermal(ps, normals ? &t_sat : nullptr)) return;
  const std::size_t n = ps.size();
  t_new_.resize(n);
  const Periodicity& per = lap.periodicity;
  auto include = [&](std::size_t j) { return conducts(ps, j); };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    double q = 0.0, a = 0.0;  // a: Σ of the interface coefficients
    for_each_pair(lap, k_lap, i, include, [&](const Pair& p) {
      if (normals && across_interface(ps, i, p.j)) a += interface_coefficient(ps, *normals, heat_norm, i, p);
      else q += pair_heat_rate(ps, per, heat_norm, i, p.j, p.w);
    });
    const double cap = ps.density[i] * ps.specific_heat[i] * ps.spacing[i] * ps.spacing[i];
    t_new_[i] = a > 0.0 ? (ps.temperature[i] + dt * (q + a * t_sat) / cap) / (1.0 + dt * a / cap)
                        : ps.temperature[i] + dt * q / cap;
  }
  // Solid side of the same pair flows (exact accounting, one writer per solid particle).
  auto fluid_only = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j) {
    if (ps.kind[j] == Kind::fluid || ps.wall_thermal[j] != WallThermal::temperature) continue;
    double q = 0.0;
    for_each_pair(lap, k_lap, j, fluid_only, [&](const Pair& p) { q += pair_heat_rate(ps, per, heat_norm, p.j, j, p.w); });
    wall_heat[j] += dt * q;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::fluid) ps.temperature[i] = t_new_[i];
}

}  // namespace boilcht::fluid

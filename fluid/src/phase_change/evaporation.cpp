// Evaporation and condensation (phase_change/evaporation.hpp).
#include "phase_change/evaporation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>


namespace boilcht::fluid {

Evaporation::Evaporation(const FluidConfig& c)
    : enabled_(c.phase_change.enabled), vapour_enthalpy_(c.vapour_properties == VapourProperties::iapws),
      t_sat_(c.phase_change.saturation_temperature_K), h_fg_(c.phase_change.latent_heat_J_kg),
      kernel_ratio_(std::max(c.re_number_density, c.re_laplacian)),
      h_sat_(vapour_enthalpy_ ? water::vapour_sensible_enthalpy(t_sat_) : 0.0) {}

void Evaporation::exchange_mass(ParticleSet& ps, std::size_t i, double dm) const {
  const double m = ps.mass[i];
  if (vapour_enthalpy_ && ps.phase[i] == Phase::vapour)
    ps.temperature[i] = temperature_of(sensible_heat_J_kg(ps, i) * (m / (m + dm)));
  else
    ps.temperature[i] = t_sat_ + (ps.temperature[i] - t_sat_) * (m / (m + dm));
  ps.mass[i] = m + dm;
  ps.spacing[i] = std::sqrt(ps.mass[i] / ps.density[i]);
  ps.effective_radius[i] = kernel_ratio_ * ps.spacing[i];
}

double Evaporation::transfer(ParticleSet& ps, const Cloud& lap, double k_lap, std::span<const double> heat_norm,
                             const InterfaceNormals& normals, double dt, double time_s) {
  const std::size_t n = ps.size();
  source_.assign(n, 0.0);
  dm_.assign(n, 0.0);
  growing_.assign(n, 0);
  std::fill(ps.mass_flux.begin(), ps.mass_flux.end(), 0.0);
  auto fluid = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
  // Each pair across the interface has one liquid end: summed there, no pair twice.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!normals.near[i] || ps.phase[i] != Phase::liquid) continue;
    double q = 0.0;
    for_each_pair(lap, k_lap, i, fluid, [&](const Pair& p) {
      if (ps.phase[p.j] == Phase::liquid) return;
      const Pair back{i, -p.dx, -p.dy, p.r2, p.w};
      q += interface_coefficient(ps, normals, heat_norm, i, p) * (ps.temperature[i] - t_sat_) +
           interface_coefficient(ps, normals, heat_norm, p.j, back) * (ps.temperature[p.j] - t_sat_);
    });
    dm_[i] = q * dt / h_fg_;
  }
  double net = 0.0;
  for (std::size_t i = 0; i < n; ++i) {  // serial: fronts are shared
    if (ps.phase[i] != Phase::liquid || normals.front[i] < 0 || dm_[i] == 0.0) continue;
    const auto r = static_cast<std::size_t>(normals.front[i]);
    const double dm = dm_[i];
    if (!(ps.mass[i] - dm > 0.0) || !(ps.mass[r] + dm > 0.0))
      throw FluidFailure("phase change: a particle would change phase whole in one step (reduce the time step)",
                         static_cast<std::ptrdiff_t>(i), ps.x[i], ps.y[i], time_s);
    source_[i] -= dm / (ps.mass[i] * dt);  // dV/V = dm/m at the particle's density
    source_[r] += dm / (ps.mass[r] * dt);
    exchange_mass(ps, i, -dm);
    exchange_mass(ps, r, dm);
    ps.mass_flux[i] = dm / (dt * ps.spacing[i]);  // per unit of the liquid particle's share of the interface
    growing_[i] = growing_[r] = 1;
    net += dm;
  }
  return net;
}

bool Evaporation::make_vapour_particles(ParticleSet& ps, const NeighbourList& nl, const Periodicity& per,
                                        const InterfaceNormals& normals, double spacing) {
  const std::size_t n = ps.size();
  created_ = removed_ = 0;
  new_.clear();
  dead_.assign(n, 0);
  const double area0 = spacing * spacing;
  const auto area = [&](std::size_t i) { return ps.mass[i] / ps.density[i]; };
  const auto grown = [&](std::size_t i, double ratio) {
    return ps.kind[i] == Kind::fluid && ps.phase[i] == Phase::vapour && normals.near[i] && area(i) >= ratio * area0;
  };
  // A front that splits splits together: the vapour neighbours within 1.5 Δr₀ of a particle at
  // twice the lattice area split with it from 1.5 times (a front split column by column left a
  // staggered front; measured in cases/README.md).
  split_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!grown(i, 2.0)) continue;
    split_[i] = 1;
    for (const auto jj : nl.of(i)) {
      const auto j = static_cast<std::size_t>(jj);
      const double dx = per.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i];
      if (dx * dx + dy * dy < 2.25 * area0 && grown(j, 1.5)) split_[j] = 1;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid || ps.phase[i] != Phase::vapour || dead_[i]) continue;
    if (split_[i]) {
      // Two halves, a quarter of its height A/Δr₀ either side of its centre along the normal: the
      // volume source grew its cell towards the liquid, and the pressure equation kept the
      // particle at the cell's centre.
      const double h = 0.25 * area(i) / spacing;
      const double hx = h * normals.nx[i], hy = h * normals.ny[i];
      new_.push_back({i, per.wrap(ps.x[i] + hx), ps.y[i] + hy});
      ps.x[i] = per.wrap(ps.x[i] - hx);
      ps.y[i] -= hy;
      ps.mass[i] *= 0.5;
      ps.spacing[i] = std::sqrt(ps.mass[i] / ps.density[i]);
      ps.effective_radius[i] = kernel_ratio_ * ps.spacing[i];
    } else if (area(i) < 0.5 * area0) {
      // Condensed to half a particle: merged into the nearest vapour particle (mass, momentum, heat).
      double nearest = std::numeric_limits<double>::infinity();
      std::ptrdiff_t to = -1;
      for (const auto jj : nl.of(i)) {
        const auto j = static_cast<std::size_t>(jj);
        if (j == i || dead_[j] || ps.kind[j] != Kind::fluid || ps.phase[j] != Phase::vapour) continue;
        const double dx = per.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i], r2 = dx * dx + dy * dy;
        if (r2 < nearest) {
          nearest = r2;
          to = static_cast<std::ptrdiff_t>(j);
        }
      }
      if (to < 0) continue;  // the last vapour particle of its bubble stays until it is gone
      const auto j = static_cast<std::size_t>(to);
      const double mi = ps.mass[i], mj = ps.mass[j], m = mi + mj;
      ps.u[j] = (mi * ps.u[i] + mj * ps.u[j]) / m;
      ps.v[j] = (mi * ps.v[i] + mj * ps.v[j]) / m;
      ps.temperature[j] =
          vapour_enthalpy_ ? temperature_of((mi * sensible_heat_J_kg(ps, i) + mj * sensible_heat_J_kg(ps, j)) / m)
                           : (mi * ps.specific_heat[i] * ps.temperature[i] + mj * ps.specific_heat[j] * ps.temperature[j]) /
                                 (m * ps.specific_heat[j]);
      ps.mass[j] = m;
      ps.spacing[j] = std::sqrt(m / ps.density[j]);
      ps.effective_radius[j] = kernel_ratio_ * ps.spacing[j];
      dead_[i] = 1;
      ++removed_;
    }
  }
  created_ = new_.size();
  if (created_ == 0 && removed_ == 0) return false;
  repopulate(ps, dead_, new_, origin_);
  for (std::size_t k = origin_.size() - new_.size(); k < origin_.size(); ++k) ps.mass_flux[k] = 0.0;
  return true;
}

}  // namespace boilcht::fluid

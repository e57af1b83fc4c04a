#include "boilcht/coupling/wall_exchanger.hpp"

#include <boilcht/fluid/fluid.hpp>
#include <boilcht/heater/heater.hpp>

#include <algorithm>
#include <stdexcept>

namespace boilcht::coupling {

namespace {

std::vector<std::size_t> coupled_particles(const fluid::FluidSolver& fluid) {
  const fluid::ParticleSet& p = fluid.particles();
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] != fluid::Kind::fluid && p.side[k] == fluid::Side::bottom &&
        p.wall_thermal[k] == fluid::WallThermal::temperature) {
      out.push_back(k);
    }
  }
  if (out.empty()) throw MappingError("wall exchanger: the fluid has no bottom wall at a set temperature to couple");
  return out;
}

InterfaceMapping build_mapping(const heater::HeaterSolver& heater, const fluid::FluidSolver& fluid,
                               const std::vector<std::size_t>& particles) {
  const fluid::ParticleSet& p = fluid.particles();
  const std::vector<double>& faces = heater.mesh().x_faces_m;
  std::vector<double> x, width;
  for (const std::size_t k : particles) {
    // A corner particle beyond an end of the heater is assigned to the end cell, whole.
    const double half = 0.5 * p.spacing[k];
    x.push_back(std::clamp(p.x[k], faces.front() + half, faces.back() - half));
    width.push_back(p.spacing[k]);
  }
  return InterfaceMapping(faces, x, width, heater.config().periodic_sides);
}

std::vector<double> widths(const heater::HeaterSolver& heater) {
  const std::vector<double>& f = heater.mesh().x_faces_m;
  std::vector<double> w;
  for (std::size_t i = 0; i + 1 < f.size(); ++i) w.push_back(f[i + 1] - f[i]);
  return w;
}

}  // namespace

WallExchanger::WallExchanger(const heater::HeaterSolver& heater, const fluid::FluidSolver& fluid)
    : particles_(coupled_particles(fluid)),
      cell_widths_(widths(heater)),
      mapping_(build_mapping(heater, fluid, particles_)) {}

void WallExchanger::send_wall_temperature(const std::vector<double>& face_temperature_K,
                                          fluid::FluidSolver& fluid) const {
  std::vector<double> at_particles(particles_.size());
  mapping_.to_points(face_temperature_K, at_particles);
  for (std::size_t k = 0; k < particles_.size(); ++k) fluid.set_wall_temperature(particles_[k], at_particles[k]);
}

std::vector<double> WallExchanger::heat_to_heater(const fluid::FluidSolver& fluid) const {
  const auto heat = fluid.wall_heat_J_m();
  std::vector<double> per_particle(particles_.size());
  for (std::size_t k = 0; k < particles_.size(); ++k) per_particle[k] = heat[particles_[k]];
  std::vector<double> per_cell(mapping_.cells());
  mapping_.to_cells(per_particle, per_cell);
  return per_cell;
}

double WallExchanger::heat_from_particles(const fluid::FluidSolver& fluid) const {
  const auto heat = fluid.wall_heat_J_m();
  double sum = 0.0;
  for (const std::size_t k : particles_) sum += heat[k];
  return sum;
}

}  // namespace boilcht::coupling

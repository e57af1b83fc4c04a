// boilcht fluid: the particle set, stored as a structure of arrays (one std::vector per field,
// all of the same length). Every particle of the cloud is here: fluid particles, the wall layer
// that takes part in the pressure equation, and the dummy layers behind it that only complete
// the kernel support. Units are SI, 2-D (per metre of depth).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "boilcht/fluid/water_properties.hpp"

namespace boilcht::fluid {

// Role of a particle (interface.md: kind 0 fluid, 1 wall, 2 dummy).
enum class Kind : std::uint8_t { fluid = 0, wall = 1, dummy = 2 };

// Phase of a particle (interface.md: phase 0 liquid, 1 vapour). Single-phase core: liquid only.
enum class Phase : std::uint8_t { liquid = 0, vapour = 1 };

// Thermal condition carried by a wall or dummy particle.
enum class WallThermal : std::uint8_t { adiabatic = 0, temperature = 1 };

// Which side of the tank a solid particle belongs to (none for fluid particles).
enum class Side : std::uint8_t { none = 0, bottom = 1, top = 2, left = 3, right = 4 };

struct ParticleSet {
  std::vector<double> x, y;                  // position, m
  std::vector<double> u, v;                  // velocity, m/s
  std::vector<double> pressure;              // Pa (gauge; 0 on the free surface)
  std::vector<double> temperature;           // K
  std::vector<double> density;               // kg/m^3
  // kg/m (2-D, per metre of depth): ρ_i Δr_i² when set; split and merged exactly by the point
  // population, so Σ m_i over the fluid is conserved to round-off.
  std::vector<double> mass;
  std::vector<double> viscosity;             // dynamic, Pa s
  std::vector<double> conductivity;          // W/(m K)
  std::vector<double> specific_heat;         // J/(kg K)
  std::vector<double> sound_speed;           // m/s, for the compressibility term of the PPE
  std::vector<Phase> phase;
  std::vector<Kind> kind;
  std::vector<double> spacing;               // Δr_i, m (area of the particle in 2-D = Δr_i²)
  std::vector<double> effective_radius;      // r_e,i = (largest kernel ratio) · Δr_i, m
  std::vector<double> number_density;        // n_i of eq. 7 (number-density kernel radius)
  std::vector<std::uint8_t> free_surface;    // 1 where P = 0 is imposed
  std::vector<std::uint8_t> interface;       // 1 on a fluid particle with a neighbour of the other phase
  std::vector<double> curvature;             // κ of the liquid–vapour interface, 1/m (0 off its band)
  // Solid (wall and dummy) particles only; neutral values on fluid particles.
  std::vector<Side> side;
  std::vector<WallThermal> wall_thermal;
  std::vector<double> wall_normal_x, wall_normal_y;  // unit normal into the fluid (0 at corners)
  std::vector<double> wall_depth;            // distance behind the wall surface, m (>0)
  std::vector<double> wall_u, wall_v;        // wall velocity (tangential motion, e.g. Couette)

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Gives particle i the phase and the properties that go with it; its mass becomes ρ Δr_i²
  // (the particle keeps its area). Phase change and set-up call it; nothing else writes phase.
  void set_phase(std::size_t i, Phase phase, const PhaseProperties& properties);
  // f(array) for every per-particle array above (resize, re-indexing after point insertion and
  // merging, point_population.hpp): a field added to the set must be listed here.
  template <class F>
  void for_each_array(F&& f) {
    f(x), f(y), f(u), f(v), f(pressure), f(temperature), f(density), f(mass), f(viscosity), f(conductivity);
    f(specific_heat), f(sound_speed), f(phase), f(kind), f(spacing), f(effective_radius);
    f(number_density), f(free_surface), f(interface), f(curvature), f(side), f(wall_thermal);
    f(wall_normal_x), f(wall_normal_y), f(wall_depth), f(wall_u), f(wall_v);
  }
};

// The largest speed |u| over the fluid particles (walls and dummies left out), m/s.
inline double largest_fluid_speed(const ParticleSet& p) {
  double umax = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) umax = std::max(umax, std::hypot(p.u[i], p.v[i]));
  return umax;
}

}  // namespace boilcht::fluid

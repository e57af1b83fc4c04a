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

// How the point population (ale/point_population.hpp) gives a field to the point that merges two
// (a survives, b is absorbed); a split point's two children take every field of their parent but
// those with their own rule.
enum class Blend : std::uint8_t {
  keep_first,  // the survivor's value (properties of the phase, solid data, n_i recomputed anyway)
  mass_mean,   // (m_a f_a + m_b f_b)/(m_a + m_b): momentum and pressure-like fields
  either,      // a | b of a flag
  own_rule,    // position (centre of mass), spacing and mass (Σ m), temperature (Σ m c_p T)
};

struct FieldInfo {
  const char* name;   // the frame array's name (interface.md) or the field's, with its unit suffix
  const char* unit;
  bool in_frames;     // written as a point array of its own name to every fluid frame
  Blend blend;
};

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
  // Phase change (fluid/src/phase_change/): the interfacial mass flux through this particle's
  // share of the interface, kg/(m² s), > 0 evaporating.
  std::vector<double> mass_flux;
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
  // The one registry of per-particle fields: f(field, array) for every array above, in this order,
  // with its name, unit and rules (FieldInfo). resize, the point population's re-indexing and
  // blending, checkpoints and the frame writer all go through it, so a field is added here only.
  template <class F>
  void for_each_field(F&& f) {
    for_each_field_of(*this, f);
  }
  template <class F>
  void for_each_field(F&& f) const {
    for_each_field_of(*this, f);
  }
  template <class F>
  void for_each_array(F&& f) {
    for_each_field([&](const FieldInfo&, auto& a) { f(a); });
  }

 private:
  template <class Set, class F>
  static void for_each_field_of(Set& s, F& f) {
    using B = Blend;
    f(FieldInfo{"x", "m", false, B::own_rule}, s.x);
    f(FieldInfo{"y", "m", false, B::own_rule}, s.y);
    f(FieldInfo{"u", "m/s", false, B::mass_mean}, s.u);  // framed as velocity_m_s
    f(FieldInfo{"v", "m/s", false, B::mass_mean}, s.v);
    f(FieldInfo{"pressure_Pa", "Pa", true, B::mass_mean}, s.pressure);
    f(FieldInfo{"temperature_K", "K", true, B::own_rule}, s.temperature);  // heat-weighted
    f(FieldInfo{"density_kg_m3", "kg/m^3", true, B::keep_first}, s.density);
    f(FieldInfo{"mass_kg_m", "kg/m", false, B::own_rule}, s.mass);  // summed / halved
    f(FieldInfo{"viscosity_Pa_s", "Pa s", false, B::keep_first}, s.viscosity);
    f(FieldInfo{"conductivity_W_mK", "W/(m K)", false, B::keep_first}, s.conductivity);
    f(FieldInfo{"specific_heat_J_kgK", "J/(kg K)", false, B::keep_first}, s.specific_heat);
    f(FieldInfo{"sound_speed_m_s", "m/s", false, B::keep_first}, s.sound_speed);
    f(FieldInfo{"phase", "", true, B::keep_first}, s.phase);
    f(FieldInfo{"kind", "", true, B::keep_first}, s.kind);
    f(FieldInfo{"spacing_m", "m", true, B::own_rule}, s.spacing);
    f(FieldInfo{"effective_radius_m", "m", false, B::own_rule}, s.effective_radius);
    f(FieldInfo{"number_density", "", true, B::keep_first}, s.number_density);
    f(FieldInfo{"free_surface", "", true, B::either}, s.free_surface);
    f(FieldInfo{"interface", "", true, B::either}, s.interface);
    f(FieldInfo{"curvature_1_m", "1/m", true, B::mass_mean}, s.curvature);
    f(FieldInfo{"mass_flux_kg_m2s", "kg/(m^2 s)", true, B::mass_mean}, s.mass_flux);
    f(FieldInfo{"side", "", false, B::keep_first}, s.side);
    f(FieldInfo{"wall_thermal", "", false, B::keep_first}, s.wall_thermal);
    f(FieldInfo{"wall_normal_x", "", false, B::keep_first}, s.wall_normal_x);
    f(FieldInfo{"wall_normal_y", "", false, B::keep_first}, s.wall_normal_y);
    f(FieldInfo{"wall_depth_m", "m", false, B::keep_first}, s.wall_depth);
    f(FieldInfo{"wall_u_m_s", "m/s", false, B::keep_first}, s.wall_u);
    f(FieldInfo{"wall_v_m_s", "m/s", false, B::keep_first}, s.wall_v);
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

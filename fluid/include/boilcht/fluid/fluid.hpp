// boilcht fluid: semi-implicit MPS (Koshizuka & Oka 1996) with the kernel and particle interaction
// models of the MPS-MAFL seed (method.md §§2–3, 6–7), two phases with surface tension, and the
// MAFL re-configuration and convection phases: explicit viscosity and gravity, implicit pressure
// Poisson equation with a compressibility term, pressure-gradient correction, wall + dummy
// particle layers, free surface at P = 0, conduction with exact pair-flux accounting of the heat
// that enters through the walls.
// Knows nothing of the heater: a coupling layer drives it through set_wall_temperature() /
// wall_heat_J_m() and the driver through max_dt() / step().
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "boilcht/fluid/fluid_config.hpp"
#include "boilcht/fluid/particles.hpp"
#include "boilcht/fluid/wall_bubbles.hpp"

namespace boilcht::fluid {

// A configuration the fluid solver cannot run (the scene loader should have caught it first).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run cannot continue: a non-finite value, a particle that left the domain, or a pressure
// solve that did not converge. what() says what, where and when; the accessors repeat it.
class FluidFailure : public std::runtime_error {
 public:
  FluidFailure(const std::string& what, std::ptrdiff_t particle, double x_m, double y_m,
               double time_s);
  std::ptrdiff_t particle() const { return particle_; }  // -1 when not tied to a particle
  double x_m() const { return x_; }
  double y_m() const { return y_; }
  double time_s() const { return time_; }

 private:
  std::ptrdiff_t particle_;
  double x_, y_, time_;
};


// Statistics of the last step.
struct StepStats {
  double dt_s = 0.0;
  int pressure_iterations = 0;
  double pressure_residual = 0.0;
  std::size_t pressure_unknowns = 0;  // rows solved for (off the free surface; its P = 0 rows are identities)
  std::size_t free_surface_particles = 0;
  bool neighbours_refreshed = false;  // re-searched after the predictor (large displacement)
  // Wall-clock seconds of the phases.
  double t_neighbours = 0.0, t_operators = 0.0, t_assembly = 0.0, t_solve = 0.0;
  // MPS-MAFL phases R (with its neighbour search) and C; 0 in "lagrangian" motion.
  double t_reconfiguration = 0.0, t_convection = 0.0;
  // Convection phase (motion "eulerian" / "ale"; 0 in "lagrangian"): max q = |u^a|Δt/Δr.
  double max_courant = 0.0;
  // Points split / pairs merged in this step: by the re-configuration phase ("ale") and by phase
  // change (a grown vapour particle split, a condensed one merged into its neighbour); else 0.
  std::size_t particles_inserted = 0, particles_merged = 0;
  // Phase change: net mass evaporated in the step (kg/m, < 0 condensing).
  double evaporated_kg_m = 0.0;
};

// Seed bubbles placed at nucleation sites (FluidSolver::place_vapour_cap), cumulative from t = 0.
// A cap turns liquid into vapour at fixed area, so it is a source of its own in the balances:
// fluid mass = initial + vapour_inserted − liquid_removed, and the enthalpy (enthalpy_J_m) gains
// enthalpy_J_m = Σ [h_fg m_v − m_l c_p,l (T_l − T_sat)] over the particles turned.
struct NucleationLedger {
  double vapour_inserted_kg_m = 0.0;
  double liquid_removed_kg_m = 0.0;
  double enthalpy_J_m = 0.0;
  double caps = 0.0;  // caps placed (a count, kept as a double for the checkpoint's plain copy)
};

// Everything FluidSolver::step() reads: the whole particle set (positions, velocities, the
// pressure that warm-starts the solve and enters the compressibility term, temperatures, wall
// temperatures, ...), the time, the wall heat accumulators and the last step's statistics.
// Neighbour lists, number densities and the matrix are rebuilt from it by every step, so a
// restored solver repeats a step bit for bit (same thread count). Plain value: copy freely.
struct FluidCheckpoint {
  ParticleSet particles;
  double time_s = 0.0;
  std::vector<double> wall_heat_J_m;
  StepStats last_step;
  NucleationLedger nucleation;
  // The pressure solver's kept state (an AMG hierarchy with amg_setup_interval > 1, shared, not
  // copied), so that restore() repeats the step bit for bit.
  std::shared_ptr<const void> pressure_solver_state;
};

// The limit that sets the stable step (method.md §7): time_step.max_s, the capillary limit
// (Brackbill et al. 1992), the convective Courant number, the MAFL Courant number, gravity, the
// viscous and thermal diffusion numbers, the interface's travel per step under phase change.
enum class TimeStepLimit { max_step, capillary, convective, mafl_courant, gravity, viscous, thermal, phase_change };
inline constexpr std::size_t kTimeStepLimits = 8;
std::string_view name_of(TimeStepLimit limit);

struct StableStep {
  double dt_s;
  TimeStepLimit limit;
};

class FluidSolver {
 public:
  explicit FluidSolver(const FluidConfig& config);
  ~FluidSolver();
  FluidSolver(const FluidSolver&) = delete;
  FluidSolver& operator=(const FluidSolver&) = delete;
  FluidSolver(FluidSolver&&) noexcept;
  FluidSolver& operator=(FluidSolver&&) noexcept;

  // Largest stable step from the current state (CFL, gravity, viscous and thermal limits).
  double max_dt() const;
  // The same step and the limit that sets it.
  StableStep stable_step() const;
  // Advance by dt (<= max_dt()): neighbours → conduction → predictor → pressure → correction.
  // Throws FluidFailure; the state is then that of the failed step (for a post-mortem frame).
  void step(double dt);

  double time_s() const;
  const ParticleSet& particles() const;
  const StepStats& last_step() const;
  std::size_t fluid_particle_count() const;
  double kinetic_energy_J_m() const;     // Σ ½ ρ Δr² |u|² over fluid particles
  // Σ ρ c_p Δr² T over fluid particles; with phase change enthalpy_J_m() (below), whose changes
  // the wall heat balances.
  double thermal_energy_J_m() const;
  // The vapour phase as a whole (Δr²-weighted): area, centroid, mean velocity (0 without vapour).
  struct PhaseSummary {
    double area_m2 = 0.0, centroid_x_m = 0.0, centroid_y_m = 0.0, mean_u_m_s = 0.0, mean_v_m_s = 0.0;
  };
  PhaseSummary vapour_summary() const;
  double reference_number_density() const;  // n⁰ (number-density radius)

  // Save / roll back the state (implicit coupling iterations: checkpoint, step, compare, restore,
  // step again). restore() accepts a checkpoint of any solver built from the same configuration
  // (same particle count; in "ale" motion, where points are inserted and merged, the same solid
  // particles and any fluid count); throws ConfigError otherwise.
  FluidCheckpoint checkpoint() const;
  void restore(const FluidCheckpoint& checkpoint);

  // Wall heat accounting (coupling hooks). Indices are particle indices; only wall and dummy
  // particles with WallThermal::temperature exchange heat.
  void set_wall_temperature(std::size_t particle, double temperature_K);
  // Heat that has entered the fluid from each solid particle since the last reset, J/m, the
  // exact sum of the pair fluxes used in the conduction update (0 on fluid particles).
  std::span<const double> wall_heat_J_m() const;
  double total_wall_heat_J_m() const;
  void reset_wall_heat();

  // Re-configuration shift r^{n+1} − r^L [m] and convection Courant number q of the last step,
  // per particle (0 on solids, and everywhere in "lagrangian" motion).
  std::span<const double> displacement_x_m() const;
  std::span<const double> displacement_y_m() const;
  std::span<const double> courant() const;
  // Σ m_i over fluid particles, kg/m: the mass that point insertion and
  // merging, evaporation and condensation conserve.
  double fluid_mass_kg_m() const;
  double vapour_mass_kg_m() const;
  double liquid_mass_kg_m() const;
  // Phase change: h_fg times the vapour mass made since t = 0 (the latent heat taken up), J/m;
  // and the fluid's energy relative to saturated liquid, Σ m c_p (T − T_sat) + h_fg M_vapour,
  // which changes by the wall heat alone (0 without phase change: see thermal_energy_J_m).
  // Seed bubbles (latent_heat_J_m counts evaporation only, not the vapour they inserted).
  double latent_heat_J_m() const;
  double enthalpy_J_m() const;

  // Nucleation at the bottom wall (issue #24): the liquid particles whose centres lie in `cap`
  // become vapour at T_sat, keeping their areas, velocities and pressures; the change is booked
  // in nucleation(). Returns the particles turned (0: the cap held no liquid). Needs phase change
  // (ConfigError otherwise): the seed must be able to grow and condense.
  std::size_t place_vapour_cap(const WallCap& cap);
  const NucleationLedger& nucleation() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace boilcht::fluid

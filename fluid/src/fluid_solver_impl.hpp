// FluidSolver::Impl: the state of one MPS-MAFL fluid and the phases of its step (method.md §3,
// step L). Private to the fluid module; each phase is defined in the file named for it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Sparse>

#include "ale/ale_motion.hpp"
#include "ale/point_population.hpp"
#include "boilcht/fluid/fluid.hpp"
#include "interface/capillary_jump.hpp"
#include "interface/surface_tension.hpp"
#include "interface/interface_particles.hpp"
#include "lagrangian/collisions.hpp"
#include "lagrangian/conduction.hpp"
#include "lagrangian/free_surface.hpp"
#include "lagrangian/pressure_correction.hpp"
#include "lagrangian/pressure_equation.hpp"
#include "lagrangian/viscous_prediction.hpp"
#include "lagrangian/pressure_poisson.hpp"
#include "particles/kernel.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/number_density.hpp"
#include "particles/operators.hpp"
#include "particles/setup.hpp"
#include "particles/wall_mirror.hpp"
#include "phase_change/evaporation.hpp"
#include "phase_change/interface_geometry.hpp"
#include "properties/vapour_properties.hpp"
#include "wall_clock.hpp"

namespace boilcht::fluid {

struct FluidSolver::Impl {
  FluidConfig cfg;
  Kernel kernel;
  Kernel source_kernel;  // of the γ source's number density (FluidConfig::source_kernel)
  ParticleSet ps;
  Periodicity periodicity;
  NeighbourList neighbours;
  // The pairs of `neighbours` within r_e of the number density (nd_pairs) and of the Laplacians
  // (lap_pairs) at the positions of the last compute_number_density (r^n, then r*), for the
  // phases that loop at those positions with that radius: the list within the search radius
  // (r_e + skin) holds ~40 neighbours a particle on the lattice, nd_pairs ~12, lap_pairs ~28,
  // and for_each_pair visits the same pairs in the same order over any of them.
  NeighbourList nd_pairs, lap_pairs;
  // The kernel weight of each pair of nd_pairs (nd_pairs' layout), when the last
  // compute_number_density summed the number density (nd_weights_valid): for the phases at r*
  // over nd_pairs (free surface, divergence, pressure gradient), which would recompute it.
  std::vector<double> nd_weight;
  bool nd_weights_valid = false;
  double k_nd, k_lap, k_src, skin_ratio = 0.5;
  LatticeValues lat_nd, lat_lap, lat_src;
  // The γ source on the divergence potential (pressure_equation.cpp): n_W⁰
  // (lattice_divergence_potential) and its scale n⁰/d, so that e = −⟨∇·ξ⟩ on the lattice.
  double potential_n0 = 0.0, potential_scale = 0.0;
  double time = 0.0;
  StepStats stats;
  bool two_phase = false;     // vapour particles present (find_phases): interface, surface tension
  std::array<bool, 5> free_slip_side{};  // by Side: the wall is left out of the viscous sum
  bool full_stress = false;   // ViscousStress::full and two phases present
  SurfaceTensionOptions surface_tension_options;

  // Work arrays (length N).
  std::vector<double> search_radius, n_lap, lam, norm, heat_norm;
  std::vector<double> x0, y0, u_star, v_star, asym;
  std::vector<double> source_density;  // n*_i at r_e = re_source_density (the γ source's)
  std::vector<double> wall_heat, jump_curvature;
  // Fluid particle off the free surface or next to one that is: part of a liquid body, not a
  // splash (detect_free_surface).
  std::vector<std::uint8_t> attached;
  // Phase on either side of a capillary jump: a fluid particle's own; a wall particle's, the
  // phase of the fluid over it (capillary_curvature).
  std::vector<Phase> jump_phase;
  std::vector<double> built_x, built_y;  // positions of the last neighbour build
  AleMotion ale{cfg};  // phases R and C (motion "eulerian" / "ale")
  PointPopulation population{cfg};  // point insertion and merging of phase R ("ale")
  ViscousPrediction prediction;
  CapillaryCurvature curvature;
  Conduction conduction{cfg.vapour_properties};
  Collisions collisions;
  PressureEquation pressure_equation{cfg.pressure};
  PressureCorrection correction;
  InterfaceNormals interface_normals;  // phase change: the interface's position between particles
  Evaporation evaporation{cfg};
  bool phase_change = false;  // enabled and two phases present (this step)
  bool vapour_follows_T = false;  // VapourProperties::iapws
  // "iapws": the volume source of the pressure equation (the phase change's and the vapour's
  // expansion) and the particles whose area changed in the step (no γ correction there).
  std::vector<double> volume_source;
  std::vector<std::uint8_t> volume_changed;
  double initial_vapour_mass = 0.0;  // kg/m: what has evaporated since t = 0 is the rest
  NucleationLedger nucleation;       // seed bubbles placed (nucleation/vapour_cap.cpp)

  explicit Impl(const FluidConfig& c);

  // Set-up and bookkeeping (fluid_solver.cpp).
  void size_work_arrays();
  // r_e,i + skin Δr_i: particle i's search radius, after its spacing changed.
  void update_search_radius(std::size_t i) { search_radius[i] = ps.effective_radius[i] + skin_ratio * ps.spacing[i]; }
  void put_solids_first();
  void find_phases();
  void step(double dt);
  void use_own_threads() const;

  static double now() { return wall_clock_s(); }
  Cloud cloud(const NeighbourList& l) const { return Cloud{ps.x, ps.y, ps.spacing, &l, periodicity, kernel}; }
  Cloud cloud() const { return cloud(neighbours); }
  // nd_pairs with their stored weights where valid.
  Cloud nd_cloud() const {
    Cloud c = cloud(nd_pairs);
    if (nd_weights_valid) {
      c.weights = nd_weight.data();
      c.weight_ratio = k_nd;
    }
    return c;
  }
  double gx() const { return cfg.gravity_x_m_s2; }
  double gy() const { return cfg.gravity_y_m_s2; }

  // ---- The phases of the step, one file each ----
  // neighbour_update.cpp
  void search();
  void refresh_neighbours_if_needed(double dt);
  // particles/number_density.hpp, a phase of its own (the call in fluid_solver.cpp)
  void compute_number_density(bool nd_read = true);
  // lagrangian/free_surface.hpp, a phase of its own (the call in fluid_solver.cpp)
  void detect_free_surface();
  // interface/interface_particles.hpp, a phase of its own (the call in fluid_solver.cpp)
  void detect_interface();
  // interface/capillary_jump.hpp, a phase of its own (the call in fluid_solver.cpp)
  void capillary_curvature();
  // lagrangian/conduction.hpp, a phase of its own (the call in fluid_solver.cpp times it)
  void conduct_heat(double dt);
  // lagrangian/viscous_prediction.hpp, a phase of its own (the call in fluid_solver.cpp)
  void predict(double dt);
  // lagrangian/pressure_equation.hpp, a phase of its own (the call in fluid_solver.cpp)
  void solve_pressure(double dt);
  // lagrangian/pressure_correction.hpp, a phase of its own (the call in fluid_solver.cpp)
  void correct(double dt);
  // lagrangian/collisions.hpp, a phase of its own (the call in fluid_solver.cpp)
  void collide(double dt);
  // ale_phases.cpp
  void mirror_wall_velocity();
  void reconfigure_and_convect(double dt);
  void populate();
  // phase_change/evaporation.hpp, phases of their own (the calls in fluid_solver.cpp)
  void find_interface_normals();
  void evaporate(double dt);
  void make_vapour_particles();
  double phase_mass(Phase phase) const;  // Σ m over the fluid particles of that phase, kg/m
  // properties/vapour_properties.hpp, a phase of its own (the call in fluid_solver.cpp)
  void follow_vapour_temperature(double dt);
  void check_vapour_table(std::ptrdiff_t beyond) const;  // FluidFailure naming a particle past it
  // state_check.cpp
  void check_state() const;
  // time_step_limits.cpp
  void check_time_step(double dt) const;
  double capillary_limit() const;
  StableStep stable_step() const;

  // Shared by several phases (capillary jump: pressure equation and correction; wall mirror:
  // conduction, prediction, convection).
  CapillaryJump capillary() const {
    return {ps.kind, jump_phase, jump_curvature, cfg.surface_tension_N_m, two_phase && cfg.surface_tension_N_m > 0.0};
  }

  // Velocity a solid particle j shows to fluid particle i in the viscous term: no-slip mirrors
  // the fluid velocity about the wall surface (u_j = u_w − (d_j/d_i)(u_i − u_w), Morris et al.
  // 1997, ratio capped), free-slip drops the wall from the viscous sum.
  double mirror_ratio(std::size_t i, std::size_t j) const { return wall_mirror_ratio(ps, periodicity, i, j); }
};

}  // namespace boilcht::fluid

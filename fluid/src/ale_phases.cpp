// FluidSolver, the MAFL phases of the ALE and Eulerian motions in the solver's step (they call
// ale/): mirrored wall velocity, re-configuration and convection (phases R and C), point population.
#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// ---- ALE / Eulerian wall model: u* on wall and dummy particles reflected from the fluid
// before ⟨∇·u*⟩ of the pressure equation (AleMotion::mirror_velocity). With the stored wall
// velocity instead, the lid's wall row sees the jump U → 0 at the corner as a divergence ~U/Δr
// whose suction (∝ 1/Δt, so a kick ~U every step) pulled the corner points into the lid at
// 0.8 U (cavity, Re = 100, measured).
void FluidSolver::Impl::mirror_wall_velocity() {
  ale.search(ps, search_radius, periodicity);
  ale.mirror_velocity(ps, u_star, v_star);
}

// ---- Phases R and C (ale_motion.hpp): r^{n+1}, then f(r^{n+1}) = f(r^L − Δt u^a) (seed eq. 4) ----
void FluidSolver::Impl::reconfigure_and_convect(double dt) {
  const double t0 = now();
  ale.search(ps, search_radius, periodicity);
  ale.reconfigure(ps, dt, x0, y0, periodicity, kernel, k_nd);
  const double t1 = now();
  ale.set_mirror_ratios([this](std::size_t i, std::size_t j) { return mirror_ratio(i, j); });
  ale.convect(ps, periodicity, kernel, dt, time);
  stats.max_courant = ale.max_courant();
  stats.t_reconfiguration += t1 - t0;
  stats.t_convection += now() - t1;
}

// ---- Phase R, population (point_population.hpp): split points where the spacing has opened
//      beyond insert_spacing_ratio Δr_t, merge pairs closer than merge_spacing_ratio Δr_t,
//      at r^{n+1} (neighbours searched there; with no change the next step reuses the list).
void FluidSolver::Impl::populate() {
  if (!population.active()) return;
  search();  // timed as t_neighbours
  const double t0 = now();
  const PopulationChange change = population.apply(ps, neighbours, periodicity);
  stats.particles_inserted += change.inserted;  // after phase change's, in the same step
  stats.particles_merged += change.merged;
  if (change.inserted + change.merged > 0) {
    remap(wall_heat, population.origin());  // solids first: their entries keep their index
    ale.follow_population(population.origin());
    size_work_arrays();
  }
  stats.t_reconfiguration += now() - t0;
}

}  // namespace boilcht::fluid

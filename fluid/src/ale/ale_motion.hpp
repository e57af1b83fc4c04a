// The two phases that follow the Lagrangian phase in MPS-MAFL (method.md §3, seed §§2.4–2.5):
//   R, re-configuration (reconfiguration.cpp): choose the new computing-point positions r^{n+1};
//   C, convection (convection_phase.cpp): f(r^{n+1}) = f(r^L − Δt u^a), u^a = u − u^c (seed eq. 4),
//      with the MaflConvection operator, for u, v and T.
// Since r^{n+1} = r^n + Δt u^c and r^L = r^n + Δt u, the advection velocity of point i is
// u^a_i = (r^L_i − r^{n+1}_i)/Δt exactly, so the convection phase needs only the two position sets.
// Motion modes (FluidConfig::motion):
//   "lagrangian": u^c = u; neither phase runs (pure MPS, bit-for-bit the Lagrangian solver);
//   "eulerian":   u^c = 0 for every fluid point, r^{n+1} = r^n;
//   "ale":        free-surface points Lagrangian (r^{n+1} = r^L); the others shifted from r^L down
//                 the particle concentration gradient, δr = −C Δr² G_i, |δr| ≤ max_shift_ratio·Δr,
//                 next to the free surface not at all, nor where the shift would close a pair
//                 below the collision distance. Points next to walls shift like the bulk: rules
//                 that held them (fixed, or only tangential) left behind the points the fluid
//                 leaves, and the dam break stopped with particles through a wall (cases/README.md).
// Wall and dummy particles never move. Work arrays are sized once (first step); the per-step
// phases do not allocate except inside MaflConvection::build.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "ale/mafl_convection.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

// Checks the ALE keys and returns FluidConfig::motion; throws ConfigError naming the field.
Motion motion_mode(const FluidConfig& config);

class AleMotion {
 public:
  // Validates the motion keys (ConfigError). The work arrays are sized by the first search().
  explicit AleMotion(const FluidConfig& config);

  // Neighbours at the Lagrangian positions r^L (the cloud both phases work on); search_radius as
  // the solver's (≥ 3.1Δr, the MAFL reconstruction radius). Also finds, for every solid particle
  // j, the fluid particle nearest to its mirror image about the wall (the ghost's source).
  void search(const ParticleSet& ps, std::span<const double> search_radius,
              const Periodicity& periodicity);

  // Ghost ratio d_j/d_i of each solid particle j with ghost source i, from the solver's wall model
  // (the same mirror as the no-slip viscous term, method.md §6).
  template <class MirrorRatio>
  void set_mirror_ratios(MirrorRatio&& mirror_ratio) {
    for (std::size_t j = 0; j < source_.size(); ++j)
      ratio_[j] = source_[j] >= 0 ? mirror_ratio(static_cast<std::size_t>(source_[j]), j) : 0.0;
  }

  // Solid entries of (u, v) set to the fluid velocity reflected about the wall, u_i − 2(u_i·n)n,
  // from the fluid entries (after search() at the current positions): the normal component odd
  // (no penetration), the tangential one even, so that ⟨∇·u*⟩ (eq. 8) near and on the wall sees a
  // smooth field. The no-slip mirror 2u_w − u_i would flip the sign of ∂u_t/∂t in the wall rows'
  // sums and put the lid's jump U → 0 at the corners into them. For u* in the divergence of the
  // pressure equation in "eulerian" / "ale" motion (fluid_solver.cpp, step()).
  void mirror_velocity(const ParticleSet& ps, std::span<double> u, std::span<double> v) const;

  // Phase R (reconfiguration.cpp): r^{n+1} from r^n (x_n, y_n), r^L (ps) and the mode; the
  // displacement r^{n+1} − r^L is kept for output.
  void reconfigure(const ParticleSet& ps, double dt, std::span<const double> x_n, std::span<const double> y_n,
                   const Periodicity& periodicity, const Kernel& kernel, double k_nd);

  // Phase C (convection_phase.cpp): u, v, T of fluid points convected from the cloud at r^L
  // to r^{n+1}, then the points moved there. Wall and dummy particles enter the reconstruction
  // with ghost values mirrored about the wall (set_mirror_ratios first): velocity u_w − m (u_i − u_w)
  // (no-slip) and temperature T_w − m (T_i − T_w) on a prescribed-temperature wall, T_i on an
  // adiabatic one, so that the fits of near-wall points stay two-sided. Throws FluidFailure when
  // some q = |u^a|Δt/Δr exceeds mafl_max_courant.
  void convect(ParticleSet& ps, const Periodicity& periodicity, const Kernel& kernel, double dt,
               double time_s);

  // Diagnostics of the last step (0 on solids): r^{n+1} − r^L [m] and q = |u^a|Δt/Δr; empty
  // before the first step (and always in "lagrangian" motion, where the phases never run).
  std::span<const double> displacement_x() const { return disp_x_; }
  std::span<const double> displacement_y() const { return disp_y_; }
  std::span<const double> courant() const { return courant_; }
  double max_courant() const { return max_courant_seen_; }
  // After point insertion and merging (point_population.hpp): the diagnostics re-indexed,
  // new[k] = old[origin[k]]; or zeroed to n entries (a restore to another particle count).
  void follow_population(std::span<const std::size_t> origin);
  void clear_diagnostics(std::size_t n);
  Motion motion() const { return motion_; }

 private:
  void resize(std::size_t n);
  void ghost_velocity(const ParticleSet& ps, std::span<const double> u, std::span<const double> v,
                      std::size_t j, bool reflect, double& gu, double& gv) const;
  double ghost_temperature(const ParticleSet& ps, std::size_t j) const;
  // Phase R helpers (reconfiguration.cpp): G_i of the shift (the particle concentration
  // gradient) in gnx_, gny_; the capped shift of point i; the pair guard; the Lagrangian band
  // next to the free surface.
  void shift_gradient(const Cloud& c, double k_nd);
  void shift(std::size_t i, double dr, double strength, double& sx, double& sy) const;
  bool closes_a_pair(const Cloud& c, std::size_t i, double sx, double sy) const;
  bool touches_free_surface(const ParticleSet& ps, const Cloud& c, std::size_t i, double k_nd) const;
  Cloud cloud(const ParticleSet& ps, const Periodicity& periodicity, const Kernel& kernel) const;
  // Fluid particle nearest to the mirror image of solid particle j (greedy walk over the
  // neighbour lists, which reaches images beyond one search radius); -1 if none.
  std::ptrdiff_t mirror_source(const ParticleSet& ps, const Periodicity& periodicity,
                               std::size_t j) const;

  Motion motion_;
  double shift_coefficient_, max_shift_ratio_, max_courant_, guard_ratio_;
  bool flow_scaled_shift_;  // ShiftScaling::flow
  bool slip_extension_;     // WallExtension::slip
  std::array<bool, 5> free_slip_;  // by Side (free_slip_sides)
  NeighbourList neighbours_;
  MaflConvection operator_;
  std::vector<double> x_new_, y_new_, ua_, va_, nd_, gnx_, gny_, f_old_, f_old_v_, f_old_t_, f_new_;
  std::vector<double> disp_x_, disp_y_, courant_;
  std::vector<std::ptrdiff_t> source_;
  std::vector<double> ratio_;
  std::vector<std::int32_t> phase_;
  double max_courant_seen_ = 0.0;
};

}  // namespace boilcht::fluid

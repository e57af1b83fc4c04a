// The curvature phase (interface/capillary_jump.hpp): the curvature κ of the capillary jump, and
// the phase on either side of it.
#include "interface/capillary_jump.hpp"

#include <cmath>
#include <numbers>

namespace boilcht::fluid {

// ---- Phase: surface tension (seed eq. 14, method.md §4) as a pressure jump (ghost fluid,
//      Kang, Fedkiw & Liu 2000): across a pair of the two phases the pressure jumps by
//      J_ij = σ κ_ij (C_j − C_i) (C = 1 liquid, 0 vapour), and both the pressure equation and
//      the pressure gradient see the neighbour's pressure less that jump. A resting bubble,
//      P_v = P_l − σκ, is then an exact discrete solution for uniform κ, whatever the mismatch
//      between the Laplacian (r_e = 3.1 Δr) and the gradient/divergence (2.1 Δr). The earlier
//      continuum force σκ∇C/ρ in the predictor left that mismatch to the pressure equation:
//      Δp 10–28 % off σ/R, Ca 1.4e-3 and a 2.3 Δr drift at ratio 1, blow-up at ratio 10
//      (static bubble R = 10 Δr, 1000 steps, measured).
//      κ is computed at r^n on the interface band; a particle off the band (a wall particle
//      included) but within the Laplacian radius of it takes the |∇C|-weighted band average,
//      because pressure-equation pairs reach 3.1 Δr across the interface.
//      With a contact angle the normals near walls obey the wall-adhesion condition first
//      (surface_tension.hpp, WallAdhesion), so κ carries the wall's pull on the contact line.
void CapillaryCurvature::step(ParticleSet& ps, const CurvatureInputs& in, std::span<double> jump_curvature,
                              std::span<Phase> jump_phase) {
  const Cloud& c = in.pairs;
  const double k_nd = in.k_nd, k_lap = in.k_lap;
  const std::size_t n = ps.size();
  InterfaceGeometry& g = geometry_;
  if (in.contact_angle_deg > 0.0) {
    const WallAdhesion adhesion{in.contact_angle_deg * std::numbers::pi / 180.0, ps.wall_normal_x,
                                ps.wall_normal_y, ps.wall_depth, 1.0, ps.curvature};
    interface_geometry(c, k_nd, ps.phase, ps.kind, in.options, adhesion, g);
  } else {
    interface_geometry(c, k_nd, ps.phase, ps.kind, in.options, g);
  }
  auto on_band = [&](std::size_t j) { return g.band[j] != 0; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    ps.curvature[i] = g.curvature[i];
    jump_curvature[i] = g.curvature[i];
    if (ps.kind[i] == Kind::dummy || g.band[i]) continue;
    double num = 0.0, den = 0.0;
    for_each_pair(c, k_lap, i, on_band, [&](const Pair& p) {
      const double w = p.w * std::hypot(g.colour_grad_x[p.j], g.colour_grad_y[p.j]);
      num += w * g.curvature[p.j];
      den += w;
    });
    jump_curvature[i] = den > 0.0 ? num / den : 0.0;
  }
  // A wall particle takes the phase of the fluid over it (kernel-weighted colour of its fluid
  // neighbours, liquid at ≥ ½), so that the wall layer continues the two pressure levels into
  // the wall and a particle sees a wall particle of the other phase across the same jump σκ.
  // With the walls' liquid-level pressure seen directly, the vapour at the contact line of a
  // bubble resting on a wall (ρ_l/ρ_v = 1604) was pulled into the wall within 40 steps
  // (measured).
  auto fluid = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::wall) {
      jump_phase[i] = ps.phase[i];
      continue;
    }
    double liquid = 0.0, all = 0.0;
    for_each_pair(c, k_nd, i, fluid, [&](const Pair& p) {
      liquid += ps.phase[p.j] == Phase::liquid ? p.w : 0.0;
      all += p.w;
    });
    jump_phase[i] = liquid >= 0.5 * all ? Phase::liquid : Phase::vapour;
  }
}

}  // namespace boilcht::fluid

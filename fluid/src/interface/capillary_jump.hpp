// The capillary pressure jump seen across a pair (seed eq. 14 as a ghost-fluid jump, Kang, Fedkiw
// & Liu 2000): J_ij = P_j − P_i of a resting interface between particles i and j, 0 within a phase,
// for dummies and without surface tension; antisymmetric, so the pressure matrix stays symmetric.
// Wall particles take part with the phase of the fluid over them, in their own rows and as seen by
// fluid particles alike (with the walls' stored liquid phase tested on j only, a wall row under a
// bubble sucked the vapour into the wall at ~20 m/s in the first step at ρ_l/ρ_v = 1604, measured).
// The pressure equation and the correction both read it.
#pragma once

#include <cstddef>
#include <span>

#include "boilcht/fluid/particles.hpp"
#include "interface/surface_tension.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

struct CapillaryJump {
  std::span<const Kind> kind;
  std::span<const Phase> phase;        // a fluid particle's own; a wall particle's, the fluid's over it
  std::span<const double> curvature;   // κ, 1/m (0 off the interface band)
  double surface_tension_N_m = 0.0;
  bool active = false;                 // two phases present and σ > 0

  double operator()(std::size_t i, std::size_t j) const {
    if (!active || kind[i] == Kind::dummy || kind[j] == Kind::dummy || phase[j] == phase[i]) return 0.0;
    const double ki = curvature[i], kj = curvature[j];
    const double kappa = ki != 0.0 && kj != 0.0 ? 0.5 * (ki + kj) : ki + kj;
    return surface_tension_N_m * kappa * (phase[j] == Phase::liquid ? 1.0 : -1.0);
  }
};

struct CurvatureInputs {
  const Cloud& pairs;           // every neighbour pair at r^n
  double k_nd, k_lap;           // the number density's and the Laplacians' radius ratios
  double contact_angle_deg;     // 0: no wall adhesion
  const SurfaceTensionOptions& options;
};

// The curvature phase (capillary_jump.cpp): κ of the interface band in ps.curvature; the κ each
// particle carries into the jump (the |∇C|-weighted band average off the band, for pressure pairs
// that reach 3.1 Δr across the interface); the phase on either side of the jump (a wall
// particle's: that of the fluid over it).
class CapillaryCurvature {
 public:
  void step(ParticleSet& ps, const CurvatureInputs& in, std::span<double> jump_curvature, std::span<Phase> jump_phase);

 private:
  InterfaceGeometry geometry_;
};

}  // namespace boilcht::fluid

// The correction phase of the Lagrangian step (seed eq. 6, method.md §3), a phase of its own:
//   u^{n+1} = u* − (Δt/ρ_i)⟨∇P⟩_i,  r^{n+1} = r^n + Δt u^{n+1}
// with the corrected pressure gradient (Khayyer & Gotoh 2011) and the repulsion built from the
// deviation from hydrostatic (pressure_correction.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "boilcht/fluid/particles.hpp"
#include "boilcht/fluid/schemes.hpp"
#include "interface/capillary_jump.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

// What the pressure gradient reads besides the particles.
struct PressureGradientInputs {
  const Cloud& nd;                       // the number-density pairs at r* (weights stored or not)
  double k_nd;                           // their radius ratio
  double n0;                             // the lattice number density of that radius
  double gx, gy;                         // gravity, m/s²
  WallPressure walls;
  std::span<const std::uint8_t> attached;  // part of a liquid body (free_surface.cpp)
  const CapillaryJump& jump;
};

class PressureCorrection {
 public:
  // u^{n+1} and r^{n+1} of the fluid particles from u* (u_star, v_star) and r^n (x_n, y_n).
  void step(ParticleSet& ps, const PressureGradientInputs& in, std::span<const double> u_star,
            std::span<const double> v_star, std::span<const double> x_n, std::span<const double> y_n, double dt);
  // ⟨∇P⟩_i of fluid particle i, Pa/m.
  static void gradient(const ParticleSet& ps, const PressureGradientInputs& in, std::size_t i, double& gpx, double& gpy);

 private:
  std::vector<double> u_new_, v_new_;
};

}  // namespace boilcht::fluid

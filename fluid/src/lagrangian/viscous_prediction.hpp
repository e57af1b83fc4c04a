// The prediction phase of the Lagrangian step (method.md §3, step L), a phase of its own: the
// explicit viscous and gravity terms,
//   u* = u + Δt[(1/ρ)(⟨∇·(μ∇u)⟩ + (∇u)ᵀ·∇μ) + g],  r* = r + Δt u*,
// the Laplacian with the wall mirror on no-slip walls (free-slip walls left out), (∇u)ᵀ·∇μ on
// interface particles when asked for (ViscousStress::full).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "boilcht/fluid/particles.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

struct PredictionInputs {
  const Cloud& lap;                       // Laplacian pairs at r^n
  double k_lap;
  std::span<const double> norm;           // N_i = 2d/(λ n) (number_density)
  const Cloud& nd;                        // number-density pairs at r^n (the interface stress)
  double k_nd;
  bool full_stress;                       // (∇u)ᵀ·∇μ on interface particles
  const std::array<bool, 5>& free_slip;   // by Side: the wall is left out of the viscous sum
  double gx, gy;                          // gravity, m/s²
};

class ViscousPrediction {
 public:
  // u* (u_star, v_star) of every particle (solids keep theirs), r^n kept in x_n, y_n, and the
  // fluid particles moved to r*.
  void step(ParticleSet& ps, const PredictionInputs& in, double dt, std::span<double> u_star, std::span<double> v_star,
            std::span<double> x_n, std::span<double> y_n);

 private:
  void interface_stress(const ParticleSet& ps, const PredictionInputs& in);
  std::vector<double> stress_x_, stress_y_;  // (∇u)ᵀ·∇μ, N/m³ (0 off the interface)
};

}  // namespace boilcht::fluid

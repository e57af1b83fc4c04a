// The static bubble's key result, measured by the run driver: the Laplace pressure jump of a
// resting vapour disc against σ/R (2-D: Δp = σ/R) and the parasitic capillary number
// Ca = μ_l |u|max / σ, with the measures of tests/fluid/static_bubble.hpp (time mean of the jump
// over the second half of the run; inside: vapour within R/2 of the initial centre; outside:
// liquid between 1.5 R and 1.9 R from it).
#pragma once

#include <boilcht/fluid/fluid.hpp>

#include <optional>

#include "output/summary.hpp"

namespace boilcht {

class LaplaceJump {
 public:
  // A measure exists for a scene without gravity whose one vapour block is a disc inside the domain.
  static std::optional<LaplaceJump> for_scene(const fluid::FluidConfig& config, double end_time_s);
  // After each step ending at t.
  void note(double t_s, const fluid::ParticleSet& p);
  // laplace_jump_Pa, laplace_jump_expected_Pa, laplace_jump_rel_error, parasitic_capillary_number(_max).
  void summarise(output::Summary& summary) const;

 private:
  double cx_ = 0.0, cy_ = 0.0, radius_ = 0.0, sigma_ = 0.0, viscosity_ = 0.0, half_time_s_ = 0.0;
  double jump_sum_Pa_ = 0.0;
  long samples_ = 0;
  double ca_end_ = 0.0, ca_max_ = 0.0;
};

}  // namespace boilcht

// serial-implicit: fixed-point iterations on the wall temperature at the window's end, from a
// checkpoint of both modules, with Aitken's dynamic relaxation (Küttler & Wall 2008):
//   ω_k = −ω_{k−1} · r_{k−1}·(r_k − r_{k−1}) / |r_k − r_{k−1}|²,  T ← T + ω_k r_k.
#include <boilcht/fluid/fluid.hpp>
#include <boilcht/heater/heater.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "schemes.hpp"
#include "window_pair.hpp"

namespace boilcht::coupling {

WindowReport SerialImplicit::advance(double t_end_s) {
  const heater::HeaterCheckpoint heater_saved = heater_.checkpoint();
  const fluid::FluidCheckpoint fluid_saved = fluid_.checkpoint();
  const double t0 = heater_.time();
  std::vector<double> guess = heater_.top_face_temperature();
  std::vector<double> residual(guess.size()), previous(guess.size());
  double omega = config_.initial_relaxation;
  double norm = 0.0;
  for (int k = 1; k <= config_.max_iterations; ++k) {
    if (k > 1) {
      heater_.restore(heater_saved);
      fluid_.restore(fluid_saved);
    }
    WindowReport r = fluid_then_heater(guess, t_end_s, heater_, fluid_, exchanger_);
    const std::vector<double> result = heater_.top_face_temperature();
    norm = 0.0;
    for (std::size_t i = 0; i < guess.size(); ++i) {
      residual[i] = result[i] - guess[i];
      norm = std::max(norm, std::abs(residual[i]));
    }
    r.iterations = k;
    r.residual_K = norm;
    if (norm <= config_.tolerance_K) return r;
    if (k > 1) {
      double num = 0.0, den = 0.0;
      for (std::size_t i = 0; i < guess.size(); ++i) {
        const double d = residual[i] - previous[i];
        num += previous[i] * d;
        den += d * d;
      }
      if (den > 0.0) omega = -omega * num / den;
    }
    for (std::size_t i = 0; i < guess.size(); ++i) guess[i] += omega * residual[i];
    previous = residual;
  }
  throw CouplingFailure(fmt::format("serial-implicit coupling did not converge in {} iterations over the window "
                                    "[{:.9g}, {:.9g}] s (last wall-temperature change {:.3g} K > tolerance_K = {:g} K)",
                                    config_.max_iterations, t0, t_end_s, norm, config_.tolerance_K),
                        t0);
}

}  // namespace boilcht::coupling

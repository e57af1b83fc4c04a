#include "phase_change_balance.hpp"

#include <fmt/format.h>

namespace boilcht {

std::optional<std::string> phase_change_balance_failure(double mass, double energy, double t) {
  if (!(mass <= kPhaseChangeMassTolerance)) {
    return fmt::format("fluid: the mass balance drifted to {:.3e} of the fluid's mass (tolerance {:g}) in the step "
                       "ending at t = {:.9g} s",
                       mass, kPhaseChangeMassTolerance, t);
  }
  if (!(energy <= kPhaseChangeEnergyTolerance)) {
    return fmt::format("fluid: the energy balance (sensible + latent) drifted to {:.3e} of its scale (tolerance {:g}) "
                       "in the step ending at t = {:.9g} s",
                       energy, kPhaseChangeEnergyTolerance, t);
  }
  return std::nullopt;
}

}  // namespace boilcht

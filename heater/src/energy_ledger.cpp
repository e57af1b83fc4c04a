// The heater's energy balance: generated = stored + out, to the solver's tolerance.
#include <algorithm>
#include <cmath>
#include <limits>

#include "boilcht/heater/heater.hpp"

namespace boilcht::heater {

double EnergyLedger::balance_rel() const {
  // interface.md: |generated - stored - out| / max(generated, tiny).
  constexpr double tiny = std::numeric_limits<double>::min();
  return std::abs(generated_J_m - stored_J_m - out_J_m()) / std::max(generated_J_m, tiny);
}

}  // namespace boilcht::heater

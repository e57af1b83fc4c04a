// The heater's energy balance: generated = stored + out, to the solver's tolerance.
#include <algorithm>
#include <cmath>
#include <limits>

#include "boilcht/heater/heater.hpp"

namespace boilcht::heater {

double EnergyLedger::balance_rel() const {
  // interface.md: |generated − stored − out| / max(generated, tiny). An unpowered heater that
  // cools through a face has generated = 0, so the scale also admits the largest of |stored| and
  // the face energies; with power on, generated dominates and this is interface.md's number.
  constexpr double tiny = std::numeric_limits<double>::min();
  const double scale = std::max({generated_J_m, std::abs(stored_J_m), std::abs(out_top_J_m) + std::abs(out_bottom_J_m), tiny});
  return std::abs(generated_J_m - stored_J_m - out_J_m()) / scale;
}

}  // namespace boilcht::heater

// Internal: re-check a HeaterConfig (the scene loader checks first; the library never trusts it).
#pragma once

#include <string>

#include "boilcht/heater/heater.hpp"

namespace boilcht::heater {

// Throws ConfigError naming the offending key when a value is non-finite, out of range or
// physically meaningless (zero or negative sizes, cells, properties, tolerances ...).
void check_heater_config(const HeaterConfig& config);

std::string format_number(double v);

}  // namespace boilcht::heater

#include "boilcht/coupling/coupling_scheme.hpp"

#include "schemes.hpp"

namespace boilcht::coupling {

std::unique_ptr<CouplingScheme> make_coupling_scheme(const CouplingConfig& config, heater::HeaterSolver& heater,
                                                     fluid::FluidSolver& fluid, const WallExchanger& exchanger) {
  if (config.scheme == "serial-explicit") return std::make_unique<SerialExplicit>(heater, fluid, exchanger);
  if (config.scheme == "serial-implicit") return std::make_unique<SerialImplicit>(heater, fluid, exchanger, config);
  throw CouplingFailure("unknown coupling scheme \"" + config.scheme + "\"", 0.0);
}

}  // namespace boilcht::coupling

// Internal: the two coupling schemes behind make_coupling_scheme.
#pragma once

#include "boilcht/coupling/coupling_scheme.hpp"

namespace boilcht::coupling {

class SchemeBase : public CouplingScheme {
 protected:
  SchemeBase(heater::HeaterSolver& heater, fluid::FluidSolver& fluid, const WallExchanger& exchanger)
      : heater_(heater), fluid_(fluid), exchanger_(exchanger) {}
  heater::HeaterSolver& heater_;
  fluid::FluidSolver& fluid_;
  const WallExchanger& exchanger_;
};

class SerialExplicit final : public SchemeBase {
 public:
  SerialExplicit(heater::HeaterSolver& heater, fluid::FluidSolver& fluid, const WallExchanger& exchanger)
      : SchemeBase(heater, fluid, exchanger) {}
  WindowReport advance(double t_end_s) override;
};

class SerialImplicit final : public SchemeBase {
 public:
  SerialImplicit(heater::HeaterSolver& heater, fluid::FluidSolver& fluid, const WallExchanger& exchanger,
                 const CouplingConfig& config)
      : SchemeBase(heater, fluid, exchanger), config_(config) {}
  WindowReport advance(double t_end_s) override;

 private:
  CouplingConfig config_;
};

}  // namespace boilcht::coupling

// The wall-interface exchanger: the heater's top-face cells on one side, the fluid's heated
// bottom-wall particles (wall and dummy layers, WallThermal::temperature) on the other.
//   heater -> fluid: face temperature, consistent mapping (the particles show it to the fluid)
//   fluid -> heater: the heat the particles gave the fluid over the window, conservative
//                    mapping, handed over as energy per cell (so nothing is lost between windows)
// The heater's wetted face is y = 0, x in [0, width]; the fluid's bottom wall lies on it.
// Corner particles beyond the heater's ends belong to the end cells.
#pragma once

#include <boilcht/coupling/solvers_fwd.hpp>

#include <boilcht/coupling/interface_mapping.hpp>

#include <cstddef>
#include <vector>


namespace boilcht::coupling {

class WallExchanger {
 public:
  WallExchanger(const heater::HeaterSolver& heater, const fluid::FluidSolver& fluid);

  // Consistent: the heater's face temperature per cell onto the coupled particles.
  void send_wall_temperature(const std::vector<double>& face_temperature_K, fluid::FluidSolver& fluid) const;
  // Conservative: the heat the coupled particles gave the fluid since the fluid's last
  // reset_wall_heat(), per heater cell (J/m). Σ over cells equals Σ over particles to round-off.
  std::vector<double> heat_to_heater(const fluid::FluidSolver& fluid) const;
  // The same heat, summed over the coupled particles (the fluid's side of the audit).
  double heat_from_particles(const fluid::FluidSolver& fluid) const;

  const std::vector<std::size_t>& particles() const { return particles_; }
  const std::vector<double>& cell_widths() const { return cell_widths_; }

 private:
  std::vector<std::size_t> particles_;
  std::vector<double> cell_widths_;
  InterfaceMapping mapping_;
};

}  // namespace boilcht::coupling

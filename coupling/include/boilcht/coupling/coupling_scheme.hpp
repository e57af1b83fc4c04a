// Coupling schemes: how the heater and the fluid advance together through one window [t, t+Δt]
// (one fluid step). Chosen by name from the scene ([coupling] scheme) through make_coupling_scheme.
//   serial-explicit: the fluid steps with the wall temperature at t (Dirichlet), then the heater
//                    advances with the heat the fluid took in that step (Neumann, as energy).
//   serial-implicit: the same pair repeated from a checkpoint of both until the wall temperature
//                    at t+Δt is a fixed point, with Aitken under-relaxation (Küttler & Wall 2008);
//                    a window that does not converge throws CouplingFailure.
// Either way the heat that leaves the heater equals the heat that enters the fluid to round-off.
#pragma once

#include <boilcht/coupling/solvers_fwd.hpp>

#include <memory>
#include <stdexcept>
#include <string>


namespace boilcht::coupling {

class WallExchanger;

struct CouplingConfig {
  std::string scheme = "serial-explicit";  // "serial-explicit" | "serial-implicit"
  // implicit: max |ΔT_wall| between iterations. It must sit above the heater's own solver noise
  // (about heater.solver.rtol × the temperature rise), or no iteration can meet it.
  double tolerance_K = 1e-4;
  int max_iterations = 50;                 // implicit: per window
  double initial_relaxation = 0.5;         // implicit: Aitken's first ω
};

class CouplingFailure : public std::runtime_error {
 public:
  CouplingFailure(const std::string& what, double time_s) : std::runtime_error(what), time_s_(time_s) {}
  double time_s() const { return time_s_; }

 private:
  double time_s_;
};

// What one window did, and the running audit.
struct WindowReport {
  int iterations = 0;
  double residual_K = 0.0;          // implicit: last max |ΔT_wall|; explicit: 0
  double fluid_heat_J_m = 0.0;      // heat into the fluid through the coupled wall this window
  double heater_heat_J_m = 0.0;     // heat out of the heater's top face this window
};

class CouplingScheme {
 public:
  virtual ~CouplingScheme() = default;
  // One window, from the heater's time to t_end_s (one fluid step): both modules end there.
  // Throws CouplingFailure and the modules' own failures.
  virtual WindowReport advance(double t_end_s) = 0;
};

std::unique_ptr<CouplingScheme> make_coupling_scheme(const CouplingConfig& config, heater::HeaterSolver& heater,
                                                     fluid::FluidSolver& fluid, const WallExchanger& exchanger);

}  // namespace boilcht::coupling

// Shared helpers of the heater tests: configurations and run loops that assert the energy
// balance (test 5: energy_balance_rel <= 1e-6 in every run) at every output time.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "boilcht/heater/heater.hpp"

namespace boilcht::heater::testing {

inline constexpr double kBalanceTolerance = 1e-6;

inline Layer layer(const char* name, double thickness, int cells, double rho, double c, double k,
                   bool heated, double grading = 1.0) {
  Layer l;
  l.name = name;
  l.thickness_m = thickness;
  l.cells = cells;
  l.density_kg_m3 = rho;
  l.specific_heat_J_kgK = c;
  l.conductivity_W_mK = k;
  l.heated = heated;
  l.grading_ratio = grading;
  return l;
}

inline FaceConfig face_temperature(double t) {
  FaceConfig f;
  f.bc = FaceBc::temperature;
  f.temperature_K = t;
  return f;
}
inline FaceConfig face_convection(double h, double ambient) {
  FaceConfig f;
  f.bc = FaceBc::convection;
  f.htc_W_m2K = h;
  f.ambient_K = ambient;
  return f;
}

// Advance through `outputs` equally spaced times up to t_end, checking at each that the time
// was landed on exactly and that the energy balance holds. Returns the peak T_max seen.
inline double run_checking_balance(HeaterSolver& h, double t_end, int outputs) {
  double peak = h.max_temperature();
  for (int k = 1; k <= outputs; ++k) {
    const double t = t_end * k / outputs;
    h.advance_to(t);
    EXPECT_EQ(h.time(), t);
    const EnergyLedger e = h.energy();
    EXPECT_LE(e.balance_rel(), kBalanceTolerance) << "at t = " << t;
    peak = std::max(peak, h.max_temperature());
  }
  return peak;
}

inline void print_statistics(const char* label, const HeaterSolver& h) {
  const SolverStatistics s = h.statistics();
  std::printf(
      "[stats] %-34s steps %ld  rhs %ld  jac %ld  setups %ld  lin.iters %ld  newton %ld  "
      "err.fails %ld  conv.fails %ld  reinits %ld  balance_rel %.2e\n",
      label, s.steps, s.rhs_evaluations, s.jacobian_evaluations, s.linear_setups,
      s.linear_iterations, s.nonlinear_iterations, s.error_test_failures,
      s.nonlinear_convergence_failures, s.reinits, h.energy().balance_rel());
}

}  // namespace boilcht::heater::testing

// Test support: the Hysing et al. (2009) rising-bubble benchmark (verification.md §4.1): domain
// [0, 1] × [0, 2], R = 0.25 at (0.5, 0.5), ρ_l = 1000, μ_l = 10, g = 0.98, no-slip bottom/top,
// free-slip sides, the box full (no free surface), sound speed 500 in both phases (Mach 5e-4);
// case 1: ρ_v 100, μ_v 1, σ 24.5 (with viscous_stress "full", as cases/rising_bubble_hysing1.toml);
// case 2: ρ_v 1, μ_v 0.1, σ 1.96 (cases/rising_bubble_hysing2.toml).
#pragma once

#include "boilcht/fluid/fluid.hpp"
#include "two_phase_blocks.hpp"

namespace boilcht::fluid::testing {

inline FluidConfig hysing_bubble(int test_case, int per_unit) {
  FluidConfig c;
  c.domain = {0.0, 0.0, 1.0, 2.0};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.left.kind = c.right.kind = WallKind::free_slip;  // Hysing: free-slip vertical walls
  c.gravity_y_m_s2 = -0.98;
  c.threads = 1;
  c.liquid.density_kg_m3 = 1000.0;
  c.liquid.viscosity_Pa_s = 10.0;
  c.liquid.sound_speed_m_s = 500.0;
  c.vapour.density_kg_m3 = test_case == 1 ? 100.0 : 1.0;
  c.vapour.viscosity_Pa_s = test_case == 1 ? 1.0 : 0.1;
  c.vapour.sound_speed_m_s = 500.0;
  c.surface_tension_N_m = test_case == 1 ? 24.5 : 1.96;
  // Case 1: (∇u)ᵀ·∇μ at the interface (without it: circularity 0.847 of 0.9013); at ratio 1000
  // the explicit term blew up at t = 0.02.
  if (test_case == 1) c.viscous_stress = ViscousStress::full;
  c.blocks = disc_in_box(Phase::vapour, 0.5, 0.5, 0.25, c.domain, 293.15);
  c.spacing_m = 1.0 / per_unit;
  return c;
}

}  // namespace boilcht::fluid::testing

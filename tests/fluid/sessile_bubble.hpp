// Test support: the sessile steam bubble of test_contact_angle.cpp (a half-disc of R0 = 0.5 mm on
// the bottom wall of a closed 2.5 mm × 1 mm box, gravity off, liquid viscosity 100 × water's, ALE
// motion without point population) with the given vapour density, contact angle and spacing. Used
// by test_contact_angle and test_linear_stability.
#pragma once

#include "boilcht/fluid/fluid.hpp"
#include "two_phase_blocks.hpp"

namespace boilcht::fluid::testing {

inline constexpr double kSessileRadius_m = 0.5e-3;

inline FluidConfig sessile_bubble_config(double vapour_density, double theta_deg, double dr) {
  const double r0 = kSessileRadius_m, width = 5.0 * r0, height = 2.0 * r0, t_sat = water::kSaturation1atm.temperature_K;
  FluidConfig c;
  c.domain = {0.0, 0.0, width, height};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.gravity_y_m_s2 = 0.0;
  // Saturated water at 1 atm (IAPWS-95), viscosity × 100 (see test_contact_angle.cpp).
  c.liquid = water::kSaturation1atm.liquid;
  c.liquid.viscosity_Pa_s *= 100.0;
  c.vapour.density_kg_m3 = vapour_density;
  c.spacing_m = dr;
  c.threads = 1;
  c.contact_angle_deg = theta_deg;
  // ALE, population off: the bulk points shifted toward uniform spacing (fluid.ale).
  c.motion = Motion::ale;
  c.ale.insert_spacing_ratio = c.ale.merge_spacing_ratio = 0.0;
  // Centred on the wall surface: a half-disc.
  c.blocks = disc_in_box(Phase::vapour, 0.5 * width, 0.0, r0, c.domain, t_sat);
  return c;
}

}  // namespace boilcht::fluid::testing

// Accuracy against cost for the fluid (the MPS core's speed/accuracy trade; label "bench", not
// run by default). Prints three tables:
//  1. Dam break (Martin & Moyce geometry, a = 5 cm) over resolution a/Δr × pressure tolerance:
//     the largest front difference from the finest run (a/Δr = 80, tolerance 1e-8) and from the
//     experiment over its reference times T ≤ 3, steps, PCG iterations per step, CPU time and
//     particle-steps per second (all particles, one thread).
//     Then the same for the MPS-MAFL motions at the default tolerance: Lagrangian, ALE with the
//     default wall extension and ALE with the slip one, with the Martin & Moyce fit after the
//     best constant delay (dam_break_front.hpp, best_time_shift).
//  2. Conduction next to a suddenly heated wall over Δr × the thermal time-step factor: the
//     largest error against the erf solution, the observed order between successive Δr, the
//     energy balance, steps and CPU time.
//  3. Static steam bubble (R = 0.5 mm; 400 / 1000 / 2800 steps at R/Δr = 5 / 10 / 20, the same
//     physical time at the capillary Δt ∝ Δr^1.5) over density ratio × R/Δr × the closed-box
//     pressure compatibility: the Laplace-jump error (time mean over steps 501–1000), the
//     parasitic capillary number, the centroid drift and CPU time (R/Δr = 5 is under-resolved:
//     the bubble leaves the centre or the run breaks down, and the jump reads nan or huge).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "conduction_erf.hpp"
#include "dam_break_front.hpp"
#include "static_bubble.hpp"

namespace dam = boilcht::fluid::testing;

namespace {

void dam_break_table() {
  const double a = 0.05;
  const std::vector<dam::FrontPoint> ref = dam::martin_moyce(BOILCHT_REFERENCE_DIR, 3.0);
  std::vector<double> experiment;
  for (const dam::FrontPoint& r : ref) experiment.push_back(r.Z);
  boilcht::fluid::FluidConfig finest = dam::dam_break_tank(a, 80);
  finest.pressure.tolerance = 1e-8;
  const dam::FrontRun best = dam::dam_break_front(finest, a, ref);
  std::printf("dam break, reference a/dr = 80, tolerance 1e-8: %zu particles, %ld steps, %.1f CPU s; "
              "max |Z/Z_MM - 1| = %.4f\n\n", best.particles, best.steps, best.cpu_s,
              dam::max_relative_difference(best.Z, experiment));
  std::printf("| a/dr | tolerance | max front diff. from the reference | max front diff. from Martin-Moyce | "
              "steps | PCG iterations/step | CPU s | particle-steps per CPU s |\n|---|---|---|---|---|---|---|---|\n");
  for (const int per_a : {10, 20, 40}) {
    for (const double tol : {1e-4, 1e-6, 1e-8}) {
      boilcht::fluid::FluidConfig c = dam::dam_break_tank(a, per_a);
      c.pressure.tolerance = tol;
      try {
        const dam::FrontRun r = dam::dam_break_front(c, a, ref);
        std::printf("| %d | %.0e | %.4f | %.4f | %ld | %.1f | %.2f | %.3g |\n", per_a, tol,
                    dam::max_relative_difference(r.Z, best.Z), dam::max_relative_difference(r.Z, experiment),
                    r.steps, static_cast<double>(r.pressure_iterations) / r.steps, r.cpu_s,
                    static_cast<double>(r.particles) * r.steps / r.cpu_s);
      } catch (const boilcht::fluid::FluidFailure& e) {
        std::printf("| %d | %.0e | failed: %s | | | | | |\n", per_a, tol, e.what());
      }
      std::fflush(stdout);
    }
  }
  std::printf("\n| motion | a/dr | max front diff. from the reference | Martin-Moyce, best delay: dT, max diff. | "
              "steps | CPU s | particle-steps per CPU s |\n|---|---|---|---|---|---|---|\n");
  using boilcht::fluid::Motion;
  using boilcht::fluid::WallExtension;
  struct MotionCase {
    const char* label;
    Motion motion;
    WallExtension wall_extension;
  };
  for (const MotionCase m : {MotionCase{"lagrangian", Motion::lagrangian, WallExtension::mirror},
                             MotionCase{"ale", Motion::ale, WallExtension::mirror},
                             MotionCase{"ale, slip wall extension", Motion::ale, WallExtension::slip}}) {
    for (const int per_a : {10, 20, 40}) {
      boilcht::fluid::FluidConfig c = dam::dam_break_tank(a, per_a);
      c.motion = m.motion;
      c.ale.wall_extension = m.wall_extension;
      try {
        const dam::FrontRun r = dam::dam_break_front(c, a, ref);
        const dam::TimeShift shift = dam::best_time_shift(r.trace, ref);
        std::printf("| %s | %d | %.4f | %.3f, %.4f | %ld | %.2f | %.3g |\n", m.label, per_a,
                    dam::max_relative_difference(r.Z, best.Z), shift.delay, shift.worst, r.steps, r.cpu_s,
                    static_cast<double>(r.particles) * r.steps / r.cpu_s);
      } catch (const boilcht::fluid::FluidFailure& e) {
        std::printf("| %s | %d | failed: %s | | | | |\n", m.label, per_a, e.what());
      }
      std::fflush(stdout);
    }
  }
}

void conduction_table() {
  std::printf("\n| dr mm | diffusion factor | max error vs erf | observed order | energy balance | steps | CPU s |\n"
              "|---|---|---|---|---|---|---|\n");
  for (const double factor : {0.5, 0.25}) {
    double previous = 0.0;
    for (const double dr : {2e-3, 1e-3, 0.5e-3}) {
      const dam::ConductionResult r = dam::conduction_erf(dr, boilcht::fluid::LaplacianNormalisation::reference, factor);
      const std::string order = previous > 0.0 ? std::to_string(std::log2(previous / r.error)).substr(0, 5) : "-";
      std::printf("| %.1f | %.2f | %.2e | %s | %.1e | %d | %.2f |\n", 1e3 * dr, factor, r.error, order.c_str(),
                  r.balance, r.steps, r.cpu_s);
      std::fflush(stdout);
      previous = r.error;
    }
  }
}

}  // namespace

void static_bubble_table() {
  std::printf("\n| rho_l/rho_v | R/dr | compatibility | mean dp/(sigma/R) - 1 | Ca | drift/dr | Voronoi area change | CPU s |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const double ratio : {10.0, 1000.0, 1603.5}) {
    for (const int per_radius : {5, 10, 20}) {
      for (const auto compatibility : {boilcht::fluid::Compatibility::none, boilcht::fluid::Compatibility::mean_free}) {
        const std::string label(boilcht::fluid::name_of(compatibility));
        try {
          // The same physical time at every R/Δr: the capillary Δt scales as Δr^1.5 (1000 steps at 10).
          const int steps = 100 * static_cast<int>(std::lround(10.0 * std::pow(per_radius / 10.0, 1.5)));
          const dam::BubbleResult r = dam::static_bubble(ratio, per_radius, compatibility, steps);
          std::printf("| %g | %d | %s | %+.4f | %.2e | %.3f | %+.4f | %.1f |\n", ratio, per_radius, label.c_str(),
                      r.mean_dp_rel, r.ca, r.drift_dr, r.voronoi_area_change, r.cpu_s);
        } catch (const boilcht::fluid::FluidFailure& e) {
          std::printf("| %g | %d | %s | failed: %s | | | | |\n", ratio, per_radius, label.c_str(), e.what());
        }
        std::fflush(stdout);
      }
    }
  }
}

int main() {
  static_bubble_table();
  conduction_table();
  std::printf("\n");
  dam_break_table();
  return 0;
}

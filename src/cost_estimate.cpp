#include "cost_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace boilcht {

namespace {

// A rough count of BDF steps: a start-up cost that grows with the number of decades between the
// fastest cell diffusion time and the run, plus a cost per e-fold of the power for the local
// error rtol (BDF of order ~3-5: steps per unit of ln q scale as rtol^(-1/4)). The constants
// were fitted by hand to the three heater scenes (measured 193 / 203 / 297 steps; estimated
// 204 / 166 / 242): good to a factor of about 1.5, which is all `check` promises.
double estimated_cvode_steps(const heater::HeaterConfig& h, const RunConfig& run) {
  double fastest = run.end_time_s;
  for (const auto& layer : h.layers) {
    const double dy = layer.thickness_m / layer.cells;
    const double alpha = layer.conductivity_W_mK / (layer.density_kg_m3 * layer.specific_heat_J_kgK);
    fastest = std::min(fastest, dy * dy / alpha);
  }
  const double decades = std::max(0.0, std::log10(run.end_time_s / fastest));
  double e_folds = 1.0;
  if (h.power.shape == heater::PowerShape::exponential) e_folds += run.end_time_s / h.power.period_s;
  if (h.power.shape == heater::PowerShape::table) e_folds += static_cast<double>(h.power.table_time_s.size());
  return 30.0 * (1.0 + decades) + 0.4 * e_folds * std::pow(h.solver.rtol, -0.25);
}

}  // namespace

double fluid_diffusion_dt(const fluid::FluidConfig& f) {
  // Explicit diffusion limit of method.md §7 with the seed kernel's lattice λ = 2.38 Δr² (r_e = 3.1 Δr).
  const double alpha = f.liquid.conductivity_W_mK / (f.liquid.density_kg_m3 * f.liquid.specific_heat_J_kgK);
  const double nu = f.liquid.viscosity_Pa_s / f.liquid.density_kg_m3;
  return std::min(f.time_step.max_s, f.time_step.diffusion_factor * 2.38 * f.spacing_m * f.spacing_m / (4.0 * std::max(alpha, nu)));
}

std::string cost_estimate(const Scene& scene) {
  std::string out = "# cost estimate\n";
  const double frames = std::floor(scene.run.end_time_s / scene.run.output_interval_s + 1e-9) + 1.0;
  out += fmt::format("#   output frames: {:.0f}\n", frames);
  if (scene.heater) {
    const auto& h = *scene.heater;
    long rows = 0;
    for (const auto& layer : h.layers) rows += layer.cells;
    const long cells = rows * h.cells_x;
    out += fmt::format("#   heater cells: {} ({} x {})\n", cells, h.cells_x, rows);
    // The ODE state: one temperature per cell, the energy through each top and bottom face cell
    // and the generated energy.
    out += fmt::format("#   heater unknowns: {} temperatures + {} energy integrals\n", cells, 2 * h.cells_x + 1);
    if (!scene.fluid) {
      out += fmt::format("#   CVODE steps (rough estimate): {:.0f}\n", estimated_cvode_steps(h, scene.run));
    }
  }
  if (scene.fluid) {
    const auto& f = *scene.fluid;
    double area = 0.0;
    for (const auto& b : f.blocks) area += (b.region.x_max - b.region.x_min) * (b.region.y_max - b.region.y_min);
    const double particles = area / (f.spacing_m * f.spacing_m);
    const double dt = fluid_diffusion_dt(f);
    out += fmt::format("#   fluid particles: about {:.0f} (fluid only; walls and dummies add a layer of r_e around)\n",
                       particles);
    out += fmt::format("#   fluid time step: at most {:.3e} s from diffusion (the flow's CFL limit comes on top)\n", dt);
    const double steps = std::ceil(scene.run.end_time_s / dt);
    out += fmt::format("#   fluid steps: about {:.0f}\n", steps);
    if (scene.heater) {
      // Each coupling window restarts BDF (the wall flux jumps): measured ~9 CVODE steps per window
      // on the standard coupled scenes.
      const bool implicit = scene.coupling.scheme == "serial-implicit";
      const double passes = implicit ? 2.5 : 1.0;  // implicit: iterations per window, measured 2-4
      out += fmt::format("#   coupling windows: about {:.0f}; heater CVODE steps about {:.0f}{}\n", steps,
                         9.0 * steps * passes, implicit ? " (at ~2.5 coupling iterations per window)" : "");
    }
  } else if (scene.boiling_curve) {
    out += "#   fluid particles: 0 (physics.fluid = \"boiling_curve\": a wall law on the heater's face)\n";
  } else {
    out += "#   fluid particles: 0 (physics.fluid = \"none\")\n";
  }
  return out;
}

}  // namespace boilcht

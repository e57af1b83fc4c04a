#include "resource_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <unistd.h>

#include "cost_estimate.hpp"
#include "errors.hpp"

namespace boilcht {

namespace {

// Peak resident memory, measured with /usr/bin/time -v (cases/README.md, "Memory estimate"):
// the executable and its libraries, and the growth per particle (all kinds, MPS step and VTK
// frame) and per heater cell (CVODE, KLU factors, VTK frame).
// Dam break, 15.7k to 216k particles: 2.74-2.83 KiB a particle, 27 MB at none; heater step-power
// scene, 12k to 48k cells: 1.08 KiB a cell. Rounded up.
constexpr double base_bytes = 40.0e6;
constexpr double bytes_per_particle = 3.0e3;
constexpr double bytes_per_heater_cell = 1.2e3;
// A timeseries row (text, up to ~35 columns), a .pvd entry and an output time.
constexpr double bytes_per_frame = 1.0e3;

// Sites of the lattice x_min + (i + 1/2) Δr along one side of the domain.
double lattice_sites(double length_m, double spacing_m) { return std::ceil(length_m / spacing_m - 1e-9); }

double block_area(const fluid::FluidBlock& b, const fluid::Rect& d) {
  if (b.shape == fluid::FluidBlock::Shape::circle) return std::numbers::pi * b.radius_m * b.radius_m;
  if (b.shape == fluid::FluidBlock::Shape::film) return fluid::film_area_m2(b, d);
  const double w = std::min(b.region.x_max, d.x_max) - std::max(b.region.x_min, d.x_min);
  const double h = std::min(b.region.y_max, d.y_max) - std::max(b.region.y_min, d.y_min);
  return std::max(0.0, w) * std::max(0.0, h);
}

std::string gigabytes(double bytes) { return fmt::format("{:.3g} GB", bytes / 1e9); }

}  // namespace

ResourceEstimate estimate_resources(const Scene& scene) {
  ResourceEstimate e;
  e.frames = std::floor(scene.run.end_time_s / scene.run.output_interval_s + 1e-9) + 1.0;
  if (scene.heater) {
    double rows = 0.0;
    for (const auto& layer : scene.heater->layers) rows += layer.cells;
    e.heater_cells = rows * scene.heater->cells_x;
  }
  if (scene.fluid) {
    const fluid::FluidConfig& f = *scene.fluid;
    const fluid::Rect& d = f.domain;
    const double dr = f.spacing_m;  // graded: the finest row, so an upper bound
    const double nx = lattice_sites(d.x_max - d.x_min, dr), ny = lattice_sites(d.y_max - d.y_min, dr);
    double fluid = 0.0;
    for (const auto& b : f.blocks) fluid += std::ceil(block_area(b, d) / (dr * dr)) + 1.0;
    e.fluid_particles = std::min(fluid, nx * ny);
    // Wall + dummy layers (at most ceil of the largest kernel ratio) on the sides present.
    const double layers = std::ceil(std::max(f.re_number_density, f.re_laplacian));
    const double lb = f.bottom.present ? layers : 0.0, lt = f.top.present ? layers : 0.0;
    const double ll = f.left.present ? layers : 0.0, lr = f.right.present ? layers : 0.0;
    e.solid_particles = (nx + ll + lr) * (ny + lb + lt) - nx * ny;
    e.fluid_steps = scene.run.end_time_s / fluid_diffusion_dt(f);
  }
  if (scene.heater && scene.heater->solver.max_step_s > 0.0) {
    e.heater_steps = scene.run.end_time_s / scene.heater->solver.max_step_s;
  }
  e.peak_memory_bytes = base_bytes + bytes_per_particle * (e.fluid_particles + e.solid_particles) +
                        bytes_per_heater_cell * e.heater_cells + bytes_per_frame * e.frames;
  return e;
}

void refuse_beyond_limits(const Scene& scene, const ResourceEstimate& e, double max_memory_bytes,
                          double max_steps) {
  const std::string file = scene.file.string();
  if (e.frames > max_output_frames) {
    throw InputError(fmt::format("{}: run.output_interval_s: {:.3g} output frames (end_time_s / output_interval_s "
                                 "+ 1) exceed the limit of {:.0f}",
                                 file, e.frames, max_output_frames));
  }
  if (e.fluid_steps > max_steps) {
    const bool capped = scene.fluid->time_step.max_s <= fluid_diffusion_dt(*scene.fluid);
    throw InputError(fmt::format("{}: {}: the fluid would take at least {:.3g} steps (end_time_s / {:.3g} s), "
                                 "above the limit of {:.3g} (--max-steps)",
                                 file, capped ? "fluid.time_step.max_s" : "fluid.time_step.diffusion_factor",
                                 e.fluid_steps, scene.run.end_time_s / e.fluid_steps, max_steps));
  }
  if (e.heater_steps > max_steps) {
    throw InputError(fmt::format("{}: heater.solver.max_step_s: CVODE would take at least {:.3g} steps "
                                 "(end_time_s / max_step_s), above the limit of {:.3g} (--max-steps)",
                                 file, e.heater_steps, max_steps));
  }
  if (e.peak_memory_bytes <= max_memory_bytes) return;
  // Blame what dominates: the particles (fluid.spacing_m) or the heater cells.
  const double particle_bytes = bytes_per_particle * (e.fluid_particles + e.solid_particles);
  const double cell_bytes = bytes_per_heater_cell * e.heater_cells;
  const double frame_bytes = bytes_per_frame * e.frames;
  std::string key, what;
  if (particle_bytes >= cell_bytes && particle_bytes >= frame_bytes) {
    key = "fluid.spacing_m";
    what = fmt::format("{:.3g} particles at this spacing over fluid.domain and fluid.blocks ({:.3g} fluid, {:.3g} "
                       "wall and dummy)",
                       e.fluid_particles + e.solid_particles,
                       e.fluid_particles, e.solid_particles);
  } else if (cell_bytes >= frame_bytes) {
    key = "heater.layers[].cells, heater.cells_x";
    what = fmt::format("{:.3g} heater cells", e.heater_cells);
  } else {
    key = "run.output_interval_s";
    what = fmt::format("{:.3g} output frames", e.frames);
  }
  throw InputError(fmt::format("{}: {}: {} need about {} of memory at peak, above the limit of {} "
                               "(raise it with --max-memory-GB)",
                               file, key, what, gigabytes(e.peak_memory_bytes), gigabytes(max_memory_bytes)));
}

double machine_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 8.0e9;
}

}  // namespace boilcht

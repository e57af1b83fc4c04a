// What a run will hold before it allocates anything: output frames, heater cells, particles and
// peak memory, and the refusal (exit 2, naming the key) of a scene beyond the limits.
#pragma once

#include "scene.hpp"

namespace boilcht {

// Each frame writes its own VTK files and timeseries.csv is rewritten whole at every row.
constexpr double max_output_frames = 1.0e5;
// Default of --max-steps (fluid steps, or end_time_s / heater.solver.max_step_s): 1e9 is a day of
// the smallest scene's steps, and 1e5 times the longest shipped run's.
constexpr double default_max_steps = 1.0e9;

struct ResourceEstimate {
  double frames = 0.0;            // rows of timeseries.csv (t = 0 included)
  double heater_cells = 0.0;
  double fluid_particles = 0.0;   // fluid (upper bound: every block at spacing_m, overlaps counted twice)
  double solid_particles = 0.0;   // wall and dummy layers around the domain
  double peak_memory_bytes = 0.0;
  double fluid_steps = 0.0;       // at least (end_time_s over the diffusion limit and time_step.max_s)
  double heater_steps = 0.0;      // at least (end_time_s / heater.solver.max_step_s), 0 when unbounded
};

ResourceEstimate estimate_resources(const Scene& scene);

// Throws InputError naming the key to change and the estimate.
void refuse_beyond_limits(const Scene& scene, const ResourceEstimate& estimate, double max_memory_bytes,
                          double max_steps);

// Physical memory of this machine (the default of --max-memory-GB).
double machine_memory_bytes();

}  // namespace boilcht

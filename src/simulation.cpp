#include "simulation.hpp"

#include <boilcht/heater/heater.hpp>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "errors.hpp"
#include "output/atomic_file.hpp"
#include "output/heater_frame.hpp"
#include "output/pvd_collection.hpp"
#include "output/timeseries.hpp"
#include "progress.hpp"
#include "run_log.hpp"

namespace boilcht {

namespace {

// Output times: 0, Δ, 2Δ, ... and end_time_s itself when it is not a multiple of Δ.
std::vector<double> output_times(const RunConfig& run) {
  std::vector<double> times;
  const long n = static_cast<long>(std::floor(run.end_time_s / run.output_interval_s + 1e-9));
  for (long k = 0; k <= n; ++k) times.push_back(std::min(run.end_time_s, k * run.output_interval_s));
  if (run.end_time_s - times.back() > 1e-9 * run.end_time_s) times.push_back(run.end_time_s);
  return times;
}

const std::vector<std::string> heater_columns = {
    "time_s",           "power_density_W_m3",  "heater_T_max_K",    "heater_T_mean_K",
    "wall_T_mean_K",    "wall_T_max_K",        "wall_heat_flux_W_m2", "energy_generated_J_m",
    "energy_stored_J_m", "energy_out_J_m",     "energy_balance_rel", "heater_cvode_steps"};

std::vector<double> heater_row(const heater::HeaterSolver& h) {
  const double t = h.time();
  const std::vector<double> wall = h.top_face_temperature();
  double wall_mean = 0.0, wall_max = wall.front();
  const auto& xf = h.mesh().x_faces_m;
  for (std::size_t i = 0; i < wall.size(); ++i) {
    wall_mean += wall[i] * (xf[i + 1] - xf[i]);
    wall_max = std::max(wall_max, wall[i]);
  }
  wall_mean /= xf.back() - xf.front();
  const heater::EnergyLedger e = h.energy();
  return {t,
          h.power_density(t),
          h.max_temperature(),
          h.mean_temperature(),
          wall_mean,
          wall_max,
          h.wall_heat_flux_W_m2(),
          e.generated_J_m,
          e.stored_J_m,
          e.out_J_m(),
          e.balance_rel(),
          static_cast<double>(h.statistics().steps)};
}

std::string resolved_text(const Scene& scene) {
  std::ostringstream out;
  out << "# boilcht " << BOILCHT_VERSION << ": " << scene.file.string()
      << " as run, every default filled in\n"
      << scene.resolved << "\n";
  return out.str();
}

}  // namespace

void run_simulation(const Scene& scene, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<heater::HeaterSolver> heater;
  if (scene.heater) {
    try {
      heater.emplace(*scene.heater);
    } catch (const heater::ConfigError& e) {
      throw InputError(fmt::format("{}: heater: {}", scene.file.string(), e.what()));
    }
  }

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir / "heater", ec);
  if (ec) throw InputError(fmt::format("{}: cannot create the output folder ({})", options.out_dir.string(), ec.message()));
  output::write_file_atomically(options.out_dir / "scene.resolved.toml", resolved_text(scene));

  RunLog log(options.out_dir / "run.log");
  log.line(fmt::format("boilcht {}", BOILCHT_VERSION));
  log.line(fmt::format("command: {}", options.command_line));
  log.line(fmt::format("scene: {}", scene.file.string()));
  log.line(fmt::format("threads: {}", options.threads));
  log.line(fmt::format("physics: heater = {}, fluid = \"{}\"", scene.physics.heater, scene.physics.fluid));

  output::Timeseries series(options.out_dir / "timeseries.csv", heater_columns);
  output::PvdCollection heater_pvd(options.out_dir / "heater.pvd");
  Progress progress(scene.run.end_time_s, options.quiet);

  const std::vector<double> times = output_times(scene.run);
  for (std::size_t frame = 0; frame < times.size(); ++frame) {
    const double t = times[frame];
    if (heater) {
      try {
        if (frame > 0) heater->advance_to(t);
      } catch (const heater::SolverFailure& e) {
        progress.finish();
        const std::string what = fmt::format("heater: {} (at t = {:.9g} s, between output frames {} and {})",
                                             e.what(), e.time_s(), frame - 1, frame);
        log.line("FAILED: " + what);
        log.statistics(heater->statistics());
        log.flush();
        throw RunFailure(what);
      }
      series.append(heater_row(*heater));
      const std::string name = fmt::format("heater/heater_{:06d}.vtr", frame);
      output::write_heater_frame(options.out_dir / name, *heater);
      heater_pvd.add_frame(t, name);
    }
    if (heater) {
      const heater::SolverStatistics stats = heater->statistics();
      progress.update(t, stats.steps, stats.last_step_s);
    }
  }
  progress.finish();

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (heater) {
    log.statistics(heater->statistics());
    const heater::EnergyLedger e = heater->energy();
    log.line(fmt::format("energy: generated {:.9e} J/m, stored {:.9e} J/m, out {:.9e} J/m (top {:.9e}, bottom {:.9e}), "
                         "balance_rel {:.3e}",
                         e.generated_J_m, e.stored_J_m, e.out_J_m(), e.out_top_J_m, e.out_bottom_J_m, e.balance_rel()));
  }
  log.line(fmt::format("frames: {}", times.size()));
  log.line(fmt::format("wall time: {:.3f} s", wall_s));
  log.flush();
}

}  // namespace boilcht

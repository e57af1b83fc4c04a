// The run's side of wall nucleation (issue #24, [fluid.nucleation]): the sites stepped after every
// fluid step, the events dated, and the nucleation columns of timeseries.csv and entries of
// summary.json (cases/README.md, "Nucleation outputs").
#pragma once

#include <boilcht/coupling/boiling_curve.hpp>
#include <boilcht/coupling/nucleation_sites.hpp>
#include <boilcht/fluid/fluid.hpp>

#include <optional>
#include <string>
#include <vector>

#include "output/summary.hpp"

namespace boilcht {

// The wall's regime from the fluid alone: film when vapour covers ≥ 90 % of the first particle
// row over the wall, transition from 50 %, nucleate while any vapour touches it, natural
// convection when the liquid's largest speed carries heat across the thermal layer faster than
// conduction (Péclet u δ_t / α_l > 1), conduction otherwise.
struct WallRegime {
  double first_row_void_fraction = 0.0;
  bool vapour_on_wall = false;
  double peclet = 0.0;
};
coupling::BoilingMode boiling_mode_of(const WallRegime& wall);

// The fluid's mass (liquid + vapour) against its initial mass and the seed bubbles' net mass
// (vapour inserted − liquid removed), relative to the initial mass: 0 to round-off.
double fluid_mass_balance_rel(const fluid::FluidSolver& fluid, double initial_mass_kg_m);

class NucleationRun {
 public:
  NucleationRun(const coupling::NucleationConfig& config, const fluid::FluidConfig& fluid_config,
                const fluid::FluidSolver& fluid, double bulk_temperature_K, bool heater_present);

  // After every fluid step of dt ending at t.
  void after_step(double t_s, double dt_s, fluid::FluidSolver& fluid);

  std::vector<std::string> columns() const;
  static std::vector<std::string> text_columns() { return {"boiling_mode"}; }
  // One row at t: wall_flux_W_m2 is the mean flux into the fluid over the last step; the wall's
  // mean and largest temperature are the heater face's when given (coupled: the particles carry
  // the face temperature of the window's start), else the bottom wall layer's.
  struct WallTemperatures {
    double mean_K, max_K;
  };
  std::vector<double> row(const fluid::FluidSolver& fluid, double wall_flux_W_m2,
                          std::optional<WallTemperatures> face = std::nullopt);
  std::vector<std::string> text_row() const { return {coupling::boiling_mode_name(mode_)}; }
  void summarise(output::Summary& summary) const;

  // For a checkpoint (appended to the run's totals), and back.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);
  std::size_t state_size() const;

 private:
  coupling::NucleationConfig config_;
  const fluid::water::Saturation& saturation_ = fluid::water::kSaturation1atm;
  fluid::FluidConfig fluid_config_;
  coupling::NucleationSites sites_;
  double bulk_temperature_K_;
  bool heater_present_;
  double initial_mass_kg_m_;
  coupling::BoilingMode mode_ = coupling::BoilingMode::conduction;
  coupling::BoilingMode most_advanced_mode_ = coupling::BoilingMode::conduction;  // over the rows
  // Counts and dates of the events since t = 0 (NaN: none yet), running maxima over the rows.
  double nucleations_ = 0.0, departures_ = 0.0, collapses_ = 0.0;
  double first_nucleation_s_, first_departure_s_, first_collapse_s_, last_departure_s_, last_collapse_s_;
  double onset_s_, film_s_;
  double largest_radius_m_ = 0.0, largest_void_fraction_ = 0.0, largest_superheat_K_;
};

}  // namespace boilcht

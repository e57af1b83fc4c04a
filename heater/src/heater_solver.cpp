// HeaterSolver: configuration check, grid, operator and CVODE integrator behind a pImpl, plus
// the read-outs (temperatures, energies, face values) the run driver and the coupling need.
#include <algorithm>
#include <cmath>
#include <limits>

#include "boilcht/heater/heater.hpp"
#include "conduction_operator.hpp"
#include "config_checks.hpp"
#include "cvode_integrator.hpp"
#include "heater_mesh.hpp"

namespace boilcht::heater {
namespace {

const HeaterConfig& checked(const HeaterConfig& c) {
  check_heater_config(c);
  return c;
}

double table_start(const PowerConfig& p) {
  return p.shape == PowerShape::table ? p.table_time_s.front()
                                      : -std::numeric_limits<double>::infinity();
}
double table_end(const PowerConfig& p) {
  return p.shape == PowerShape::table ? p.table_time_s.back()
                                      : std::numeric_limits<double>::infinity();
}

std::vector<double> initial_rise(const HeaterConfig& c, const HeaterMesh& mesh) {
  std::vector<double> theta(static_cast<std::size_t>(mesh.cells()), 0.0);
  for (int j = 0; j < mesh.ny; ++j) {
    const double start = c.layers[static_cast<std::size_t>(mesh.layer_of_row[j])].initial_temperature_K;
    if (std::isnan(start)) continue;
    for (int i = 0; i < mesh.nx; ++i) theta[static_cast<std::size_t>(mesh.cell(i, j))] = start - c.initial_temperature_K;
  }
  return theta;
}

}  // namespace

struct HeaterSolver::Impl {
  explicit Impl(const HeaterConfig& c)
      : config(checked(c)),
        ramp(config.power),
        mesh(build_heater_mesh(config)),
        op(config, mesh),
        theta0(initial_rise(config, mesh)),
        integrator(op, ramp, config.solver, table_start(config.power), table_end(config.power), theta0),
        temperature(static_cast<std::size_t>(mesh.cells()), config.initial_temperature_K),
        top_flux(static_cast<std::size_t>(mesh.nx), 0.0),
        top_energy_last(static_cast<std::size_t>(mesh.nx), 0.0) {
    ramp.power_density(0.0);  // a table must cover t = 0 (checked too: clear message there)
    refresh_temperature();
  }

  void refresh_temperature() {
    const double* y = integrator.state();
    const StateLayout& L = op.layout();
    for (int c = 0; c < L.cells; ++c) temperature[c] = config.initial_temperature_K + y[L.theta(c)];
  }

  HeaterConfig config;
  PowerRamp ramp;
  HeaterMesh mesh;
  ConductionOperator op;
  std::vector<double> theta0;         // initial rise per cell (layers with their own start)
  CvodeIntegrator integrator;
  std::vector<double> temperature;
  std::vector<double> top_flux;       // coupled top face, W/m^2
  bool top_flux_changed = false;      // the RHS jumps: restart the BDF history
  std::vector<double> top_energy_last;
};

HeaterSolver::HeaterSolver(const HeaterConfig& config) : impl_(std::make_unique<Impl>(config)) {}
HeaterSolver::~HeaterSolver() = default;

void HeaterSolver::advance_to(double t_end_s) {
  Impl& m = *impl_;
  const double t0 = m.integrator.time();
  if (!std::isfinite(t_end_s) || t_end_s < t0)
    throw SolverFailure("advance_to(" + format_number(t_end_s) + " s): must be finite and not before "
                        "the heater time " + format_number(t0) + " s", t0);
  if (t_end_s > table_end(m.config.power))
    throw ConfigError("heater.power table ends at " + format_number(table_end(m.config.power)) +
                      " s: cannot advance to " + format_number(t_end_s) + " s");
  const StateLayout& L = m.op.layout();
  std::vector<double> top_start(static_cast<std::size_t>(L.nx));
  for (int i = 0; i < L.nx; ++i) top_start[i] = m.integrator.state()[L.top_energy(i)];
  if (t_end_s == t0) {
    std::fill(m.top_energy_last.begin(), m.top_energy_last.end(), 0.0);
    return;
  }
  if (m.config.top.bc == FaceBc::law && !m.op.has_face_law())
    throw ConfigError("heater.top.bc = law: set_top_face_law must be called before advance_to");
  if (m.top_flux_changed && m.integrator.has_history()) m.integrator.reinit();
  m.top_flux_changed = false;

  // A table corner is a jump of dq/dt: land on it exactly and restart BDF there, so no step
  // straddles it (a straddling step would be rejected repeatedly or carry an O(h) error).
  try {
    for (double tc : m.ramp.corners(t0, t_end_s)) {
      m.integrator.integrate_to(tc);
      m.integrator.reinit();
    }
    if (m.integrator.time() < t_end_s) m.integrator.integrate_to(t_end_s);
  } catch (...) {
    m.refresh_temperature();
    throw;
  }
  m.refresh_temperature();

  const double* y = m.integrator.state();
  if (m.config.top.bc == FaceBc::coupled) {
    // Flux held constant over the advance: its energy is exact, flux dx dt.
    for (int i = 0; i < L.nx; ++i)
      m.top_energy_last[i] = m.top_flux[i] * m.op.top_faces()[i].length_m * (t_end_s - t0);
  } else {
    for (int i = 0; i < L.nx; ++i) m.top_energy_last[i] = y[L.top_energy(i)] - top_start[i];
  }
}

double HeaterSolver::time() const { return impl_->integrator.time(); }

void HeaterSolver::set_top_heat_flux(const std::vector<double>& flux_W_m2) {
  Impl& m = *impl_;
  if (m.config.top.bc != FaceBc::coupled)
    throw ConfigError("set_top_heat_flux needs heater.top.bc = \"coupled\"");
  if (flux_W_m2.size() != m.top_flux.size())
    throw ConfigError("set_top_heat_flux: " + std::to_string(flux_W_m2.size()) +
                      " values for " + std::to_string(m.top_flux.size()) + " top cells");
  for (double q : flux_W_m2)
    if (!std::isfinite(q)) throw ConfigError("set_top_heat_flux: non-finite heat flux");
  if (flux_W_m2 == m.top_flux) return;
  m.top_flux = flux_W_m2;
  m.op.set_top_prescribed_flux(m.top_flux);
  m.top_flux_changed = true;
}

void HeaterSolver::set_top_face_law(const FaceLaw& law) {
  Impl& m = *impl_;
  if (m.config.top.bc != FaceBc::law) throw ConfigError("set_top_face_law needs heater.top.bc = law");
  m.op.set_top_face_law(law);
}

std::vector<double> HeaterSolver::top_face_temperature() const {
  const Impl& m = *impl_;
  return m.op.top_face_temperature(m.integrator.time(), m.integrator.state());
}

HeaterCheckpoint HeaterSolver::checkpoint() const {
  const Impl& m = *impl_;
  const double* y = m.integrator.state();
  return {m.integrator.time(), std::vector<double>(y, y + m.op.layout().size()), m.top_flux};
}

void HeaterSolver::restore(const HeaterCheckpoint& saved) {
  Impl& m = *impl_;
  if (saved.top_flux_W_m2.size() != m.top_flux.size())
    throw SolverFailure("restore: the checkpoint belongs to another heater", m.integrator.time());
  m.integrator.restart_from(saved.time_s, saved.state);
  m.top_flux = saved.top_flux_W_m2;
  m.op.set_top_prescribed_flux(m.top_flux);
  m.top_flux_changed = false;
  std::fill(m.top_energy_last.begin(), m.top_energy_last.end(), 0.0);
  m.refresh_temperature();
}

std::vector<double> HeaterSolver::top_energy_last_advance() const { return impl_->top_energy_last; }

const HeaterMesh& HeaterSolver::mesh() const { return impl_->mesh; }
const HeaterConfig& HeaterSolver::config() const { return impl_->config; }
const std::vector<double>& HeaterSolver::temperature() const { return impl_->temperature; }

std::vector<double> HeaterSolver::cell_power_density(double t_s) const {
  const Impl& m = *impl_;
  const double q = m.ramp.power_density(t_s);
  std::vector<double> out(static_cast<std::size_t>(m.mesh.cells()), 0.0);
  for (int j = 0; j < m.mesh.ny; ++j)
    if (m.config.layers[m.mesh.layer_of_row[j]].heated)
      for (int i = 0; i < m.mesh.nx; ++i) out[m.mesh.cell(i, j)] = q;
  return out;
}

std::vector<double> HeaterSolver::cell_conductivity() const {
  const Impl& m = *impl_;
  std::vector<double> out(static_cast<std::size_t>(m.mesh.cells()));
  for (int j = 0; j < m.mesh.ny; ++j)
    for (int i = 0; i < m.mesh.nx; ++i)
      out[m.mesh.cell(i, j)] = m.config.layers[m.mesh.layer_of_row[j]].conductivity_W_mK;
  return out;
}

std::vector<int> HeaterSolver::cell_layer() const {
  const Impl& m = *impl_;
  std::vector<int> out(static_cast<std::size_t>(m.mesh.cells()));
  for (int j = 0; j < m.mesh.ny; ++j)
    for (int i = 0; i < m.mesh.nx; ++i) out[m.mesh.cell(i, j)] = m.mesh.layer_of_row[j];
  return out;
}

double HeaterSolver::power_density(double t_s) const { return impl_->ramp.power_density(t_s); }

double HeaterSolver::mean_temperature() const {
  const Impl& m = *impl_;
  const auto& a = m.op.area();
  double sa = 0.0, sat = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    sa += a[c];
    sat += a[c] * m.temperature[c];
  }
  return sat / sa;
}

double HeaterSolver::max_temperature() const {
  const auto& t = impl_->temperature;
  return *std::max_element(t.begin(), t.end());
}

EnergyLedger HeaterSolver::energy() const {
  const Impl& m = *impl_;
  const StateLayout& L = m.op.layout();
  const double* y = m.integrator.state();
  EnergyLedger e;
  e.generated_J_m = y[L.generated()];
  const auto& cap = m.op.capacity();
  for (int c = 0; c < L.cells; ++c) e.stored_J_m += cap[c] * (y[L.theta(c)] - m.theta0[c]);
  for (int i = 0; i < L.nx; ++i) {
    e.out_top_J_m += y[L.top_energy(i)];
    e.out_bottom_J_m += y[L.bottom_energy(i)];
  }
  return e;
}

double HeaterSolver::wall_heat_flux_W_m2() const {
  const Impl& m = *impl_;
  const std::vector<double>& flux = m.op.top_flux_out(m.integrator.time(), m.integrator.state());
  double q = 0.0;
  for (int i = 0; i < m.mesh.nx; ++i) q += flux[i] * m.op.top_faces()[i].length_m;
  return q / m.config.width_m;
}

SolverStatistics HeaterSolver::statistics() const { return impl_->integrator.statistics(); }

}  // namespace boilcht::heater

// FluidSolver: one Lagrangian MPS step as a flat list of named phases (method.md §3, step L).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <fmt/format.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

namespace {
std::string failure_message(const std::string& what, std::ptrdiff_t i, double x, double y, double t) {
  std::ostringstream s;
  s.precision(9);
  s << "fluid: " << what;
  if (i >= 0) s << " at particle " << i << " (x, y) = (" << x << ", " << y << ") m";
  s << ", t = " << t << " s";
  return s.str();
}
}  // namespace

FluidFailure::FluidFailure(const std::string& what, std::ptrdiff_t particle, double x_m, double y_m,
                           double time_s)
    : std::runtime_error(failure_message(what, particle, x_m, y_m, time_s)),
      particle_(particle), x_(x_m), y_(y_m), time_(time_s) {}

namespace {
// The configuration after validate(): the members built from it (kernels, radii) see only
// validated values, and a bad name is reported with its field, not by the kernel factory.
const FluidConfig& validated(const FluidConfig& c) {
  validate(c);
  return c;
}
}  // namespace

FluidSolver::Impl::Impl(const FluidConfig& c)
    : cfg(validated(c)), kernel(KernelType::seed), source_kernel(cfg.source_kernel),
      k_nd(cfg.re_number_density), k_lap(cfg.re_laplacian),
      k_src(cfg.re_source_density.value_or(cfg.re_number_density)) {
  free_slip_side = free_slip_sides(cfg);
  use_own_threads();
  ps = build_particles(cfg);
  if (fills_an_enclosed_domain(cfg, ps)) cfg.free_surface.detect = false;  // no particle can be P = 0
  vapour_follows_T = cfg.vapour_properties == VapourProperties::iapws;
  if (vapour_follows_T) check_vapour_table(boilcht::fluid::follow_vapour_temperature(ps, nullptr));
  if (ale.motion() == Motion::ale || cfg.phase_change.enabled) put_solids_first();
  periodicity = {cfg.periodic_x, cfg.domain.x_min, cfg.domain.x_max - cfg.domain.x_min};
  if (cfg.periodic_x)  // whole number of spacings (validated): use the lattice length exactly
    periodicity.length = std::round(periodicity.length / cfg.spacing_m) * cfg.spacing_m;
  lat_nd = lattice_values(kernel, k_nd);
  lat_lap = lattice_values(kernel, k_lap);
  lat_src = lattice_values(source_kernel, k_src);
  potential_n0 = lattice_divergence_potential(k_nd);
  potential_scale = lat_nd.n0 / kDim;
  const std::size_t n = ps.size();
  wall_heat.assign(n, 0.0);
  size_work_arrays();
  find_phases();
  search();
  compute_number_density();
  detect_free_surface();
  detect_interface();
  initial_vapour_mass = phase_mass(Phase::vapour);
}

// Work arrays of the particle count, and the search radii r_e,i + skin Δr_i (at construction,
// and after a population change or a restore that changed the count; outside the phases' loops).
void FluidSolver::Impl::size_work_arrays() {
  const std::size_t n = ps.size();
  for (auto* a : {&search_radius, &n_lap, &lam, &norm, &heat_norm, &x0, &y0, &u_star, &v_star,
                  &asym, &source_density, &jump_curvature})
    a->assign(n, 0.0);
  wall_heat.resize(n, 0.0);
  attached.assign(n, 0);
  jump_phase = ps.phase;
  for (std::size_t i = 0; i < n; ++i) update_search_radius(i);
}

// "ale": solid particles ahead of the fluid ones (stable order within each), so that inserting
// and merging fluid points never changes a solid particle's index (the coupling's wall map,
// set_wall_temperature, wall_heat_J_m). The other motions keep the layout of build_particles.
void FluidSolver::Impl::put_solids_first() {
  std::vector<std::size_t> order;
  order.reserve(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] != Kind::fluid) order.push_back(i);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::fluid) order.push_back(i);
  remap(ps, order);
}

// OpenMP's thread count is per calling thread, not per solver: a solver with another count built
// or stepped in between (a benchmark's warm-up, a second scene) must not change this one's.
void FluidSolver::Impl::use_own_threads() const {
#ifdef _OPENMP
  if (cfg.threads > 0) omp_set_num_threads(cfg.threads);
#endif
}

// Which phases the fluid holds, from its particles: a phase that appears or vanishes (phase
// change, a restored state) switches the interface, surface tension and capillary limit with it.
void FluidSolver::Impl::find_phases() {
  bool vapour = false;
  for (std::size_t i = 0; i < ps.size() && !vapour; ++i)
    vapour = ps.kind[i] == Kind::fluid && ps.phase[i] == Phase::vapour;
  two_phase = vapour;
  full_stress = two_phase && cfg.viscous_stress == ViscousStress::full;
  phase_change = two_phase && evaporation.enabled();
}

void FluidSolver::Impl::find_interface_normals() {
  if (!phase_change) return;
  const double t0 = now();
  interface_normals.compute(ps, cloud(lap_pairs), k_lap);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::evaporate(double dt) {
  if (!phase_change) return;
  const double t0 = now();
  stats.evaporated_kg_m = evaporation.transfer(ps, cloud(lap_pairs), k_lap, heat_norm, interface_normals, dt, time);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::make_vapour_particles() {
  if (!phase_change) return;
  const double t0 = now();
  if (evaporation.make_vapour_particles(ps, neighbours, periodicity, interface_normals, cfg.spacing_m)) {
    stats.particles_inserted += evaporation.created();
    stats.particles_merged += evaporation.removed();
    remap(wall_heat, evaporation.origin());  // solids first: their entries keep their index
    if (ale.motion() != Motion::lagrangian) ale.follow_population(evaporation.origin());
    size_work_arrays();
  }
  stats.t_operators += now() - t0;
}

double FluidSolver::Impl::phase_mass(Phase phase) const {
  double m = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::fluid && ps.phase[i] == phase) m += ps.mass[i];
  return m;
}

void FluidSolver::Impl::check_vapour_table(std::ptrdiff_t beyond) const {
  if (beyond < 0) return;
  const auto b = static_cast<std::size_t>(beyond);
  throw FluidFailure(fmt::format("a vapour particle at {:g} K is beyond the steam table ({:g} K) of [fluid.vapour] "
                                 "properties = \"iapws\"", ps.temperature[b], water::vapour_table_range().max_K),
                     beyond, ps.x[b], ps.y[b], time);
}

void FluidSolver::Impl::follow_vapour_temperature(double dt) {
  if (!two_phase || !vapour_follows_T) return;
  const double t0 = now();
  const std::size_t n = ps.size();
  volume_source.assign(n, 0.0);
  volume_changed.assign(n, 0);
  if (phase_change) {  // the evaporated volume first: a particle may both grow and expand
    const auto s = evaporation.volume_source();
    const auto g = evaporation.growing();
    std::copy(s.begin(), s.end(), volume_source.begin());
    std::copy(g.begin(), g.end(), volume_changed.begin());
  }
  const VapourExpansion expansion{volume_source, volume_changed, dt, std::max(cfg.re_number_density, cfg.re_laplacian)};
  check_vapour_table(boilcht::fluid::follow_vapour_temperature(ps, &expansion));
  for (std::size_t i = 0; i < n; ++i)
    if (volume_changed[i]) update_search_radius(i);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::conduct_heat(double dt) {
  const double t0 = now();
  const InterfaceCondition interface{phase_change ? &interface_normals : nullptr, evaporation.saturation_temperature_K()};
  conduction.step(ps, cloud(lap_pairs), k_lap, heat_norm, wall_heat, dt, interface, time);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::solve_pressure(double dt) {
  const Cloud c_nd = nd_cloud(), c_lap = cloud(lap_pairs);  // r*, where the number density was computed
  const CapillaryJump jump = capillary();
  const bool potential = cfg.pressure.source_density == SourceDensity::divergence_potential;
  PressureEquationInputs in{c_nd, c_lap, k_nd, k_lap, potential ? potential_n0 : lat_src.n0,
                            potential ? potential_scale : lat_src.n0, source_density, norm, heat_norm,
                            u_star, v_star, gx(), gy(), jump};
  if (two_phase && vapour_follows_T) {
    in.volume_source = volume_source;
    in.source_only = volume_changed;
  } else if (phase_change) {
    in.volume_source = evaporation.volume_source();
    in.source_only = evaporation.growing();
  }
  const PressureSolveStats s = pressure_equation.solve(ps, in, dt, time);
  stats.pressure_unknowns = s.unknowns;
  stats.pressure_iterations = s.iterations;
  stats.pressure_residual = s.residual;
  stats.t_assembly += s.t_assembly;
  stats.t_solve += s.t_solve;
}

void FluidSolver::Impl::compute_number_density(bool nd_read) {
  const double t0 = now();
  const Cloud c = cloud();
  const NumberDensityInputs in{c, neighbours, k_nd, k_lap, k_src, source_kernel,
                               cfg.pressure.source_density == SourceDensity::divergence_potential, lat_nd, lat_lap,
                               cfg.laplacian_normalisation};
  NumberDensityFields out{nd_pairs, lap_pairs, nd_weight, source_density, asym, n_lap, lam, norm, heat_norm};
  nd_weights_valid = boilcht::fluid::compute_number_density(ps, in, out, nd_read);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::capillary_curvature() {
  if (!two_phase || cfg.surface_tension_N_m <= 0.0) return;
  const double t0 = now();
  const Cloud c = cloud();
  const CurvatureInputs in{c, k_nd, k_lap, cfg.contact_angle_deg, surface_tension_options};
  curvature.step(ps, in, jump_curvature, jump_phase);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::predict(double dt) {
  const double t0 = now();
  const Cloud c_lap = cloud(lap_pairs), c_nd = cloud(nd_pairs);  // r^n, as the number density
  const PredictionInputs in{c_lap, k_lap, norm, c_nd, k_nd, full_stress, free_slip_side, gx(), gy()};
  prediction.step(ps, in, dt, u_star, v_star, x0, y0);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::detect_free_surface() {
  const Cloud c = nd_cloud();  // at the positions of the number density
  FreeSurfaceInputs in{c, k_nd, lat_nd.n0, asym, cfg.pressure.wall_pressure, cfg.free_surface};
  if (phase_change) in.interface_band = interface_normals.near;
  stats.free_surface_particles = boilcht::fluid::detect_free_surface(ps, in, attached);
}

void FluidSolver::Impl::detect_interface() {
  if (two_phase) boilcht::fluid::detect_interface(ps, cloud(nd_pairs), k_nd);  // at the number density's positions
}

void FluidSolver::Impl::collide(double dt) {
  const double t0 = now();
  collisions.step(ps, neighbours, periodicity, cfg, dt);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::correct(double dt) {
  const double t0 = now();
  const Cloud c = nd_cloud();  // r*, as the number density
  const CapillaryJump jump = capillary();
  const PressureGradientInputs in{c, k_nd, lat_nd.n0, gx(), gy(), cfg.pressure.wall_pressure, attached, jump};
  correction.step(ps, in, u_star, v_star, x0, y0, dt);
  stats.t_operators += now() - t0;
}

void FluidSolver::Impl::step(double dt) {
  use_own_threads();
  find_phases();
  check_time_step(dt);
  stats = StepStats{};
  stats.dt_s = dt;
  search();                         // neighbours at r^n
  compute_number_density(false);    // pair lists, 2d/(λ n) at r^n (n itself is read at r* only)
  detect_interface();               // two phases: interface particles at r^n
  find_interface_normals();         // phase change: where the interface lies between particles
  conduct_heat(dt);                 // T^{n+1}, wall heat; the interface held at T_sat
  evaporate(dt);                    // phase change: mass across the interface, the volume source
  follow_vapour_temperature(dt);    // "iapws": k, c_p, μ, ρ of the vapour at T^{n+1}; its expansion
  capillary_curvature();            // two phases: κ at r^n for the capillary jump
  predict(dt);                      // u*, r*
  if (ale.motion() != Motion::lagrangian) mirror_wall_velocity();
  refresh_neighbours_if_needed(dt);
  compute_number_density();         // n* at r*
  detect_free_surface();
  solve_pressure(dt);               // P^{n+1}
  correct(dt);                      // u^{n+1}, r^{n+1}
  collide(dt);
  make_vapour_particles();          // phase change: pending vapour becomes particles
  if (ale.motion() != Motion::lagrangian) reconfigure_and_convect(dt);  // u^n+1, T^n+1 at r^{n+1}
  if (ale.motion() == Motion::ale) populate();  // split / merge points at r^{n+1}
  time += dt;
  check_state();
}

FluidSolver::FluidSolver(const FluidConfig& config) : impl_(std::make_unique<Impl>(config)) {}
FluidSolver::~FluidSolver() = default;
FluidSolver::FluidSolver(FluidSolver&&) noexcept = default;
FluidSolver& FluidSolver::operator=(FluidSolver&&) noexcept = default;

double FluidSolver::max_dt() const { return impl_->stable_step().dt_s; }
StableStep FluidSolver::stable_step() const { return impl_->stable_step(); }
void FluidSolver::step(double dt) { impl_->step(dt); }
double FluidSolver::time_s() const { return impl_->time; }
const ParticleSet& FluidSolver::particles() const { return impl_->ps; }
const StepStats& FluidSolver::last_step() const { return impl_->stats; }
double FluidSolver::reference_number_density() const { return impl_->lat_nd.n0; }

std::size_t FluidSolver::fluid_particle_count() const {
  const auto& k = impl_->ps.kind;
  return static_cast<std::size_t>(std::count(k.begin(), k.end(), Kind::fluid));
}

double FluidSolver::kinetic_energy_J_m() const {
  const ParticleSet& p = impl_->ps;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid)
      e += 0.5 * p.mass[i] * (p.u[i] * p.u[i] + p.v[i] * p.v[i]);
  return e;
}

FluidSolver::PhaseSummary FluidSolver::vapour_summary() const {
  const ParticleSet& p = impl_->ps;
  PhaseSummary s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid || p.phase[i] != Phase::vapour) continue;
    const double a = p.spacing[i] * p.spacing[i];
    s.area_m2 += a;
    s.centroid_x_m += a * p.x[i];
    s.centroid_y_m += a * p.y[i];
    s.mean_u_m_s += a * p.u[i];
    s.mean_v_m_s += a * p.v[i];
  }
  if (s.area_m2 > 0.0) {
    s.centroid_x_m /= s.area_m2;
    s.centroid_y_m /= s.area_m2;
    s.mean_u_m_s /= s.area_m2;
    s.mean_v_m_s /= s.area_m2;
  }
  return s;
}

double FluidSolver::fluid_mass_kg_m() const {
  const ParticleSet& p = impl_->ps;
  double m = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) m += p.mass[i];
  return m;
}

double FluidSolver::vapour_mass_kg_m() const { return impl_->phase_mass(Phase::vapour); }

double FluidSolver::liquid_mass_kg_m() const { return impl_->phase_mass(Phase::liquid); }

double FluidSolver::latent_heat_J_m() const {
  if (!impl_->evaporation.enabled()) return 0.0;
  const Impl& m = *impl_;
  return m.evaporation.latent_heat_J_kg() *
         (m.phase_mass(Phase::vapour) - m.initial_vapour_mass - m.nucleation.vapour_inserted_kg_m);
}

double FluidSolver::enthalpy_J_m() const {
  const Impl& m = *impl_;
  if (!m.evaporation.enabled()) return 0.0;
  const ParticleSet& p = m.ps;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) e += p.mass[i] * m.evaporation.sensible_heat_J_kg(p, i);
  return e + m.evaporation.latent_heat_J_kg() * m.phase_mass(Phase::vapour);
}

double FluidSolver::thermal_energy_J_m() const {
  if (impl_->evaporation.enabled()) return enthalpy_J_m();
  const ParticleSet& p = impl_->ps;
  const bool follows = impl_->cfg.vapour_properties == VapourProperties::iapws;
  // A vapour particle whose c_p follows T holds c_p,sat T_sat + H(T) per kg (the same at T_sat).
  const water::Saturation& sat = water::kSaturation1atm;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    e += follows && p.phase[i] == Phase::vapour
             ? p.mass[i] * (sat.vapour.specific_heat_J_kgK * sat.temperature_K + water::vapour_sensible_enthalpy(p.temperature[i]))
             : p.density[i] * p.specific_heat[i] * p.spacing[i] * p.spacing[i] * p.temperature[i];
  }
  return e;
}

FluidCheckpoint FluidSolver::checkpoint() const {
  return FluidCheckpoint{impl_->ps, impl_->time, impl_->wall_heat, impl_->stats, impl_->nucleation,
                         impl_->pressure_equation.linear_solver().kept_state()};
}

void FluidSolver::restore(const FluidCheckpoint& cp) {
  Impl& m = *impl_;
  const std::size_t n = m.ps.size(), nc = cp.particles.size();
  const bool same_count = nc == n;
  // "ale" and phase change (a grown vapour particle split, a condensed one merged; a seed bubble's
  // run rebuilt at a checkpoint found it) insert and merge fluid points behind the solid ones:
  // any fluid count, same solids.
  const auto solids = [](const ParticleSet& p) {
    return static_cast<std::size_t>(std::count_if(p.kind.begin(), p.kind.end(), [](Kind k) { return k != Kind::fluid; }));
  };
  const bool population_changes = m.ale.motion() == Motion::ale || m.evaporation.enabled();
  const bool same_solids = population_changes && solids(cp.particles) == solids(m.ps);
  if (!(same_count || same_solids) || cp.wall_heat_J_m.size() != nc)
    throw ConfigError("fluid: restore() from a checkpoint of a different particle set");
  m.ps = cp.particles;
  m.time = cp.time_s;
  m.wall_heat = cp.wall_heat_J_m;
  m.stats = cp.last_step;
  m.nucleation = cp.nucleation;
  m.pressure_equation.linear_solver().adopt_state(cp.pressure_solver_state);
  if (m.ale.motion() == Motion::ale) {  // sizes may differ from the checkpoint's: radii, work arrays
    m.size_work_arrays();
    if (!same_count) m.ale.clear_diagnostics(nc);  // the last step's belong to other points
  } else if (m.evaporation.enabled()) {  // the checkpoint's grown and split vapour particles: radii, work arrays
    m.size_work_arrays();
  } else if (m.vapour_follows_T) {  // the checkpoint's vapour particles have their own expanded radii
    for (std::size_t i = 0; i < nc; ++i) m.update_search_radius(i);
  }
  // Leave the solver as the constructor / a completed step does: neighbours, n_i and the free
  // surface of the restored positions (step() recomputes them anyway before reading them).
  m.find_phases();
  m.search();
  m.compute_number_density();
  m.detect_free_surface();
  m.detect_interface();
  m.stats = cp.last_step;
}

void FluidSolver::set_wall_temperature(std::size_t particle, double temperature_K) {
  ParticleSet& p = impl_->ps;
  if (particle >= p.size() || p.kind[particle] == Kind::fluid)
    throw ConfigError("fluid: set_wall_temperature on a particle that is not a wall/dummy");
  if (!(temperature_K > 0.0) || !std::isfinite(temperature_K))
    throw ConfigError("fluid: wall temperature must be a finite value > 0 K");
  p.temperature[particle] = temperature_K;
}

std::span<const double> FluidSolver::wall_heat_J_m() const { return impl_->wall_heat; }

double FluidSolver::total_wall_heat_J_m() const {
  double s = 0.0;
  for (const double q : impl_->wall_heat) s += q;
  return s;
}

std::span<const double> FluidSolver::displacement_x_m() const { return impl_->ale.displacement_x(); }
std::span<const double> FluidSolver::displacement_y_m() const { return impl_->ale.displacement_y(); }
std::span<const double> FluidSolver::courant() const { return impl_->ale.courant(); }

void FluidSolver::reset_wall_heat() { std::fill(impl_->wall_heat.begin(), impl_->wall_heat.end(), 0.0); }

}  // namespace boilcht::fluid

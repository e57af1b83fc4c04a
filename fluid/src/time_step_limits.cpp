// FluidSolver, time-step limits: the largest stable Δt, and the capillary limit a step must
// respect.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "fluid_solver_impl.hpp"

namespace boilcht::fluid {

// A positive, finite Δt within the capillary limit, else refused.
void FluidSolver::Impl::check_time_step(double dt) const {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw FluidFailure("invalid time step " + std::to_string(dt), -1, 0.0, 0.0, time);
  if (dt > capillary_limit() * (1.0 + 1e-9)) {
    std::ostringstream m;
    m << "time step " << dt << " s exceeds the capillary limit " << capillary_limit()
      << " s (Brackbill et al. 1992, method.md §7): refused";
    throw FluidFailure(m.str(), -1, 0.0, 0.0, time);
  }
}

// sqrt((ρ_l + ρ_v) Δr_min³/(4πσ)) when both phases and surface tension are present, else +inf.
double FluidSolver::Impl::capillary_limit() const {
  if (!two_phase || cfg.surface_tension_N_m <= 0.0) return std::numeric_limits<double>::infinity();
  double drmin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::fluid) drmin = std::min(drmin, ps.spacing[i]);
  return capillary_time_step(cfg.liquid.density_kg_m3, cfg.vapour.density_kg_m3, drmin, cfg.surface_tension_N_m);
}

double FluidSolver::Impl::max_dt() const {
  const std::size_t n = ps.size();
  double umax = 0.0, drmin = std::numeric_limits<double>::infinity(), nu = 0.0, alpha = 0.0;
  // The largest vapour μ and the smallest vapour ρ ("iapws": at the hottest particle).
  double mu_v = cfg.vapour.viscosity_Pa_s, rho_v = cfg.vapour.density_kg_m3;
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    if (ps.phase[i] == Phase::vapour) {
      mu_v = std::max(mu_v, ps.viscosity[i]);
      rho_v = std::min(rho_v, ps.density[i]);
    }
    umax = std::max(umax, std::hypot(ps.u[i], ps.v[i]));
    drmin = std::min(drmin, ps.spacing[i]);
    nu = std::max(nu, ps.viscosity[i] / ps.density[i]);
    alpha = std::max(alpha, ps.conductivity[i] / (ps.density[i] * ps.specific_heat[i]));
  }
  if (!std::isfinite(drmin)) return cfg.time_step.max_s;
  // Across the interface the viscous pair coefficient is the harmonic mean of the two phases and
  // it acts on the lighter particle: ν = 2μ_lμ_v/(μ_l + μ_v)/ρ_v exceeds both phases' own ν
  // (Hysing case 2: 0.198 against 0.1; case 1: 0.0182 against 0.01), and the run blew up at
  // t = 0.025 on the phases' own limit (case 2, 40 per unit).
  if (two_phase)
    nu = std::max(nu, harmonic_mean(cfg.liquid.viscosity_Pa_s, mu_v) /
                          std::min(cfg.liquid.density_kg_m3, rho_v));
  double dt = std::min(cfg.time_step.max_s, capillary_limit());
  if (umax > 0.0) dt = std::min(dt, cfg.time_step.courant * drmin / umax);
  if (umax > 0.0 && ale.motion() != Motion::lagrangian)  // MAFL q ≤ mafl_max_courant for u^a = u
    dt = std::min(dt, cfg.ale.max_courant * drmin / umax);
  const double g = std::hypot(gx(), gy());
  if (g > 0.0) dt = std::min(dt, cfg.time_step.courant * std::sqrt(drmin / g));
  const double lam_min = lat_lap.lambda0 * drmin * drmin;
  if (nu > 0.0) dt = std::min(dt, cfg.time_step.diffusion_factor * lam_min / (2.0 * kDim * nu));
  if (alpha > 0.0) dt = std::min(dt, cfg.time_step.diffusion_factor * lam_min / (2.0 * kDim * alpha));
  // Phase change: the interface moves through the vapour at |ṁ″|/ρ_v; at most C_u Δr a step (the
  // last step's mass flux, method.md §7).
  if (phase_change) {
    double flux = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind[i] == Kind::fluid) flux = std::max(flux, std::abs(ps.mass_flux[i]));
    if (flux > 0.0) dt = std::min(dt, cfg.time_step.courant * drmin * cfg.vapour.density_kg_m3 / flux);
  }
  return dt;
}

}  // namespace boilcht::fluid

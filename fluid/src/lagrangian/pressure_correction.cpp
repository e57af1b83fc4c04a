// The correction phase (lagrangian/pressure_correction.hpp): u^{n+1} = u* − (Δt/ρ)⟨∇P⟩, r^{n+1}.
#include "lagrangian/pressure_correction.hpp"

#include <algorithm>
#include <cmath>

namespace boilcht::fluid {

namespace {

// On a free-surface particle of a liquid body the repulsion acts only through the neighbours
// closer than this times ½(Δr_i + Δr_j) (below the lattice distance; see corrected_gradient).
constexpr double kSurfaceRepulsionRange = 0.9;

// Pair weight of a pressure or capillary difference seen by particle i: 2ρ_i/(ρ_i + ρ_j), so
// that ⟨(1/ρ)∇P⟩_i uses the pair density (ρ_i + ρ_j)/2 of the pressure equation's coefficient
// 2/(ρ_i + ρ_j); exactly 1 within one phase and for solids.
double pair_density_weight(const ParticleSet& ps, std::size_t i, std::size_t j) {
  if (ps.kind[j] != Kind::fluid || ps.density[j] == ps.density[i]) return 1.0;
  return 2.0 * ps.density[i] / (ps.density[i] + ps.density[j]);
}

// Pressure that particle i sees on neighbour j in the gradient: a dummy carries i's pressure
// extrapolated hydrostatically, P_d = P_i + ρ_i g·(r_d − r_i) (the Neumann condition
// ∂P/∂n = ρ g·n of a fixed wall); so does a P = 0 wall particle above the liquid when i belongs
// to a liquid body ("neumann" walls), whose stored 0 would bend the contact-line particle's
// linear fit; a splash particle keeps the stored 0. A particle of the other phase: its pressure
// less the capillary jump (ghost fluid, capillary_jump.hpp). Why each rule: cases/README.md,
// "The pressure gradient's rules".
double pressure_seen_by(const ParticleSet& ps, const PressureGradientInputs& in, std::size_t i, std::size_t j) {
  const bool ghost = ps.kind[j] == Kind::dummy ||
                     (ps.kind[j] == Kind::wall && in.walls == WallPressure::neumann && ps.free_surface[j] && in.attached[i]);
  if (!ghost) return ps.pressure[j] - in.jump(i, j);
  const double dx = in.nd.periodicity.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i];
  return ps.pressure[i] + ps.density[i] * (in.gx * dx + in.gy * dy);
}

// "corrected" pressure gradient at fluid particle i (neighbours as in the stabilised form,
// dummies carrying the hydrostatic extrapolation of pressure_seen_by):
//   ⟨∇P⟩_i = C_i Σ (P_j − P_i) r_ij/r_ij² w_ij + (d/n⁰)(P_i − P̌_i) Σ r_ij/r_ij² w_ij,
//   C_i = [Σ r_ij⊗r_ij/r_ij² w_ij]⁻¹ (Khayyer & Gotoh 2011),  P̌_i = min(P_i, min_j [P_j − ρ_i g·(r_j − r_i)]).
// The first term is exact for a linear field on any arrangement, so a hydrostatic pressure
// balances gravity exactly; the second is the repulsion of the stabilised form built from the
// deviation from hydrostatic only, so that it vanishes at hydrostatic rest (the full
// P_i − min_j P_j ≈ 2ρ|g|Δr gives the lattice a negative shear stiffness) and keeps particles
// apart in flow.
// On a free-surface particle of a liquid body the repulsion acts only through the neighbours
// closer than kSurfaceRepulsionRange ½(Δr_i + Δr_j) (below the lattice distance, so no pair
// switches with round-off): its P_i = 0 is imposed, so Σ r_ij/r_ij² w_ij over the one-sided
// neighbourhood measures one-sidedness, not compression. A splash particle keeps the full form.
// Two phases: the repulsion is scaled by ρ_i ⟨2/(ρ_i + ρ_j)⟩_w = Σ w_ij wr_ij / Σ w_ij (wr the
// pair-density weight below, over the pairs that repel), the inertia the particle's
// pressure-equation row gives it: 1 inside a phase and for one phase alone (bit for bit), ~½ for
// a vapour particle on the interface, ~1/800 for a vapour particle caught in water. The
// alternatives measured against each rule: cases/README.md, "The pressure gradient's rules".
// Returns false where C_i is singular: the caller falls back to the stabilised form (whose
// min_j P_j only it needs, so it is found only then).
bool corrected_gradient(const ParticleSet& ps, const PressureGradientInputs& in, std::size_t i, double& gpx,
                        double& gpy) {
  const Cloud& c = in.nd;
  const double pi = ps.pressure[i];
  CorrectedGradientSums sums;
  double sx = 0.0, sy = 0.0, pdev = pi, w_sum = 0.0, wr_sum = 0.0;
  const bool close_only = ps.free_surface[i] && in.attached[i];
  for_each_pair(c, in.k_nd, i, all_neighbours, [&](const Pair& p) {
    const double pj = pressure_seen_by(ps, in, i, p.j);
    const double hydro = pj - ps.density[i] * (in.gx * p.dx + in.gy * p.dy);
    // Across the interface pj is the ghost pressure (capillary jump removed), and the
    // deviation carries the pair-density weight of the gradient term, so that a vapour
    // particle is pushed by ~(P_i − P_j)/ρ̄_ij, not /ρ_v.
    const double wr = pair_density_weight(ps, i, p.j);
    pdev = std::min(pdev, wr == 1.0 ? hydro : pi - wr * (pi - hydro));
    sums.add(p, wr * (pj - pi));
    const double f = p.w / p.r2;
    const double sij = kSurfaceRepulsionRange * 0.5 * (ps.spacing[i] + ps.spacing[p.j]);
    if (!close_only || p.r2 < sij * sij) {
      sx += f * p.dx;
      sy += f * p.dy;
      w_sum += p.w;
      wr_sum += wr * p.w;
    }
  });
  double lin_x = 0.0, lin_y = 0.0;
  if (!sums.solve(lin_x, lin_y)) return false;
  const double inertia = w_sum > 0.0 ? wr_sum / w_sum : 1.0;  // exactly 1 for one phase
  const double rep = kDim / in.n0 * (pi - pdev) * inertia;
  gpx = lin_x + rep * sx;
  gpy = lin_y + rep * sy;
  return true;
}

}  // namespace

void PressureCorrection::gradient(const ParticleSet& ps, const PressureGradientInputs& in, std::size_t i, double& gpx,
                                  double& gpy) {
  if (corrected_gradient(ps, in, i, gpx, gpy)) return;
  // The stabilised eq. 6 (P_j − min_j P_j) where the moment matrix is singular.
  auto value = [&](std::size_t j) { return pressure_seen_by(ps, in, i, j); };
  double m = ps.pressure[i];
  for_each_pair(in.nd, in.k_nd, i, all_neighbours, [&](const Pair& p) {
    if (in.walls == WallPressure::neumann && ps.kind[p.j] == Kind::dummy) return;
    m = std::min(m, pressure_seen_by(ps, in, i, p.j));
  });
  gradient_at(in.nd, in.k_nd, i, m, ps.number_density[i], all_neighbours, value, gpx, gpy);
}

void PressureCorrection::step(ParticleSet& ps, const PressureGradientInputs& in, std::span<const double> u_star,
                              std::span<const double> v_star, std::span<const double> x_n, std::span<const double> y_n,
                              double dt) {
  const std::size_t n = ps.size();
  u_new_.resize(n);
  v_new_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    double gpx = 0.0, gpy = 0.0;
    gradient(ps, in, i, gpx, gpy);
    u_new_[i] = u_star[i] - dt / ps.density[i] * gpx;
    v_new_[i] = v_star[i] - dt / ps.density[i] * gpy;
  }
  const Periodicity& per = in.nd.periodicity;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    ps.u[i] = u_new_[i];
    ps.v[i] = v_new_[i];
    ps.x[i] = per.wrap(x_n[i] + dt * u_new_[i]);
    ps.y[i] = y_n[i] + dt * v_new_[i];
  }
}

}  // namespace boilcht::fluid

// FluidSolver: one Lagrangian MPS step as a flat list of named phases (method.md §3, step L).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Sparse>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "ale_motion.hpp"
#include "boilcht/fluid/fluid.hpp"
#include "kernel.hpp"
#include "neighbour_search.hpp"
#include "operators.hpp"
#include "point_population.hpp"
#include "pressure_poisson.hpp"
#include "setup.hpp"
#include "surface_tension.hpp"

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
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double harmonic(double a, double b) { return a + b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }
}  // namespace

FluidFailure::FluidFailure(const std::string& what, std::ptrdiff_t particle, double x_m, double y_m,
                           double time_s)
    : std::runtime_error(failure_message(what, particle, x_m, y_m, time_s)),
      particle_(particle), x_(x_m), y_(y_m), time_(time_s) {}

struct FluidSolver::Impl {
  FluidConfig cfg;
  Kernel kernel;
  ParticleSet ps;
  Periodicity periodicity;
  NeighbourList neighbours;
  std::unique_ptr<PressureLinearSolver> linear_solver;
  double k_nd, k_lap, skin_ratio = 0.5;
  LatticeValues lat_nd, lat_lap;
  double time = 0.0;
  StepStats stats;
  bool neumann_walls = false;  // cfg.wall_pressure == "neumann"
  bool corrected_gradient = false;  // cfg.pressure_gradient == "corrected"
  bool surface_both = false;  // cfg.surface_rule == "both"
  bool two_phase = false;     // vapour particles present: interface, surface tension, pair densities
  std::array<bool, 5> free_slip_side{};  // by Side: the wall is left out of the viscous sum
  bool full_stress = false;   // cfg.viscous_stress == "full" and two phases present
  InterfaceGeometry interface_geometry_;
  SurfaceTensionOptions surface_tension_options;

  // Work arrays (length N).
  std::vector<double> search_radius, n_lap, lam, norm, heat_norm;
  std::vector<double> x0, y0, u_star, v_star, div, asym;
  std::vector<double> wall_heat, du, dv, jump_curvature;
  std::vector<double> stress_x, stress_y;  // (∇u)ᵀ·∇μ of the viscous term (two phases), N/m³
  std::vector<std::int32_t> unknown;
  // Fluid particle off the free surface or next to one that is: part of a liquid body, not a
  // splash (detect_free_surface).
  std::vector<std::uint8_t> attached;
  // Phase on either side of a capillary jump: a fluid particle's own; a wall particle's, the
  // phase of the fluid over it (capillary_curvature).
  std::vector<Phase> jump_phase;
  std::vector<double> built_x, built_y;  // positions of the last neighbour build
  Eigen::VectorXd rhs, sol;
  SparseMatrixR matrix;
  AleMotion ale{cfg};  // phases R and C (motion "eulerian" / "ale")
  PointPopulation population{cfg};  // point insertion and merging of phase R ("ale")

  explicit Impl(const FluidConfig& c)
      : cfg(c), kernel(make_kernel(c.kernel)), k_nd(c.re_number_density), k_lap(c.re_laplacian) {
    validate(cfg);
    neumann_walls = cfg.wall_pressure == "neumann";
    corrected_gradient = cfg.pressure_gradient == "corrected";
    surface_both = cfg.surface_rule == "both";
    free_slip_side = free_slip_sides(cfg);
    if (cfg.threads > 0) {
#ifdef _OPENMP
      omp_set_num_threads(cfg.threads);
#endif
    }
    ps = build_particles(cfg);
    if (ale.motion() == Motion::ale) put_solids_first();
    periodicity = {cfg.periodic_x, cfg.domain.x_min, cfg.domain.x_max - cfg.domain.x_min};
    if (cfg.periodic_x)  // whole number of spacings (validated): use the lattice length exactly
      periodicity.length = std::round(periodicity.length / cfg.spacing_m) * cfg.spacing_m;
    linear_solver = make_pressure_solver(cfg.pressure_solver, cfg.pressure_tolerance,
                                         cfg.pressure_max_iterations);
    lat_nd = lattice_values(kernel, k_nd);
    lat_lap = lattice_values(kernel, k_lap);
    const std::size_t n = ps.size();
    wall_heat.assign(n, 0.0);
    size_work_arrays();
    for (std::size_t i = 0; i < n; ++i)
      two_phase = two_phase || (ps.kind[i] == Kind::fluid && ps.phase[i] == Phase::vapour);
    full_stress = two_phase && cfg.viscous_stress == "full";
    search();
    compute_number_density();
    const bool initial = cfg.source_reference == "initial";
    for (std::size_t i = 0; i < n; ++i) ps.reference_number_density[i] = initial ? ps.number_density[i] : lat_nd.n0;
    detect_free_surface();
    detect_interface();
  }

  // Work arrays of the particle count, and the search radii r_e,i + skin Δr_i (at construction,
  // and after a population change or a restore that changed the count; outside the phases' loops).
  void size_work_arrays() {
    const std::size_t n = ps.size();
    for (auto* a : {&search_radius, &n_lap, &lam, &norm, &heat_norm, &x0, &y0, &u_star, &v_star,
                    &div, &asym, &du, &dv, &jump_curvature, &stress_x, &stress_y})
      a->assign(n, 0.0);
    wall_heat.resize(n, 0.0);
    unknown.assign(n, -1);
    attached.assign(n, 0);
    jump_phase = ps.phase;
    for (std::size_t i = 0; i < n; ++i)
      search_radius[i] = ps.effective_radius[i] + skin_ratio * ps.spacing[i];
  }

  // "ale": solid particles ahead of the fluid ones (stable order within each), so that inserting
  // and merging fluid points never changes a solid particle's index (the coupling's wall map,
  // set_wall_temperature, wall_heat_J_m). The other motions keep the layout of build_particles.
  void put_solids_first() {
    std::vector<std::size_t> order;
    order.reserve(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] != Kind::fluid) order.push_back(i);
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == Kind::fluid) order.push_back(i);
    remap(ps, order);
  }

  Cloud cloud() const { return Cloud{ps.x, ps.y, ps.spacing, &neighbours, periodicity, kernel}; }
  bool is_solid(std::size_t j) const { return ps.kind[j] != Kind::fluid; }
  double gx() const { return cfg.gravity_x_m_s2; }
  double gy() const { return cfg.gravity_y_m_s2; }

  // ---- Phase: neighbour search (cell-linked list, rebuilt each step) -------------------------
  // Skipped when the points have not moved since the last build (Eulerian motion returns them to
  // r^n every step): the list would be the same.
  void search() {
    const double t0 = now();
    if (built_x == ps.x && built_y == ps.y) return;
    neighbours.build(ps.x, ps.y, search_radius, periodicity);
    built_x = ps.x;
    built_y = ps.y;
    stats.t_neighbours += now() - t0;
  }

  // ---- Phase: number density (eq. 7), λ (eq. 10), Laplacian normalisation 2d/(λ n) --------------
  void compute_number_density() {
    const double t0 = now();
    const Cloud c = cloud();
    const std::size_t n = ps.size();
    const bool local = cfg.laplacian_normalisation == "local";
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double nd = 0.0, ax = 0.0, ay = 0.0;
      for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
        nd += p.w;
        ax += p.dx * p.w;
        ay += p.dy * p.w;
      });
      ps.number_density[i] = nd;
      asym[i] = std::sqrt(ax * ax + ay * ay) / (lat_nd.n0 * ps.spacing[i]);
      double nl = 0.0, num = 0.0;
      for_each_pair(c, k_lap, i, all_neighbours, [&](const Pair& p) {
        nl += p.w;
        num += p.r2 * p.w;
      });
      n_lap[i] = nl;
      lam[i] = nl > 0.0 ? num / nl : 0.0;
      const double dr2 = ps.spacing[i] * ps.spacing[i];
      if (local && ps.kind[i] != Kind::dummy && nl > 0.0 && lam[i] > 0.0)
        norm[i] = 2.0 * kDim / (lam[i] * nl);
      else
        norm[i] = 2.0 * kDim / (lat_lap.lambda0 * dr2 * lat_lap.n0);
      heat_norm[i] = norm[i] * dr2;  // volume-weighted: pair heat flows stay antisymmetric
    }
    stats.t_operators += now() - t0;
  }

  // ---- Phase: free surface (number density + neighbour distribution), P = 0 there ------------
  void detect_free_surface() {
    const std::size_t n = ps.size();
    std::size_t count = 0;
    const Cloud c = cloud();
    const double n0 = lat_nd.n0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (std::size_t i = 0; i < n; ++i) {
      bool s = false;
      if (cfg.free_surface_detection && ps.kind[i] == Kind::fluid) {
        const double nd = ps.number_density[i];
        if (surface_both)  // deficient AND one-sided, or nearly isolated, or strongly one-sided
          s = (nd < cfg.surface_beta * n0 && asym[i] > cfg.surface_asymmetry_min) ||
              nd < cfg.surface_beta_isolated * n0 || asym[i] > cfg.surface_asymmetry;
        else
          s = nd < cfg.surface_beta * n0 || asym[i] > cfg.surface_asymmetry;
      }
      ps.free_surface[i] = s ? 1 : 0;
      count += s ? 1 : 0;
    }
    // Attachment of the fluid particles and the wall particles' flags, after the fluid flags they
    // read.
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] == Kind::fluid) {
        bool a = !ps.free_surface[i];
        for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
          a = a || (ps.kind[p.j] == Kind::fluid && !ps.free_surface[p.j]);
        });
        attached[i] = a ? 1 : 0;
      }
      if (!cfg.free_surface_detection || ps.kind[i] != Kind::wall) continue;
      bool s = ps.number_density[i] < cfg.surface_beta * n0;
      if (neumann_walls) {
        // P = 0 also on a wall particle that no liquid below the surface touches: dry, or touched
        // only by free-surface particles (a splash particle sliding along a dry wall made it
        // "wet", and its solve with hydrostatic ghosts gave P ≈ −400 Pa that sucked the particle
        // through the wall, dam break a/Δr = 10, t = 0.11 s, measured).
        bool wet = false;
        for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
          wet = wet || (ps.kind[p.j] == Kind::fluid && !ps.free_surface[p.j]);
        });
        s = s || !wet;
      }
      ps.free_surface[i] = s ? 1 : 0;
      count += s ? 1 : 0;
    }
    stats.free_surface_particles = count;
  }

  // ---- Phase: interface particles (method.md §4): fluid particles with a fluid neighbour of the
  //      other phase inside the number-density radius ------------------------------------------
  void detect_interface() {
    if (!two_phase) return;
    const Cloud c = cloud();
    const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      bool other = false;
      if (ps.kind[i] == Kind::fluid)
        for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
          other = other || (ps.kind[p.j] == Kind::fluid && ps.phase[p.j] != ps.phase[i]);
        });
      ps.interface[i] = other ? 1 : 0;
    }
  }

  // ρ_i + ρ_j of the pressure equation's coefficient 2/(ρ_i + ρ_j). A solid takes the density of
  // the fluid particle it pairs with (walls carry no phase of their own): with the liquid density
  // stored on walls, vapour next to a wall saw a liquid-like coefficient in the pressure equation
  // but a vapour gradient, and a drop in steam blew up in two steps (measured). Symmetric in i, j,
  // and exactly ρ_i + ρ_j within one phase.
  double pair_density_sum(std::size_t i, std::size_t j) const {
    if (ps.kind[i] != Kind::fluid && ps.kind[j] == Kind::fluid) return 2.0 * ps.density[j];
    if (ps.kind[j] != Kind::fluid && ps.kind[i] == Kind::fluid) return 2.0 * ps.density[i];
    return ps.density[i] + ps.density[j];
  }

  // Pair weight of a pressure or capillary difference seen by particle i: 2ρ_i/(ρ_i + ρ_j), so
  // that ⟨(1/ρ)∇P⟩_i uses the pair density (ρ_i + ρ_j)/2 of the pressure equation's coefficient
  // 2/(ρ_i + ρ_j); exactly 1 within one phase and for solids.
  double pair_density_weight(std::size_t i, std::size_t j) const {
    if (ps.kind[j] != Kind::fluid || ps.density[j] == ps.density[i]) return 1.0;
    return 2.0 * ps.density[i] / (ps.density[i] + ps.density[j]);
  }

  // ---- Phase: surface tension (seed eq. 14, method.md §4) as a pressure jump (ghost fluid,
  //      Kang, Fedkiw & Liu 2000): across a pair of the two phases the pressure jumps by
  //      J_ij = σ κ_ij (C_j − C_i) (C = 1 liquid, 0 vapour), and both the pressure equation and
  //      the pressure gradient see the neighbour's pressure less that jump. A resting bubble,
  //      P_v = P_l − σκ, is then an exact discrete solution for uniform κ, whatever the mismatch
  //      between the Laplacian (r_e = 3.1 Δr) and the gradient/divergence (2.1 Δr). The earlier
  //      continuum force σκ∇C/ρ in the predictor left that mismatch to the pressure equation:
  //      Δp 10–28 % off σ/R, Ca 1.4e-3 and a 2.3 Δr drift at ratio 1, blow-up at ratio 10
  //      (static bubble R = 10 Δr, 1000 steps, measured).
  //      κ is computed at r^n on the interface band; a particle off the band (a wall particle
  //      included) but within the Laplacian radius of it takes the |∇C|-weighted band average,
  //      because pressure-equation pairs reach 3.1 Δr across the interface.
  //      With a contact angle the normals near walls obey the wall-adhesion condition first
  //      (surface_tension.hpp, WallAdhesion), so κ carries the wall's pull on the contact line.
  void capillary_curvature() {
    if (!two_phase || cfg.surface_tension_N_m <= 0.0) return;
    const double t0 = now();
    const Cloud c = cloud();
    const std::size_t n = ps.size();
    InterfaceGeometry& g = interface_geometry_;
    if (cfg.contact_angle_deg > 0.0) {
      const WallAdhesion adhesion{cfg.contact_angle_deg * std::numbers::pi / 180.0, ps.wall_normal_x,
                                  ps.wall_normal_y, ps.wall_depth};
      interface_geometry(c, k_nd, ps.phase, ps.kind, surface_tension_options, adhesion, g);
    } else {
      interface_geometry(c, k_nd, ps.phase, ps.kind, surface_tension_options, g);
    }
    auto on_band = [&](std::size_t j) { return g.band[j] != 0; };
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      ps.curvature[i] = g.curvature[i];
      jump_curvature[i] = g.curvature[i];
      if (ps.kind[i] == Kind::dummy || g.band[i]) continue;
      double num = 0.0, den = 0.0;
      for_each_pair(c, k_lap, i, on_band, [&](const Pair& p) {
        const double w = p.w * std::hypot(g.colour_grad_x[p.j], g.colour_grad_y[p.j]);
        num += w * g.curvature[p.j];
        den += w;
      });
      jump_curvature[i] = den > 0.0 ? num / den : 0.0;
    }
    // A wall particle takes the phase of the fluid over it (kernel-weighted colour of its fluid
    // neighbours, liquid at ≥ ½), so that the wall layer continues the two pressure levels into
    // the wall and a particle sees a wall particle of the other phase across the same jump σκ.
    // With the walls' liquid-level pressure seen directly, the vapour at the contact line of a
    // bubble resting on a wall (ρ_l/ρ_v = 1604) was pulled into the wall within 40 steps
    // (measured).
    auto fluid = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::wall) {
        jump_phase[i] = ps.phase[i];
        continue;
      }
      double liquid = 0.0, all = 0.0;
      for_each_pair(c, k_nd, i, fluid, [&](const Pair& p) {
        liquid += ps.phase[p.j] == Phase::liquid ? p.w : 0.0;
        all += p.w;
      });
      jump_phase[i] = liquid >= 0.5 * all ? Phase::liquid : Phase::vapour;
    }
    stats.t_operators += now() - t0;
  }

  // J_ij = P_j − P_i of a resting interface between fluid particles i and j (0 within a phase,
  // for solids and without surface tension); antisymmetric, so the pressure matrix stays symmetric.
  // Wall particles take part with the phase of the fluid over them (jump_phase), in their own
  // rows and as seen by fluid particles alike, so J stays antisymmetric; dummies never. (With the
  // walls' stored phase, liquid, tested on j only, a wall row under a bubble saw its vapour
  // neighbours across a jump that the vapour rows did not see, took the liquid's pressure, and
  // sucked the vapour into the wall at ~20 m/s in the first step; ρ_l/ρ_v = 1604, measured.)
  double capillary_jump(std::size_t i, std::size_t j) const {
    if (!two_phase || ps.kind[i] == Kind::dummy || ps.kind[j] == Kind::dummy ||
        jump_phase[j] == jump_phase[i] || cfg.surface_tension_N_m <= 0.0)
      return 0.0;
    const double ki = jump_curvature[i], kj = jump_curvature[j];
    const double kappa = ki != 0.0 && kj != 0.0 ? 0.5 * (ki + kj) : ki + kj;
    return cfg.surface_tension_N_m * kappa * (jump_phase[j] == Phase::liquid ? 1.0 : -1.0);
  }

  // ---- Phase: conduction, T^{n+1} = T^n + Δt/(ρ c_p V_i) Σ_j k_ij ½(V_i N_i + V_j N_j)(T_j − T_i) w_ij
  // (harmonic-mean k_ij; solid particles at a prescribed temperature take part, adiabatic ones
  // do not). The heat entering from each solid particle is the sum of the same pair terms.
  // A solid particle shows the fluid particle the mirrored temperature T_w − m (T_i − T_w) (the
  // same Morris mirror as the no-slip velocity), so the flux is that of a Dirichlet wall at the
  // wall surface; the heat is booked with exactly these pair terms.
  double pair_heat_rate(std::size_t i_fluid, std::size_t j, double w) const {
    const double ti = ps.temperature[i_fluid];
    double tj = ps.temperature[j];
    if (ps.kind[j] != Kind::fluid) tj -= mirror_ratio(i_fluid, j) * (ti - tj);
    return harmonic(ps.conductivity[i_fluid], ps.conductivity[j]) * 0.5 *
           (heat_norm[i_fluid] + heat_norm[j]) * (tj - ti) * w;
  }
  bool conducts(std::size_t j) const {
    return ps.kind[j] == Kind::fluid || ps.wall_thermal[j] == WallThermal::temperature;
  }
  void conduct_heat(double dt) {
    const double t0 = now();
    const Cloud c = cloud();
    const std::size_t n = ps.size();
    auto include = [&](std::size_t j) { return conducts(j); };
    // du is scratch for the new temperature.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      double q = 0.0;
      for_each_pair(c, k_lap, i, include, [&](const Pair& p) { q += pair_heat_rate(i, p.j, p.w); });
      const double cap = ps.density[i] * ps.specific_heat[i] * ps.spacing[i] * ps.spacing[i];
      du[i] = ps.temperature[i] + dt * q / cap;
    }
    // Solid side of the same pair flows (exact accounting, one writer per solid particle).
    auto fluid_only = [&](std::size_t j) { return ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
    for (std::size_t j = 0; j < n; ++j) {
      if (ps.kind[j] == Kind::fluid || ps.wall_thermal[j] != WallThermal::temperature) continue;
      double q = 0.0;
      for_each_pair(c, k_lap, j, fluid_only, [&](const Pair& p) { q += pair_heat_rate(p.j, j, p.w); });
      wall_heat[j] += dt * q;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind[i] == Kind::fluid) ps.temperature[i] = du[i];
    stats.t_operators += now() - t0;
  }

  // Velocity a solid particle j shows to fluid particle i in the viscous term: no-slip mirrors
  // the fluid velocity about the wall surface (u_j = u_w − (d_j/d_i)(u_i − u_w), Morris et al.
  // 1997, ratio capped), free-slip drops the wall from the viscous sum.
  static constexpr double kMirrorCap = 4.0;
  double mirror_ratio(std::size_t i, std::size_t j) const {
    const double nxw = ps.wall_normal_x[j], nyw = ps.wall_normal_y[j];
    if (nxw == 0.0 && nyw == 0.0) return 0.0;
    const double di = periodicity.dx(ps.x[j], ps.x[i]) * nxw + (ps.y[i] - ps.y[j]) * nyw - ps.wall_depth[j];
    const double floor_d = 0.25 * ps.spacing[i];
    return std::min(ps.wall_depth[j] / std::max(di, floor_d), kMirrorCap);
  }

  // Viscous stress of two phases: ∇·[μ(∇u + ∇uᵀ)] = ∇·(μ∇u) + (∇u)ᵀ·∇μ + μ∇(∇·u), and the last
  // term vanishes for an incompressible flow. The Laplacian of the predictor is the first term only;
  // within one phase the second is zero, but across the interface it carries the part of the
  // tangential-stress balance that the Laplacian form misses. Measured on Hysing case 1 (40 per
  // unit): without it the bubble over-deforms, circularity 0.816 against 0.866 with it (the C = ½
  // contour estimate that reads 0.963 on the initial lattice disc and TP2D's 0.9013 as ≈ 0.868),
  // and the rise velocity at t = 0.92 is 0.255 against 0.237 with it (TP2D 0.2417).
  // Gradients by the corrected operator over fluid neighbours (Khayyer & Gotoh 2011), ∇μ non-zero
  // on interface particles only (same radius as the interface flag).
  void interface_viscous_stress() {
    const Cloud c = cloud();
    const std::size_t n = ps.size();
    auto fluid_only = [&](std::size_t j) { return !is_solid(j); };
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      stress_x[i] = stress_y[i] = 0.0;
      if (ps.kind[i] != Kind::fluid || !ps.interface[i]) continue;
      double axx = 0.0, axy = 0.0, ayy = 0.0, bu[2] = {0.0, 0.0}, bv[2] = {0.0, 0.0}, bm[2] = {0.0, 0.0};
      for_each_pair(c, k_nd, i, fluid_only, [&](const Pair& p) {
        const double f = p.w / p.r2;
        axx += f * p.dx * p.dx;
        axy += f * p.dx * p.dy;
        ayy += f * p.dy * p.dy;
        const double du_ = (ps.u[p.j] - ps.u[i]) * f, dv_ = (ps.v[p.j] - ps.v[i]) * f;
        const double dm = (ps.viscosity[p.j] - ps.viscosity[i]) * f;
        bu[0] += du_ * p.dx, bu[1] += du_ * p.dy;
        bv[0] += dv_ * p.dx, bv[1] += dv_ * p.dy;
        bm[0] += dm * p.dx, bm[1] += dm * p.dy;
      });
      const double det = axx * ayy - axy * axy;
      if (!(std::abs(det) > 1e-14 * (axx * ayy + 1e-300))) continue;
      auto solve = [&](const double* b, double& gx_, double& gy_) {
        gx_ = (ayy * b[0] - axy * b[1]) / det;
        gy_ = (axx * b[1] - axy * b[0]) / det;
      };
      double ux, uy, vx, vy, mx, my;
      solve(bu, ux, uy);
      solve(bv, vx, vy);
      solve(bm, mx, my);
      stress_x[i] = ux * mx + vx * my;
      stress_y[i] = uy * mx + vy * my;
    }
  }

  // ---- Phase: explicit predictor u* = u + Δt[(1/ρ)(⟨∇·(μ∇u)⟩ + (∇u)ᵀ·∇μ) + g], r* = r + Δt u* --
  void predict(double dt) {
    const double t0 = now();
    if (full_stress) interface_viscous_stress();
    const Cloud c = cloud();
    const std::size_t n = ps.size();
    auto include = [&](std::size_t j) {
      return !is_solid(j) || !free_slip_side[static_cast<std::size_t>(ps.side[j])];
    };
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      x0[i] = ps.x[i];
      y0[i] = ps.y[i];
      if (ps.kind[i] != Kind::fluid) {
        u_star[i] = ps.u[i];
        v_star[i] = ps.v[i];
        continue;
      }
      const double ui = ps.u[i], vi = ps.v[i];
      double lu = 0.0, lv = 0.0;
      for_each_pair(c, k_lap, i, include, [&](const Pair& p) {
        const std::size_t j = p.j;
        double uj = ps.u[j], vj = ps.v[j];
        if (is_solid(j)) {
          const double m = mirror_ratio(i, j);
          uj = ps.wall_u[j] - m * (ui - ps.wall_u[j]);
          vj = ps.wall_v[j] - m * (vi - ps.wall_v[j]);
        }
        const double coef = harmonic(ps.viscosity[i], ps.viscosity[j]) * 0.5 * (norm[i] + norm[j]) * p.w;
        lu += coef * (uj - ui);
        lv += coef * (vj - vi);
      });
      u_star[i] = ui + dt * ((lu + stress_x[i]) / ps.density[i] + gx());
      v_star[i] = vi + dt * ((lv + stress_y[i]) / ps.density[i] + gy());
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind[i] == Kind::fluid) {
        ps.x[i] = periodicity.wrap(x0[i] + dt * u_star[i]);
        ps.y[i] = y0[i] + dt * v_star[i];
      }
    stats.t_operators += now() - t0;
  }

  // Re-search if the predictor moved particles by more than a quarter of the skin (pairs within
  // r_e,ij at r* might otherwise be missing from the list built at r^n).
  void refresh_neighbours_if_needed(double dt) {
    double dmax = 0.0;
    const std::size_t n = ps.size();
#pragma omp parallel for schedule(static) reduction(max : dmax)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      dmax = std::max(dmax, dt * std::hypot(u_star[i], v_star[i]) / ps.spacing[i]);
    }
    stats.neighbours_refreshed = 2.0 * dmax >= skin_ratio;
    if (stats.neighbours_refreshed) search();
  }

  // Pressure that particle i sees on neighbour j in the gradient: a dummy carries i's pressure
  // extrapolated hydrostatically, P_d = P_i + ρ_i g·(r_d − r_i) (the Neumann condition
  // ∂P/∂n = ρ g·n of a fixed wall); so does a P = 0 wall particle above the liquid when i belongs
  // to a liquid body ("neumann" walls): its stored 0 next to the dummies' extrapolation bent the
  // linear fit of the contact-line particle and pushed it off the wall, the start of the tank's
  // surface motion (hydrostatic tank, Δr = 5 mm: KE 2e-4 → 2e-6 J/m with the surface-particle
  // rule of corrected_pressure_gradient, measured). A splash particle keeps the stored 0: with
  // only ghosts around it, it floated on their hydrostatic field and slid into the wall (dam
  // break a/Δr = 40, t = 0.06 s). A particle of the other phase: its pressure less the capillary
  // jump (ghost fluid, capillary_jump).
  double pressure_seen_by(std::size_t i, std::size_t j) const {
    const bool ghost = ps.kind[j] == Kind::dummy ||
                       (ps.kind[j] == Kind::wall && neumann_walls && ps.free_surface[j] && attached[i]);
    if (!ghost) return ps.pressure[j] - capillary_jump(i, j);
    const double dx = periodicity.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i];
    return ps.pressure[i] + ps.density[i] * (gx() * dx + gy() * dy);
  }

  // ---- Phase: pressure Poisson equation (eq. 12 + compressibility, method.md §3) --------------
  //   Σ_j a_ij (P_j − P_i) − P_i/(ρ_i c_i²Δt²) = ⟨∇·u*⟩_i/Δt − γ (n*_i − n⁰)/(n⁰Δt²) − P_i^n/(ρ_i c_i²Δt²),
  //   a_ij = ½(N_i + N_j) · 2/(ρ_i + ρ_j) · w_ij over fluid and wall particles (dummies excluded:
  //   the wall condition enters through the wall velocity in ⟨∇·u*⟩),
  // written as the SPD system A P = b with A_ii = Σ_j a_ij + 1/(ρc²Δt²), A_ij = −a_ij.
  // Graded clouds (FluidConfig::pressure_laplacian, pressure_first_moment, source_reference):
  // "conservative" multiplies row i by V_i = Δr_i² and takes a_ij with ½(V_i N_i + V_j N_j) (A
  // stays symmetric); "hydrostatic" subtracts m_i·ρ_i g, m_i = Σ_j a_ij r_ij (the first moment of
  // operators.hpp, summed here in the assembly's own pair loop), on the right-hand side; n⁰ of
  // the γ term is the particle's reference_number_density.
  void solve_pressure(double dt) {
    double t0 = now();
    const Cloud c = cloud();
    const std::size_t n = ps.size();
    // Unknowns: fluid and wall particles off the free surface, numbered in particle order.
    std::int32_t m = 0;
    for (std::size_t i = 0; i < n; ++i)
      unknown[i] = (ps.kind[i] != Kind::dummy && !ps.free_surface[i]) ? m++ : -1;
    stats.pressure_unknowns = static_cast<std::size_t>(m);
    // Divergence of u* (eq. 8) at r*, over all neighbours (solids carry the wall velocity).
    auto uu = [&](std::size_t j) { return u_star[j]; };
    auto vv = [&](std::size_t j) { return v_star[j]; };
    const bool neu = neumann_walls;
    auto div_from = [&](std::size_t j) { return !neu || ps.kind[j] == Kind::fluid; };
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      div[i] = unknown[i] >= 0 && !(neu && ps.kind[i] == Kind::wall)
                   ? divergence_at(c, k_nd, i, u_star[i], v_star[i], ps.number_density[i], div_from,
                                   uu, vv)
                   : 0.0;
    auto in_ppe = [&](std::size_t j) { return neu || ps.kind[j] != Kind::dummy; };
    std::vector<std::int32_t> row_nnz(static_cast<std::size_t>(m), 0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (unknown[i] < 0) continue;
      std::int32_t k = 1;
      for_each_pair(c, k_lap, i, in_ppe, [&](const Pair& p) { k += unknown[p.j] >= 0 ? 1 : 0; });
      row_nnz[static_cast<std::size_t>(unknown[i])] = k;
    }
    matrix.resize(m, m);
    std::vector<std::int64_t> start(static_cast<std::size_t>(m) + 1, 0);
    for (std::int32_t r = 0; r < m; ++r) start[r + 1] = start[r] + row_nnz[r];
    matrix.resizeNonZeros(static_cast<Eigen::Index>(start[m]));
    int* outer = matrix.outerIndexPtr();
    int* inner = matrix.innerIndexPtr();
    double* val = matrix.valuePtr();
    for (std::int32_t r = 0; r <= m; ++r) outer[r] = static_cast<int>(start[r]);
    rhs.resize(m);
    sol.resize(m);
    const double gamma = cfg.source_relaxation;
    const bool nd_source = cfg.pressure_source == "number_density";
    const bool first_moment = cfg.pressure_first_moment == "hydrostatic";
    const bool conservative = cfg.pressure_laplacian == "conservative";
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t r = unknown[i];
      if (r < 0) continue;
      // "conservative": row i times V_i = Δr_i², pair weight ½(V_i N_i + V_j N_j).
      const double vol = conservative ? ps.spacing[i] * ps.spacing[i] : 1.0;
      const std::span<const double> pair_norm = conservative ? std::span<const double>(heat_norm)
                                                             : std::span<const double>(norm);
      const double comp = vol / (ps.density[i] * ps.sound_speed[i] * ps.sound_speed[i] * dt * dt);
      std::int64_t pos = start[r];
      std::int64_t diag_pos = -1;
      double diag = comp, ghost = 0.0;
      for_each_pair(c, k_lap, i, in_ppe, [&](const Pair& p) {
        const double a = 0.5 * (pair_norm[i] + pair_norm[p.j]) * 2.0 / pair_density_sum(i, p.j) * p.w;
        const double hydro = a * ps.density[i] * (gx() * p.dx + gy() * p.dy);
        // "neumann": a (P_d − P_i) = a ρ_i g·(r_d − r_i); "hydrostatic" first moment: − a r_ij·ρ_i g
        // on every pair (the dummies' two terms cancel).
        if (ps.kind[p.j] == Kind::dummy) {
          if (!first_moment) ghost += hydro;
          return;
        }
        if (first_moment) ghost -= hydro;
        diag += a;
        ghost -= a * capillary_jump(i, p.j);
        const std::int32_t col = unknown[p.j];
        if (col < 0) return;
        if (diag_pos < 0 && col > r) diag_pos = pos++;
        inner[pos] = col;
        val[pos] = -a;
        ++pos;
      });
      if (diag_pos < 0) diag_pos = pos++;
      inner[diag_pos] = r;
      val[diag_pos] = diag;
      const double n0i = ps.reference_number_density[i];
      rhs[r] = ghost + vol * (-(nd_source ? 0.0 : div[i] / dt) + gamma * (ps.number_density[i] - n0i) / (n0i * dt * dt)) +
               comp * ps.pressure[i];
      sol[r] = ps.pressure[i];  // warm start
    }
    stats.t_assembly += now() - t0;
    t0 = now();
    const LinearSolveResult res = linear_solver->solve(matrix, rhs, sol);
    stats.t_solve += now() - t0;
    stats.pressure_iterations = res.iterations;
    stats.pressure_residual = res.relative_residual;
    if (!res.converged || !sol.allFinite()) {
      // Report the particle with the largest residual.
      const Eigen::VectorXd rr = rhs - matrix * sol;
      Eigen::Index worst = 0;
      if (m > 0) rr.cwiseAbs().maxCoeff(&worst);
      std::ptrdiff_t pi = -1;
      for (std::size_t i = 0; i < n; ++i)
        if (unknown[i] == worst) pi = static_cast<std::ptrdiff_t>(i);
      std::ostringstream s;
      s << "pressure solve (" << linear_solver->name() << ") did not converge: " << res.iterations
        << " iterations, relative residual " << res.relative_residual;
      throw FluidFailure(s.str(), pi, pi >= 0 ? ps.x[static_cast<std::size_t>(pi)] : 0.0,
                         pi >= 0 ? ps.y[static_cast<std::size_t>(pi)] : 0.0, time);
    }
    const bool clamp = cfg.clamp_negative_pressure;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      ps.pressure[i] = unknown[i] >= 0 ? (clamp ? std::max(sol[unknown[i]], 0.0) : sol[unknown[i]]) : 0.0;
  }

  // "corrected" pressure gradient at fluid particle i (neighbours as in the stabilised form,
  // dummies carrying the hydrostatic extrapolation of pressure_seen_by):
  //   ⟨∇P⟩_i = C_i Σ (P_j − P_i) r_ij/r_ij² w_ij + (d/n⁰)(P_i − P̌_i) Σ r_ij/r_ij² w_ij,
  //   C_i = [Σ r_ij⊗r_ij/r_ij² w_ij]⁻¹ (Khayyer & Gotoh 2011),  P̌_i = min(P_i, min_j [P_j − ρ_i g·(r_j − r_i)]).
  // The first term is exact for a linear field on any arrangement, so a hydrostatic pressure
  // balances gravity exactly; the second is the repulsion of the stabilised form built from the
  // deviation from hydrostatic only: it vanishes at hydrostatic rest, where the full P_i − min_j P_j
  // (≈ 2ρ|g|Δr) gives the square lattice a negative shear stiffness (adjacent columns slide
  // vertically against each other, growth rate ≈ 0.7 sqrt(|g|/Δr), measured), and keeps particles
  // apart in flow.
  // On a free-surface particle of a liquid body the repulsion acts only through the neighbours
  // closer than kSurfaceRepulsionRange ½(Δr_i + Δr_j) (0.9: below the lattice distance, which at
  // exactly 1 switched pairs in and out with round-off): its P_i = 0 is imposed, so Σ r_ij/r_ij² w_ij over
  // the one-sided neighbourhood measures that one-sidedness, not a compression; at the contact
  // line it pushed the particle off the wall and lifted the surface row (hydrostatic tank). With
  // no repulsion at all, surface points closing up in a straining flow blew up (ALE stretching
  // block, t = 0.053 s). A splash particle keeps the full form: it is what keeps it off the walls.
  // Falls back to the stabilised form where C_i is singular.
  static constexpr double kSurfaceRepulsionRange = 0.9;
  void corrected_pressure_gradient(const Cloud& c, std::size_t i, double pmin, double& gpx,
                                   double& gpy) const {
    const double pi = ps.pressure[i];
    double axx = 0.0, axy = 0.0, ayy = 0.0, bx = 0.0, by = 0.0, sx = 0.0, sy = 0.0, pdev = pi;
    const bool close_only = ps.free_surface[i] && attached[i];
    for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
      const double pj = pressure_seen_by(i, p.j);
      const double hydro = pj - ps.density[i] * (gx() * p.dx + gy() * p.dy);
      // Across the interface pj is the ghost pressure (capillary jump removed), and the
      // deviation carries the pair-density weight of the gradient term, so that a vapour
      // particle is pushed by ~(P_i − P_j)/ρ̄_ij, not /ρ_v. Without cross-phase repulsion the two
      // phases interpenetrated at ρ_l/ρ_v = 10 (Ca 1.25e-3, drift 0.62 Δr after 1000 steps);
      // unweighted, a vapour particle left the domain within 3 steps at 1604 (static bubble,
      // R = 10 Δr, measured).
      const double wr = pair_density_weight(i, p.j);
      pdev = std::min(pdev, wr == 1.0 ? hydro : pi - wr * (pi - hydro));
      const double f = p.w / p.r2;
      axx += f * p.dx * p.dx;
      axy += f * p.dx * p.dy;
      ayy += f * p.dy * p.dy;
      const double dp = pair_density_weight(i, p.j) * (pj - pi);
      bx += dp * f * p.dx;
      by += dp * f * p.dy;
      const double sij = kSurfaceRepulsionRange * 0.5 * (ps.spacing[i] + ps.spacing[p.j]);
      if (!close_only || p.r2 < sij * sij) {
        sx += f * p.dx;
        sy += f * p.dy;
      }
    });
    const double det = axx * ayy - axy * axy;
    if (!(det > 1e-12 * axx * ayy)) {
      auto value = [&](std::size_t j) { return pressure_seen_by(i, j); };
      gradient_at(c, k_nd, i, pmin, ps.number_density[i], all_neighbours, value, gpx, gpy);
      return;
    }
    const double rep = kDim / lat_nd.n0 * (pi - pdev);
    gpx = (ayy * bx - axy * by) / det + rep * sx;
    gpy = (axx * by - axy * bx) / det + rep * sy;
  }

  // ---- Phase: correction u = u* − (Δt/ρ_i)⟨∇P⟩_i (eq. 6, stabilised: P_j − min_j P_j),
  //      r^{n+1} = r^n + Δt u^{n+1} -----------------------------------------------------------
  void correct(double dt) {
    const double t0 = now();
    const Cloud c = cloud();
    const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      auto value = [&](std::size_t j) { return pressure_seen_by(i, j); };
      double pmin = ps.pressure[i];
      for_each_pair(c, k_nd, i, all_neighbours, [&](const Pair& p) {
        if (neumann_walls && ps.kind[p.j] == Kind::dummy) return;
        pmin = std::min(pmin, pressure_seen_by(i, p.j));
      });
      double gpx = 0.0, gpy = 0.0;
      if (corrected_gradient) {
        corrected_pressure_gradient(c, i, pmin, gpx, gpy);
      } else {
        gradient_at(c, k_nd, i, pmin, ps.number_density[i], all_neighbours, value, gpx, gpy);
      }
      du[i] = u_star[i] - dt / ps.density[i] * gpx;
      dv[i] = v_star[i] - dt / ps.density[i] * gpy;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      ps.u[i] = du[i];
      ps.v[i] = dv[i];
      ps.x[i] = periodicity.wrap(x0[i] + dt * du[i]);
      ps.y[i] = y0[i] + dt * dv[i];
    }
    stats.t_operators += now() - t0;
  }

  // ---- Phase: collision (Koshizuka): approaching pairs closer than α Δr exchange the normal
  //      relative velocity with restitution e (equal masses; walls are immovable). -------------
  void collide(double dt) {
    if (cfg.collision_distance_ratio <= 0.0) return;
    const double t0 = now();
    const std::size_t n = ps.size();
    const double e = cfg.collision_restitution;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      du[i] = dv[i] = 0.0;
      if (ps.kind[i] != Kind::fluid) continue;
      const double lim = cfg.collision_distance_ratio * ps.spacing[i];
      for (const auto jj : neighbours.of(i)) {
        const auto j = static_cast<std::size_t>(jj);
        const double dx = periodicity.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i];
        const double r2 = dx * dx + dy * dy;
        if (r2 >= lim * lim || r2 <= 0.0) continue;
        const double r = std::sqrt(r2);
        const double vn = ((ps.u[i] - ps.u[j]) * dx + (ps.v[i] - ps.v[j]) * dy) / r;  // > 0: approaching
        if (vn <= 0.0) continue;
        // Momentum-conserving share m_j/(m_i + m_j) (½ within a phase; walls are immovable).
        const double mi = ps.density[i] * ps.spacing[i] * ps.spacing[i];
        const double mj = ps.density[j] * ps.spacing[j] * ps.spacing[j];
        const double f = is_solid(j) ? (1.0 + e) : (1.0 + e) * (mj / (mi + mj));
        du[i] -= f * vn * dx / r;
        dv[i] -= f * vn * dy / r;
      }
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      ps.u[i] += du[i];
      ps.v[i] += dv[i];
      ps.x[i] = periodicity.wrap(ps.x[i] + dt * du[i]);
      ps.y[i] += dt * dv[i];
    }
    stats.t_operators += now() - t0;
  }

  // ---- ALE / Eulerian wall model: u* on wall and dummy particles reflected from the fluid
  // before ⟨∇·u*⟩ of the pressure equation (AleMotion::mirror_velocity). With the stored wall
  // velocity instead, the lid's wall row sees the jump U → 0 at the corner as a divergence ~U/Δr
  // whose suction (∝ 1/Δt, so a kick ~U every step) pulled the corner points into the lid at
  // 0.8 U (cavity, Re = 100, measured).
  void mirror_wall_velocity() {
    ale.search(ps, search_radius, periodicity);
    ale.mirror_velocity(ps, u_star, v_star);
  }

  // ---- Phases R and C (ale_motion.hpp): r^{n+1}, then f(r^{n+1}) = f(r^L − Δt u^a) (seed eq. 4) ----
  void reconfigure_and_convect(double dt) {
    const double t0 = now();
    ale.search(ps, search_radius, periodicity);
    ale.reconfigure(ps, x0, y0, periodicity, kernel, k_nd, lat_nd.n0);
    const double t1 = now();
    ale.set_mirror_ratios([this](std::size_t i, std::size_t j) { return mirror_ratio(i, j); });
    ale.convect(ps, periodicity, kernel, dt, time);
    stats.max_courant = ale.max_courant();
    stats.t_reconfiguration += t1 - t0;
    stats.t_convection += now() - t1;
  }

  // ---- Phase R, population (point_population.hpp): split points where the spacing has opened
  //      beyond insert_spacing_ratio Δr_t, merge pairs closer than merge_spacing_ratio Δr_t,
  //      at r^{n+1} (neighbours searched there; with no change the next step reuses the list).
  void populate() {
    if (!population.active()) return;
    search();  // timed as t_neighbours
    const double t0 = now();
    const PopulationChange change = population.apply(ps, neighbours, periodicity);
    stats.particles_inserted = change.inserted;
    stats.particles_merged = change.merged;
    if (change.inserted + change.merged > 0) {
      remap(wall_heat, population.origin());  // solids first: their entries keep their index
      ale.follow_population(population.origin());
      size_work_arrays();
    }
    stats.t_reconfiguration += now() - t0;
  }

  // ---- Check: NaN, particle outside the domain --------------------------------------------
  void check_state() const {
    const std::size_t n = ps.size();
    const Rect& d = cfg.domain;
    std::ptrdiff_t bad = -1;
    int reason = 0;
#pragma omp parallel for schedule(static) reduction(max : bad)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      const bool finite = std::isfinite(ps.x[i]) && std::isfinite(ps.y[i]) && std::isfinite(ps.u[i]) &&
                          std::isfinite(ps.v[i]) && std::isfinite(ps.pressure[i]) &&
                          std::isfinite(ps.temperature[i]);
      if (!finite) bad = std::max(bad, static_cast<std::ptrdiff_t>(i));
    }
    if (bad >= 0) reason = 1;
    if (reason == 0) {
#pragma omp parallel for schedule(static) reduction(max : bad)
      for (std::size_t i = 0; i < n; ++i) {
        if (ps.kind[i] != Kind::fluid) continue;
        const double m = 0.5 * ps.spacing[i];
        const bool out = ps.y[i] < d.y_min - m || ps.y[i] > d.y_max + m ||
                         (!cfg.periodic_x && (ps.x[i] < d.x_min - m || ps.x[i] > d.x_max + m));
        if (out) bad = std::max(bad, static_cast<std::ptrdiff_t>(i));
      }
      if (bad >= 0) reason = 2;
    }
    if (reason == 0) return;
    const auto b = static_cast<std::size_t>(bad);
    throw FluidFailure(reason == 1 ? "non-finite value" : "particle left the domain", bad, ps.x[b],
                       ps.y[b], time);
  }

  void step(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw FluidFailure("invalid time step " + std::to_string(dt), -1, 0.0, 0.0, time);
    if (dt > capillary_limit() * (1.0 + 1e-9)) {
      std::ostringstream m;
      m << "time step " << dt << " s exceeds the capillary limit " << capillary_limit()
        << " s (Brackbill et al. 1992, method.md §7): refused";
      throw FluidFailure(m.str(), -1, 0.0, 0.0, time);
    }
    stats = StepStats{};
    stats.dt_s = dt;
    search();                         // neighbours at r^n
    compute_number_density();         // n, λ, 2d/(λ n) at r^n
    detect_interface();               // two phases: interface particles at r^n
    conduct_heat(dt);                 // T^{n+1}, wall heat
    capillary_curvature();            // two phases: κ at r^n for the capillary jump
    predict(dt);                      // u*, r*
    if (ale.motion() != Motion::lagrangian) mirror_wall_velocity();
    refresh_neighbours_if_needed(dt);
    compute_number_density();         // n* at r*
    detect_free_surface();
    solve_pressure(dt);               // P^{n+1}
    correct(dt);                      // u^{n+1}, r^{n+1}
    collide(dt);
    if (ale.motion() != Motion::lagrangian) reconfigure_and_convect(dt);  // u^n+1, T^n+1 at r^{n+1}
    if (ale.motion() == Motion::ale) populate();  // split / merge points at r^{n+1}
    time += dt;
    check_state();
  }

  // sqrt((ρ_l + ρ_v) Δr_min³/(4πσ)) when both phases and surface tension are present, else +inf.
  double capillary_limit() const {
    if (!two_phase || cfg.surface_tension_N_m <= 0.0) return std::numeric_limits<double>::infinity();
    double drmin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == Kind::fluid) drmin = std::min(drmin, ps.spacing[i]);
    return capillary_time_step(cfg.liquid.density_kg_m3, cfg.vapour.density_kg_m3, drmin, cfg.surface_tension_N_m);
  }

  double max_dt() const {
    const std::size_t n = ps.size();
    double umax = 0.0, drmin = std::numeric_limits<double>::infinity(), nu = 0.0, alpha = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      umax = std::max(umax, std::hypot(ps.u[i], ps.v[i]));
      drmin = std::min(drmin, ps.spacing[i]);
      nu = std::max(nu, ps.viscosity[i] / ps.density[i]);
      alpha = std::max(alpha, ps.conductivity[i] / (ps.density[i] * ps.specific_heat[i]));
    }
    if (!std::isfinite(drmin)) return cfg.dt_max_s;
    // Across the interface the viscous pair coefficient is the harmonic mean of the two phases and
    // it acts on the lighter particle: ν = 2μ_lμ_v/(μ_l + μ_v)/ρ_v exceeds both phases' own ν
    // (Hysing case 2: 0.198 against 0.1; case 1: 0.0182 against 0.01), and the run blew up at
    // t = 0.025 on the phases' own limit (case 2, 40 per unit).
    if (two_phase)
      nu = std::max(nu, harmonic(cfg.liquid.viscosity_Pa_s, cfg.vapour.viscosity_Pa_s) /
                            std::min(cfg.liquid.density_kg_m3, cfg.vapour.density_kg_m3));
    double dt = std::min(cfg.dt_max_s, capillary_limit());
    if (umax > 0.0) dt = std::min(dt, cfg.courant * drmin / umax);
    if (umax > 0.0 && ale.motion() != Motion::lagrangian)  // MAFL q ≤ mafl_max_courant for u^a = u
      dt = std::min(dt, cfg.mafl_max_courant * drmin / umax);
    const double g = std::hypot(gx(), gy());
    if (g > 0.0) dt = std::min(dt, cfg.courant * std::sqrt(drmin / g));
    const double lam_min = lat_lap.lambda0 * drmin * drmin;
    if (nu > 0.0) dt = std::min(dt, cfg.diffusion_factor * lam_min / (2.0 * kDim * nu));
    if (alpha > 0.0) dt = std::min(dt, cfg.diffusion_factor * lam_min / (2.0 * kDim * alpha));
    return dt;
  }
};

FluidSolver::FluidSolver(const FluidConfig& config) : impl_(std::make_unique<Impl>(config)) {}
FluidSolver::~FluidSolver() = default;
FluidSolver::FluidSolver(FluidSolver&&) noexcept = default;
FluidSolver& FluidSolver::operator=(FluidSolver&&) noexcept = default;

double FluidSolver::max_dt() const { return impl_->max_dt(); }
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
      e += 0.5 * p.density[i] * p.spacing[i] * p.spacing[i] * (p.u[i] * p.u[i] + p.v[i] * p.v[i]);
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
    if (p.kind[i] == Kind::fluid) m += p.density[i] * p.spacing[i] * p.spacing[i];
  return m;
}

double FluidSolver::thermal_energy_J_m() const {
  const ParticleSet& p = impl_->ps;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid)
      e += p.density[i] * p.specific_heat[i] * p.spacing[i] * p.spacing[i] * p.temperature[i];
  return e;
}

FluidCheckpoint FluidSolver::checkpoint() const {
  return FluidCheckpoint{impl_->ps, impl_->time, impl_->wall_heat, impl_->stats};
}

void FluidSolver::restore(const FluidCheckpoint& cp) {
  Impl& m = *impl_;
  const std::size_t n = m.ps.size(), nc = cp.particles.size();
  const bool same_count = nc == n;
  // "ale" inserts and merges fluid points behind the solid ones: any fluid count, same solids.
  const auto solids = [](const ParticleSet& p) {
    return static_cast<std::size_t>(std::count_if(p.kind.begin(), p.kind.end(), [](Kind k) { return k != Kind::fluid; }));
  };
  const bool same_solids = m.ale.motion() == Motion::ale && solids(cp.particles) == solids(m.ps);
  if (!(same_count || same_solids) || cp.wall_heat_J_m.size() != nc)
    throw ConfigError("fluid: restore() from a checkpoint of a different particle set");
  m.ps = cp.particles;
  m.time = cp.time_s;
  m.wall_heat = cp.wall_heat_J_m;
  m.stats = cp.last_step;
  if (m.ale.motion() == Motion::ale) {  // sizes may differ from the checkpoint's: radii, work arrays
    m.size_work_arrays();
    if (!same_count) m.ale.clear_diagnostics(nc);  // the last step's belong to other points
  }
  // Leave the solver as the constructor / a completed step does: neighbours, n_i and the free
  // surface of the restored positions (step() recomputes them anyway before reading them).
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

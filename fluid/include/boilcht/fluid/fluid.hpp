// boilcht fluid: single-phase semi-implicit MPS (Koshizuka & Oka 1996) with the kernel and particle
// interaction models of the MPS-MAFL seed (method.md §§2–3, 6–7): explicit viscosity and gravity,
// implicit pressure Poisson equation with a compressibility term, pressure-gradient correction,
// wall + dummy particle layers, free surface at P = 0, explicit liquid conduction with exact
// pair-flux accounting of the heat that enters through the walls.
// Knows nothing of the heater: a coupling layer drives it through set_wall_temperature() /
// wall_heat_J_m() and the driver through max_dt() / step().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "boilcht/fluid/particles.hpp"
#include "boilcht/fluid/water_properties.hpp"

namespace boilcht::fluid {

// A configuration the fluid solver cannot run (the scene loader should have caught it first).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run cannot continue: a non-finite value, a particle that left the domain, or a pressure
// solve that did not converge. what() says what, where and when; the accessors repeat it.
class FluidFailure : public std::runtime_error {
 public:
  FluidFailure(const std::string& what, std::ptrdiff_t particle, double x_m, double y_m,
               double time_s);
  std::ptrdiff_t particle() const { return particle_; }  // -1 when not tied to a particle
  double x_m() const { return x_; }
  double y_m() const { return y_; }
  double time_s() const { return time_; }

 private:
  std::ptrdiff_t particle_;
  double x_, y_, time_;
};

struct Rect {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
};

// Velocity condition of a wall: no-slip mirrors the fluid velocity about the wall surface in the
// viscous term (zero tangential velocity relative to the wall); free-slip leaves the wall out of the
// viscous sum (zero tangential stress). Both keep the normal velocity through the pressure equation.
enum class WallKind { no_slip, free_slip };

// One side of the rectangular tank. Walls lie outside the domain rectangle: one wall layer
// (in the pressure equation) plus dummy layers, enough to fill the largest kernel radius.
// Corner particles belong to the first present side of bottom, top, left, right and take its kind.
struct WallSide {
  bool present = false;
  WallKind kind = WallKind::no_slip;
  WallThermal thermal = WallThermal::adiabatic;
  double temperature_K = 293.15;      // used when thermal == temperature
  double tangential_velocity_m_s = 0.0;  // wall velocity along the side (bottom/top: x; left/right: y)
};

// A block of fluid of one phase, filled on the lattice x = domain.x_min + (i + 1/2) Δr (same in
// y): the rectangle `region`, or the disc of `radius_m` about (centre_x_m, centre_y_m). Where
// blocks overlap, the first block listed claims the site (a bubble is listed before the pool).
struct FluidBlock {
  Rect region;
  double temperature_K = 293.15;
  double velocity_x_m_s = 0.0, velocity_y_m_s = 0.0;
  enum class Shape { rectangle, circle } shape = Shape::rectangle;
  double centre_x_m = 0.0, centre_y_m = 0.0, radius_m = 0.0;  // Shape::circle
  Phase phase = Phase::liquid;
};

struct FluidConfig {
  // Geometry. `domain` is the region the fluid may occupy; a particle outside it (by more than
  // Δr/2) stops the run. Walls are built outside the domain on the sides marked present.
  Rect domain;
  WallSide bottom, top, left, right;
  bool periodic_x = false;            // left/right must then be absent; width a multiple of Δr
  std::vector<FluidBlock> blocks;

  // Discretisation.
  double spacing_m = 1.0e-3;          // Δr; with a graded spacing_field, Δr_min (the finest row)
  // Initial particle spacing (method.md §2, variable particle size; fluid/src/spacing_field.hpp).
  //  "uniform": the lattice of spacing_m.
  //  "graded": rows parallel to `wall`, the first of thickness spacing_m, each next growth_ratio
  //     times thicker up to spacing_max_m; walls and dummies take the spacing of the fluid row or
  //     column next to them. Blocks select the sites of this layout that they contain.
  struct SpacingField {
    std::string kind = "uniform";   // "uniform" | "graded"
    std::string wall = "bottom";    // "bottom" | "top": the side of the finest row
    double spacing_max_m = 0.0;     // Δr_max ≥ spacing_m
    double growth_ratio = 1.2;      // Δr_{k+1}/Δr_k, in (1, 1.5]
  } spacing_field;
  std::string kernel = "seed";        // "seed" (eq. 5, piecewise quadratic) | "standard" (r_e/r − 1)
  double re_number_density = 2.1;     // r_e/Δr for n_i, surface detection, gradient, divergence
  // r_e/Δr of the number density n*_i that the γ source of the pressure equation corrects (and of
  // its n⁰), in (1, re_number_density]. 2.0 puts the lattice's r = 2Δr shell on the kernel's edge,
  // where the seed kernel's w and w' both vanish. At 2.1 that shell enters n with a weight of
  // 0.009 but a slope w' of −0.18/Δr, so the γ source reacts to grid-scale displacements that the
  // gradient and divergence (weight w/r² = 0.002 there) hardly see, with the opposite sign for
  // some wave numbers: the resting lattice grew by 2 % a step (largest eigenvalue of the
  // linearised step 1.0187, closed box at rest, test_linear_stability; von Neumann analysis of
  // the step on the square lattice 1.0227 at k = (0.78, 1.0) π/Δr, and 1.000000 with 2.0 for
  // γ = 0.1–0.4). Growth per step, so the smaller Δt, the faster in time (hydrostatic tank,
  // Δr = 2.5 mm: drift 0.52 / 1.16 / 14.5 Δr at 1, ½, ¼ of its Δt with 2.1).
  std::optional<double> re_source_density;  // unset: re_number_density (the former scheme, bit for bit)
  // Kernel of that number density n*_i and its n⁰: "seed" (the solver's kernel, default, the
  // former scheme bit for bit) or "wendland" (Wendland's C² function, positive
  // definite: the γ source then never reacts to a grid-scale displacement with the opposite sign
  // to the pressure equation's; von Neumann analysis of the step on the square lattice, γ = 0.2:
  // 1.000000 at every radius from 2.0 to 4.0, against 1.0227 / 1.0489 / 1.0314 / 1.0256 with the
  // seed kernel at 2.1 / 2.2 / 2.5 / 3.0; γ ≥ 0.5 overshoots, period-2, at 2.1).
  std::string source_kernel = "seed";
  double re_laplacian = 3.1;          // r_e/Δr for the Laplacians (viscosity, PPE, conduction)
  // Laplacian normalisation 2d/(λ n): "reference" uses the lattice n⁰, λ⁰ (scaled by Δr²; the
  // standard MPS choice), "local" the per-particle n_i, λ_i of eq. 10 (the seed's choice).
  std::string laplacian_normalisation = "reference";

  // Physics.
  PhaseProperties liquid = water::liquid_at(293.15);
  PhaseProperties vapour = water::kSaturation1atm.vapour;  // used by blocks of Phase::vapour
  // Surface tension of the liquid–vapour interface (seed eq. 14; applied as the pressure jump
  // σκ across liquid–vapour particle pairs, ghost-fluid form; acts only where both phases are
  // present). Default: water at T_sat, 1 atm (IAPWS,
  // shared/reference/sat_water_1atm.csv).
  double surface_tension_N_m = water::kSaturation1atm.surface_tension_N_m;
  // Static contact angle at every wall, degrees, measured through the liquid; 0 = no adhesion
  // condition (the interface normal near a wall is the colour gradient's). Otherwise in (0, 180):
  // Brackbill, Kothe & Zemach (1992) wall adhesion (method.md §4; fluid/src/surface_tension.hpp),
  // the normal of interface-band particles in the first row at a wall set to t_w sin θ − n_w cos θ
  // before the curvature. The seed's nucleate-boiling case uses 45° on a no-slip wall.
  double contact_angle_deg = 0.0;
  double gravity_x_m_s2 = 0.0, gravity_y_m_s2 = -9.80665;
  // Viscous term of two phases: "laplacian" ⟨∇·(μ∇u)⟩ with harmonic-mean pair viscosities (exact
  // within a phase); "full" adds (∇u)ᵀ·∇μ on interface particles, the rest of ∇·[μ(∇u + ∇uᵀ)] for
  // an incompressible flow. "full" is explicit with the liquid viscosity over the vapour density:
  // stable at ratio 10 (Hysing case 1), it blew up at t = 0.02 at ratio 1000 (Hysing case 2).
  std::string viscous_stress = "laplacian";

  // Pressure equation (eq. 12 + compressibility of method.md §3):
  //   Σ_j a_ij (P_j − P_i) − P_i/(ρc²Δt²) = ∇·u*/Δt − γ (n* − n⁰)/(n⁰ Δt²) − P_i^n/(ρc²Δt²)
  // γ of the mixed (Tanaka & Masunaga 2010) source; 0 = eq. 12. The corrected pressure gradient
  // needs it (≈ 0.2) to keep the particle spacing (see pressure_gradient).
  double source_relaxation = 0.2;
  // Source of the pressure equation:
  //  "mixed": −⟨∇·u*⟩/Δt + γ (n* − n⁰)/(n⁰Δt²) as above (γ = source_relaxation);
  //  "number_density": γ (n* − n⁰)/(n⁰Δt²) alone (Koshizuka & Oka 1996; MPS-Basic, γ ≈ 0.2).
  //     With clamp_negative_pressure this is the MPS-Basic scheme; it does NOT stabilise the
  //     hydrostatic tank either (see the fluid report), dam-break fronts agree with "mixed".
  std::string pressure_source = "mixed";
  // The number-density error e_i that the γ term corrects:
  //  "reference" (default): (n* − n⁰)/n⁰;
  //  "equation_of_state": (n* − n⁰)/n⁰ − P^n/(ρc²), the deviation from the density the particle's
  //     own equation of state gives it at P^n. With "reference" the γ term feeds the acoustic
  //     modes of a closed (full) box once Δt resolves them, (πcΔt/L)² below about γ (measured
  //     bracket: unstable at (πcΔt/L)²/γ ≤ 0.55, stable at ≥ 1.8, Hysing case 2 set-up, c = 500).
  std::string density_error = "reference";
  bool clamp_negative_pressure = false;  // P = max(P, 0) after the solve (MPS-Basic)
  // "amg_cg" | "cg_jacobi" | "cg_ic" | "bicgstab" | "cholmod"; default chosen by measurement
  // (bench_fluid dam break, 1 thread, best of 3 on a shared machine), particle-steps/s at 20k
  // fluid particles: AMG-CG 3.2e5 (10 iterations/step) vs 1.7e5 CG-Jacobi (318), 1.4e5 CG-IC,
  // 1.2e5 BiCGSTAB, 0.4e5 CHOLMOD; at 80k: 1.9e5–2.5e5 (11) vs 1.0e5 CG-Jacobi (614), 0.75e5
  // CG-IC; at 5k AMG-CG and CG-Jacobi are level (3.2e5, 3.0e5). Later (free-surface identity
  // rows, the present AMG options): AMG-CG 5.1e5 at 7.0 iterations a step, 20k, 1 thread.
  std::string pressure_solver = "amg_cg";
  double pressure_tolerance = 1.0e-8;  // relative residual |b − AP|/|b|
  int pressure_max_iterations = 2000;
  // "amg_cg": solves one AMG hierarchy serves before it is rebuilt (also rebuilt when the system's
  // size changes — free-surface particles keep an identity row, so only a population change does
  // — and when a solve on a kept one fails). 1: a new one every solve, the result of a step
  // depends on its matrix only. Above 1 results differ within pressure_tolerance, and a
  // checkpoint carries the kept hierarchy, so a restored run repeats bit for bit. Default 8,
  // measured (dam break, 23k particles, 80 steps, 1 thread, 2 alternating pairs, scratch driver,
  // the AMG options of pressure_poisson.hpp): solve time over the rest of the step 0.99–1.02
  // against 2.11–2.15 with 1, at 7.0 and 6.9 PCG iterations a step; 16 and 32: 0.84–0.96 at
  // 7.1 and 7.8 iterations (20k), but 1.14 against 1.10 at 86k over 32 steps. Before the
  // free-surface identity rows the unknown count changed every 2.7 steps and 8 saved little.
  int amg_setup_interval = 8;
  // false: the fluid fills a closed domain, so no particle is ever a free-surface (P = 0) particle
  // (a closed two-phase box flagged disordered interior liquid as surface and punched P = 0 holes
  // in the pressure field, measured on the static bubble).
  bool free_surface_detection = true;
  double surface_beta = 0.97;         // free surface where n_i < β n⁰ ...
  double surface_asymmetry = 0.2;     // ... or |Σ (r_j − r_i) w_ij| / (n⁰ Δr_i) above this (fluid)
  // Free-surface rule for fluid particles: "either" is the rule above; "both" (default) asks for
  // a deficient AND one-sided neighbourhood, n_i < β n⁰ and asymmetry > surface_asymmetry_min (or
  // n_i < surface_beta_isolated n⁰, or asymmetry > surface_asymmetry). With "either" the row under
  // the surface (n ≈ 0.97 n⁰ after a 1–2 % expansion) flickers in and out of P = 0 every step, a
  // ±5 % pressure pulse that keeps the layer agitated (|u| ~ 0.02 m/s, measured).
  std::string surface_rule = "both";
  double surface_asymmetry_min = 0.05;
  double surface_beta_isolated = 0.8;
  // Wall treatment in the pressure equation:
  //  "truncated": wall rows see fluid + wall neighbours only (dummies left out), the
  //     wall condition enters through the wall velocity in ⟨∇·u*⟩; a wall particle with
  //     n_i < β n⁰ is a free-surface (P = 0) particle.
  //  "neumann" (default): every PPE row sees the dummies as hydrostatic ghosts, P_d − P_i = ρ g·(r_d − r_i)
  //     (the Neumann condition ∂P/∂n = ρ g·n, moved to the right-hand side: A stays symmetric);
  //     the divergence is taken over fluid neighbours only and wall rows have no velocity source;
  //     P̂_i of the stabilised gradient is taken over fluid + wall neighbours (never dummies); a
  //     wall particle is P = 0 when no fluid particle off the free surface touches it (dry, or
  //     touched by splash only) or n_i < β n⁰ (above the liquid: solved with hydrostatic ghosts
  //     it took P < 0, −95 and −181 Pa one and two rows above the surface, and pulled the
  //     contact-line particle into the wall); in the gradient of a particle of a liquid body such
  //     a P = 0 wall particle is a hydrostatic ghost too. Removes the corner and lower-side-wall
  //     pressure deficit of "truncated" (see the fluid report).
  std::string wall_pressure = "neumann";
  // Pressure gradient of the correction step:
  //  "stabilised": (d/n_i) Σ (P_j − min_j P_j) r_ij/r_ij² w_ij (Koshizuka et al. 1998).
  //     Its repulsion, ∝ P_i − min_j P_j ≈ 2ρ|g|Δr at hydrostatic rest, gives the square lattice a
  //     negative shear stiffness: adjacent columns slide vertically against each other, a
  //     divergence-free mode the pressure equation does not see, e-folding in ~0.03 s at Δr = 5 mm
  //     (measured, periodic layer); the growth of the hydrostatic column.
  //  "corrected" (default): corrective-matrix gradient of (P_j − P_i) (Khayyer & Gotoh 2011, exact for a
  //     linear field on any arrangement) plus the stabilised repulsion built from the deviation
  //     from hydrostatic, P_i − min_j [P_j − ρ g·(r_j − r_i)], which vanishes at rest (and is left
  //     out on free-surface particles of a liquid body, where P_i = 0 is imposed). Removes the
  //     column-sliding growth (periodic layer at rest to 1e-7 m/s); needs source_relaxation > 0
  //     (≈ 0.2) to keep the particle spacing, and wall_pressure = "neumann" near walls.
  std::string pressure_gradient = "corrected";
  // First moment of the pressure equation's Laplacian, m_i = Σ_j a_ij r_ij (operators.hpp): 0 on
  // a full lattice, not in the transition rows of a graded cloud, where the exact hydrostatic
  // field is then no discrete solution (a spurious source m_i·ρ g).
  //  "none": the pair sum Σ a_ij (P_j − P_i) alone.
  //  "hydrostatic": Σ a_ij (P_j − P_i) − m_i·ρ_i g, the first-moment-corrected Laplacian with
  //     the hydrostatic gradient as the estimate of ∇P; the term is known, so it goes to the
  //     right-hand side and the matrix stays the same (symmetric).
  // Pair weights of the pressure equation's Laplacian:
  //  "pair_average": a_ij = ½(N_i + N_j)·2/(ρ_i + ρ_j)·w_ij, row i as written above.
  //  "conservative": row i multiplied by the particle's area V_i = Δr_i², with the pair weight
  //     ½(V_i N_i + V_j N_j)·2/(ρ_i + ρ_j)·w_ij (the conduction's volume-weighted form): still
  //     symmetric, and Σ_i V_i (source)_i is what crosses the boundary, as in ∫∇²P dA = ∮∂P/∂n.
  //     With the pair average the unweighted Σ_i (source)_i does, so a source in the fine rows of
  //     a 1:4 graded cloud acts (Δr_max/Δr_min)² = 16 times too strongly on the coarse rows
  //     (graded hydrostatic layer, first step: 7.3 kPa against 0.49 kPa on a uniform 2.5 mm
  //     cloud, measured). On a uniform cloud V_i is one constant: the same solution.
  std::string pressure_laplacian = "pair_average";
  std::string pressure_first_moment = "none";
  // Reference number density n⁰ of the γ source γ (n*_i − n⁰)/(n⁰ Δt²):
  //  "lattice": the square-lattice n⁰ of the kernel, the same for every particle (standard MPS).
  //  "initial": each particle's own n_i on the initial cloud. On a graded cloud n_i/n⁰ is
  //     0.97–1.02 at rest (no lattice), so "lattice" makes a resting layer a source; "initial"
  //     keeps the initial layout as the rest state. Not with point insertion or merging (a new
  //     point has no initial cloud).
  std::string source_reference = "lattice";
  // Compatibility of the pressure equation in a closed domain (no P = 0 particle, e.g. a full box
  // with free_surface_detection = false): summed over all rows, the pair terms cancel and
  // Σ_i (P_i^{n+1} − P_i^n)/(ρ_i c_i² Δt²) = Σ_i (source_i), so any net source — the γ term of a
  // disordered cloud, whose n_i sits below the lattice n⁰ everywhere — moves the pressure level
  // step after step, and the level change acts on each row through its compressibility term, most
  // on the most compressible phase: the vapour takes up what the liquid's sources leave over.
  //  "none": as written above (the level is free).
  //  "mean_free": the mean of the sources (ghost, divergence and γ terms; per area with the
  //     "conservative" Laplacian) is removed before the solve, the discrete form of the
  //     compatibility condition ∫ source dA = ∮ ∂P/∂n ds of the pure Neumann problem, so the
  //     level Σ P_i/(ρ_i c_i²) stays where it starts. No effect where a P = 0 particle exists (it
  //     fixes the level).
  // Measured: Hysing case 2 (ratio 1000, closed box) runs through t = 3 with "mean_free" (with
  // "none" a particle leaves at t = 2.82; cases/rising_bubble_hysing2.toml); its bubble area at
  // t = 0.5 −0.80 % against +4.2 % (test_pressure_level); case 1 (ratio 10) unchanged, y_c(3)
  // +1.88 % against +1.98 %. Static bubble, 1000 steps (test_static_bubble): Voronoi area
  // −0.33 / +0.07 / +0.22 % at ratios 10 / 1000 / 1603.5 against +3.5 / +4.0 / +3.8 % with
  // "none", Laplace jump within 1.7 %. Steam bubble at 1604 (test_rising_bubble): area within
  // 0.85 % over 50 ms against +8 % with "none". Both since the vapour's repulsion carries its
  // pair-density inertia (corrected_pressure_gradient); before that "mean_free" blew up there
  // (static bubble at 1000: Ca 13; steam bubble at 33 ms). Not the default: it moves the 45°
  // contact angle at ratio 100 from 41.2° to 38.7° (before the AMG smoother change) (test_contact_angle), not understood.
  std::string pressure_compatibility = "none";

  // Collision model (Koshizuka): pairs closer than ratio·(Δr_i + Δr_j)/2 lose approach velocity;
  // 0 = off.
  double collision_distance_ratio = 0.5;
  double collision_restitution = 0.2;

  // Time step limits (method.md §7): Δt = min(C_u Δr/|u|max, C_u sqrt(Δr/|g|),
  //   f λ/(2dν), f λ/(2dα), dt_max).
  double courant = 0.2;
  double diffusion_factor = 0.5;
  double dt_max_s = 1.0e-2;

  int threads = 0;                    // OpenMP threads for the fluid loops; 0 = leave as is

  // Computing-point motion (method.md §1, §3 steps R and C): "lagrangian" (u^c = u, pure MPS: the
  // re-configuration and convection phases do not run), "eulerian" (u^c = 0: every fluid point
  // returns to r^n and MAFL convects u, v, T from r^L), "ale" (free-surface points Lagrangian,
  // the others shifted from r^L by δr = −shift_coefficient Δr² G_i, |δr| ≤ max_shift_ratio Δr;
  // near_wall and surface_shift below; no shift that brings a pair within collision_distance_ratio).
  std::string motion = "lagrangian";
  double shift_coefficient = 0.05;
  double max_shift_ratio = 0.2;
  // G_i of the "ale" shift (reconfiguration.cpp): "concentration" (default), the particle
  // concentration gradient (d/n_i) Σ_j (Δr_j/Δr_i) r_ij/r_ij² w_ij (eq. 6 with the difference
  // Δr_j/Δr_i, 1 on a uniform cloud, on every pair;
  // Xu et al. 2009, Lind et al. 2012: it points to where the neighbours crowd, strongest toward a
  // close pair), or "number_density", the eq. 6 gradient of the n field divided by n⁰, blind to a
  // close pair (both ends of it have the same high n). Measured, Hysing case 1 at 40 per unit
  // (Δt = 0.005, population off): "number_density" leaves 17 % of the points with a neighbour
  // nearer than 0.7 Δr at t = 1 (as Lagrangian MPS), "concentration" none.
  std::string shift_gradient = "concentration";
  // Strength of the "ale" shift (reconfiguration.cpp): "step" (default), δr = −C Δr_i² G_i every
  // step, so the shift per unit time grows as 1/Δt and a fluid at rest is still re-arranged; or
  // "flow", δr = −C (U Δt) Δr_i G_i with U the largest fluid speed of the step (Xu et al. 2009:
  // the shift scaled by U_max Δt), a displacement per unit time independent of Δt and nil at rest.
  std::string shift_scaling = "step";
  // "ale" rule for the fluid points within the number-density radius of a wall (reconfiguration.cpp):
  // "shifted" (default: like the bulk, shifted from r^L), "fixed" (r^{n+1} = r^n) or "tangential"
  // (the displacement from r^n loses its components along the normals of the walls in reach).
  // "fixed" and "tangential" hold points the fluid leaves behind: the ALE dam break stopped at
  // T = 1.30 ("fixed", particle through the floor) and T = 2.70 ("tangential", population off,
  // KE 19 J/m against 2.4 J/m in Lagrangian MPS at the same time), measured.
  std::string near_wall = "shifted";
  // "ale" shift of bulk points next to the free surface (a free-surface point within their
  // number-density radius): "none" (default: not shifted, Lagrangian like the surface points, a
  // Lagrangian band one radius deep), "tangential" (its component toward the free-surface
  // neighbours removed, Lind et al. 2012) or "full". Measured (ALE dam break, a = 5 cm, against
  // Martin & Moyce with one constant delay, test_fluid_verification): "none" 3.5 / 2.9 % at
  // a/Δr = 10 / 20; "tangential" 4.0 / 5.5 %: along a thin tongue "along the surface" is toward
  // its tip, and at a/Δr = 20, T = 2 single points ran 4–7 Δr ahead of the surge's body.
  std::string surface_shift = "none";
  // Velocity of the wall and dummy particles in the convection phase's reconstruction (phases C of
  // "eulerian" and "ale"): "mirror" (default: the wall's own condition, the no-slip image
  // u_w − m(u_i − u_w) on a no-slip wall, the reflection on a free-slip one) or "slip" (on every
  // wall the tangential component extended evenly, u_w,t + (u_i − u_w)_t, the normal one as the
  // no-slip image). The no-slip condition is the viscous term's; with the no-slip image the remap
  // adds a wall friction of its own at every shift, so the more steps per unit time the more
  // friction. Measured (ALE dam break, a = 5 cm, Martin & Moyce with one constant delay): "mirror"
  // 3.5 / 2.9 / 10.0 % at a/Δr = 10 / 20 / 40, the surge's wall row slowed to a quarter of
  // Lagrangian MPS's and its tip breaking into spray; "slip" 3.6 / 2.9 / 2.8 %. Not the default:
  // with it the 45° sessile bubbles read 38.6° and 39.7° (test_contact_angle with it set, tolerance
  // 5°; the 120° ones 117.8° and 117.7°, as without).
  std::string wall_extension = "mirror";
  // Courant number of the convection phase, q = |u^a|Δt/Δr ≤ this (≤ 1: one upstream cell); the
  // time step keeps q ≤ it for u^a = u, and a step that exceeds it fails.
  double mafl_max_courant = 0.5;
  // Point insertion and merging ("ale" only; method.md §3 step R, fluid/src/point_population.hpp):
  // a point whose widest neighbour gap (the diameter of the empty disc beside it) exceeds
  // insert_spacing_ratio Δr_t is split in two, two points closer than merge_spacing_ratio Δr_t are
  // merged, conserving mass ρΔr², momentum and heat exactly (Δr_t: spacing_m, or the graded
  // spacing_field). 0 turns either off. 1.9: a square lattice has gaps of √2 Δr_t, a missing
  // point leaves 2 Δr_t, the hole-free ALE dam break reaches 1.78 Δr_t (measured).
  double insert_spacing_ratio = 1.9;  // 0 or in (√2, 4]
  double merge_spacing_ratio = 0.5;   // in [0, 1/√2)
};

// Free-slip flag of each side, indexed by Side (Side::none: false). Built once by the solver and
// the MAFL ghost mirror so the per-pair test in the viscous sum is one table look-up.
inline std::array<bool, 5> free_slip_sides(const FluidConfig& c) {
  std::array<bool, 5> f{};
  f[static_cast<std::size_t>(Side::bottom)] = c.bottom.kind == WallKind::free_slip;
  f[static_cast<std::size_t>(Side::top)] = c.top.kind == WallKind::free_slip;
  f[static_cast<std::size_t>(Side::left)] = c.left.kind == WallKind::free_slip;
  f[static_cast<std::size_t>(Side::right)] = c.right.kind == WallKind::free_slip;
  return f;
}

// Statistics of the last step.
struct StepStats {
  double dt_s = 0.0;
  int pressure_iterations = 0;
  double pressure_residual = 0.0;
  std::size_t pressure_unknowns = 0;  // rows solved for (off the free surface; its P = 0 rows are identities)
  std::size_t free_surface_particles = 0;
  bool neighbours_refreshed = false;  // re-searched after the predictor (large displacement)
  // Wall-clock seconds of the phases.
  double t_neighbours = 0.0, t_operators = 0.0, t_assembly = 0.0, t_solve = 0.0;
  // MPS-MAFL phases R (with its neighbour search) and C; 0 in "lagrangian" motion.
  double t_reconfiguration = 0.0, t_convection = 0.0;
  // Convection phase (motion "eulerian" / "ale"; 0 in "lagrangian"): max q = |u^a|Δt/Δr.
  double max_courant = 0.0;
  // Points split / pairs merged by the re-configuration phase in this step ("ale"; else 0).
  std::size_t particles_inserted = 0, particles_merged = 0;
};

// Everything FluidSolver::step() reads: the whole particle set (positions, velocities, the
// pressure that warm-starts the solve and enters the compressibility term, temperatures, wall
// temperatures, ...), the time, the wall heat accumulators and the last step's statistics.
// Neighbour lists, number densities and the matrix are rebuilt from it by every step, so a
// restored solver repeats a step bit for bit (same thread count). Plain value: copy freely.
struct FluidCheckpoint {
  ParticleSet particles;
  double time_s = 0.0;
  std::vector<double> wall_heat_J_m;
  StepStats last_step;
  // The pressure solver's kept state (an AMG hierarchy with amg_setup_interval > 1, shared, not
  // copied), so that restore() repeats the step bit for bit.
  std::shared_ptr<const void> pressure_solver_state;
};

class FluidSolver {
 public:
  explicit FluidSolver(const FluidConfig& config);
  ~FluidSolver();
  FluidSolver(const FluidSolver&) = delete;
  FluidSolver& operator=(const FluidSolver&) = delete;
  FluidSolver(FluidSolver&&) noexcept;
  FluidSolver& operator=(FluidSolver&&) noexcept;

  // Largest stable step from the current state (CFL, gravity, viscous and thermal limits).
  double max_dt() const;
  // Advance by dt (<= max_dt()): neighbours → conduction → predictor → pressure → correction.
  // Throws FluidFailure; the state is then that of the failed step (for a post-mortem frame).
  void step(double dt);

  double time_s() const;
  const ParticleSet& particles() const;
  const StepStats& last_step() const;
  std::size_t fluid_particle_count() const;
  double kinetic_energy_J_m() const;     // Σ ½ ρ Δr² |u|² over fluid particles
  double thermal_energy_J_m() const;     // Σ ρ c_p Δr² T over fluid particles
  // The vapour phase as a whole (Δr²-weighted): area, centroid, mean velocity (0 without vapour).
  struct PhaseSummary {
    double area_m2 = 0.0, centroid_x_m = 0.0, centroid_y_m = 0.0, mean_u_m_s = 0.0, mean_v_m_s = 0.0;
  };
  PhaseSummary vapour_summary() const;
  double reference_number_density() const;  // n⁰ (number-density radius)

  // Save / roll back the state (implicit coupling iterations: checkpoint, step, compare, restore,
  // step again). restore() accepts a checkpoint of any solver built from the same configuration
  // (same particle count; in "ale" motion, where points are inserted and merged, the same solid
  // particles and any fluid count); throws ConfigError otherwise.
  FluidCheckpoint checkpoint() const;
  void restore(const FluidCheckpoint& checkpoint);

  // Wall heat accounting (coupling hooks). Indices are particle indices; only wall and dummy
  // particles with WallThermal::temperature exchange heat.
  void set_wall_temperature(std::size_t particle, double temperature_K);
  // Heat that has entered the fluid from each solid particle since the last reset, J/m, the
  // exact sum of the pair fluxes used in the conduction update (0 on fluid particles).
  std::span<const double> wall_heat_J_m() const;
  double total_wall_heat_J_m() const;
  void reset_wall_heat();

  // Re-configuration shift r^{n+1} − r^L [m] and convection Courant number q of the last step,
  // per particle (0 on solids, and everywhere in "lagrangian" motion).
  std::span<const double> displacement_x_m() const;
  std::span<const double> displacement_y_m() const;
  std::span<const double> courant() const;
  // Σ ρ_i Δr_i² over fluid particles, kg/m: the mass that point insertion and merging conserve.
  double fluid_mass_kg_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace boilcht::fluid

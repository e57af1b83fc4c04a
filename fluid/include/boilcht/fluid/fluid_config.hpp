// boilcht fluid: the configuration of one MPS-MAFL fluid (geometry, blocks, properties, schemes,
// time step, motion). Validated once by the solver (ConfigError); the scene loader reads it from
// the [fluid] tables (cases/README.md).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "boilcht/fluid/config_limits.hpp"
#include "boilcht/fluid/particles.hpp"
#include "boilcht/fluid/schemes.hpp"
#include "boilcht/fluid/water_properties.hpp"

namespace boilcht::fluid {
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
  enum class Shape { rectangle, circle, film } shape = Shape::rectangle;
  double centre_x_m = 0.0, centre_y_m = 0.0, radius_m = 0.0;  // Shape::circle
  Phase phase = Phase::liquid;
  // Shape::film: the domain's width from its bottom up to the seed's eq. 15 (below), y_c and ε.
  double film_height_m = 0.0, film_amplitude_m = 0.0;
  // Shape::circle only: the temperature, and the velocity along the radius (outward, added to
  // velocity_x/y), as functions of the distance from the centre, linear between the rows
  // (radius_m rising strictly), the end rows' values beyond them; empty: temperature_K throughout.
  // A thermal layer about a bubble started from a similarity solution (cases/README.md).
  struct RadialProfile {
    std::vector<double> radius_m, temperature_K, radial_velocity_m_s;  // velocity empty: none
  } profile{};
};

// The seed's initial vapour film (eq. 15, its wave number n = 1): y_s(x) = y_c + ε[cos(2πx/L) +
// sin(πx/L)], x from the domain's left edge, L its width; the bracket lies in [0, 9/8] over [0, L].
double film_surface_y(const FluidBlock& film, const Rect& domain, double x);
// Its area ∫₀ᴸ (y_s − y_min) dx = L (y_c + 2ε/π), m² (per metre of depth).
double film_area_m2(const FluidBlock& film, const Rect& domain);
// Does the block contain (x, y)? (Its edges excluded.)
bool block_contains(const FluidBlock& b, const Rect& domain, double x, double y);

// The fluid's configuration. Every key, its range and its measured effect is documented in
// cases/README.md under the scene key given here in brackets; the comments say why in brief.
struct FluidConfig {
  // Geometry. `domain` is the region the fluid may occupy; a particle outside it (by more than
  // Δr/2) stops the run. Walls are built outside the domain on the sides marked present.
  Rect domain;
  WallSide bottom, top, left, right;
  bool periodic_x = false;            // left/right must then be absent; width a multiple of Δr
  std::vector<FluidBlock> blocks;

  // Discretisation.
  double spacing_m = 1.0e-3;          // Δr; with a graded spacing_field, Δr_min (the finest row)
  // Initial particle spacing (method.md §2, variable particle size; fluid/src/spacing_field.hpp):
  // uniform, or rows parallel to `wall`, the first spacing_m thick, each next growth_ratio times
  // thicker up to spacing_max_m ([fluid.spacing]).
  struct SpacingField {
    SpacingLayout kind = SpacingLayout::uniform;
    GradedFrom wall = GradedFrom::bottom;
    double spacing_max_m = 0.0;     // Δr_max ≥ spacing_m
    double growth_ratio = 1.2;      // Δr_{k+1}/Δr_k, in (1, 1.5]
  } spacing_field;
  double re_number_density = 2.1;     // r_e/Δr for n_i, surface detection, gradient, divergence
  // r_e/Δr of the number density n*_i that the γ source corrects, in (1, re_number_density]; 2.0
  // puts the lattice's 2Δr shell on the kernel's edge (a resting lattice is then neutral).
  std::optional<double> re_source_density;  // unset: re_number_density
  KernelType source_kernel = KernelType::seed;  // kernel of n*_i and its n⁰
  double re_laplacian = 3.1;          // r_e/Δr for the Laplacians (viscosity, PPE, conduction)
  LaplacianNormalisation laplacian_normalisation = LaplacianNormalisation::reference;

  // Physics.
  PhaseProperties liquid = water::liquid_at(293.15);
  PhaseProperties vapour = water::kSaturation1atm.vapour;  // used by blocks of Phase::vapour
  // "iapws": k, c_p, μ, ρ of each vapour particle at its T (water::vapour_at), its T moved with its
  // enthalpy, its area m/ρ with its density; `vapour` then gives the sound speed, and its ρ only
  // the phase-change and capillary time-step limits ([fluid.vapour] properties).
  VapourProperties vapour_properties = VapourProperties::constant;
  // Surface tension (seed eq. 14), applied as the pressure jump σκ across liquid–vapour pairs.
  double surface_tension_N_m = water::kSaturation1atm.surface_tension_N_m;
  // Static contact angle through the liquid, degrees; 0 = no adhesion condition, else in
  // (0, 180): Brackbill, Kothe & Zemach (1992) wall adhesion (method.md §4).
  double contact_angle_deg = 0.0;
  double gravity_x_m_s2 = 0.0, gravity_y_m_s2 = -9.80665;
  ViscousStress viscous_stress = ViscousStress::laplacian;

  // Evaporation and condensation at the liquid–vapour interface (method.md §5, [fluid.phase_change]):
  // the interface held at T_sat, the heat both sides conduct to it evaporates ṁ″ = (q_l + q_v)/h_fg.
  struct PhaseChange {
    bool enabled = false;
    double saturation_temperature_K = water::kSaturation1atm.temperature_K;
    double latent_heat_J_kg = water::kSaturation1atm.latent_heat_J_kg;
  } phase_change;

  // Pressure equation (eq. 12 + compressibility of method.md §3, [fluid.pressure]):
  //   Σ_j a_ij (P_j − P_i) − P_i/(ρc²Δt²) = ∇·u*/Δt − γ e_i/Δt² − P_i^n/(ρc²Δt²),
  //   e_i = (n* − n⁰)/n⁰ − P_i^n/(ρc²): a phase compressed by its own pressure is not in error, so
  //   γ does not fight it (a steam layer under water would bounce on its acoustics: cases/README.md)
  struct Pressure {
    double source_relaxation = 0.2;     // γ (Tanaka & Masunaga 2010); 0 = eq. 12
    SourceDensity source_density = SourceDensity::number_density;
    PressureSolver solver = PressureSolver::amg_cg;
    double tolerance = 1.0e-8;          // relative residual |b − AP|/|b|
    int max_iterations = 2000;
    // Solves one AMG hierarchy serves before it is rebuilt (also on a size change or a failed
    // solve); a checkpoint carries the kept hierarchy, so a restored run repeats bit for bit.
    int amg_setup_interval = 8;
    WallPressure wall_pressure = WallPressure::neumann;
    PressureLaplacian laplacian = PressureLaplacian::pair_average;
    FirstMoment first_moment = FirstMoment::none;
    Compatibility compatibility = Compatibility::mean_free;  // acts only where no particle is P = 0
  } pressure;

  // Free surface ([fluid.free_surface]): a fluid particle is on it where n_i < β n⁰ and its
  // neighbourhood is one-sided (asymmetry > asymmetry_min), or n_i < beta_isolated n⁰, or the
  // asymmetry exceeds `asymmetry`. detect = false: a closed domain, no P = 0 particle.
  struct FreeSurface {
    bool detect = true;
    double beta = 0.97;
    double asymmetry = 0.2;             // |Σ (r_j − r_i) w_ij| / (n⁰ Δr_i)
    double asymmetry_min = 0.05;
    double beta_isolated = 0.8;
  } free_surface;

  // Collision model (Koshizuka, [fluid.collision]): pairs closer than distance_ratio·(Δr_i + Δr_j)/2
  // lose approach velocity; 0 = off.
  struct Collision {
    double distance_ratio = 0.5;
    double restitution = 0.2;
  } collision;

  // Time step limits (method.md §7, [fluid.time_step]): Δt = min(C_u Δr/|u|max, C_u sqrt(Δr/|g|),
  //   f λ/(2dν), f λ/(2dα), max_s).
  struct TimeStep {
    double courant = 0.2;
    double diffusion_factor = 0.5;
    double max_s = 1.0e-2;
  } time_step;

  int threads = 0;                    // OpenMP threads for the fluid loops; 0 = leave as is

  // Computing-point motion (method.md §1, §3 steps R and C). "ale": points next to the free
  // surface stay Lagrangian, the others are shifted from r^L by δr = −C Δr² G_i along the particle
  // concentration gradient (Xu et al. 2009, Lind et al. 2012), |δr| ≤ max_shift_ratio Δr.
  Motion motion = Motion::lagrangian;
  struct Ale {  // [fluid.ale]
    double shift_coefficient = 0.05;
    double max_shift_ratio = 0.2;
    ShiftScaling shift_scaling = ShiftScaling::step;
    WallExtension wall_extension = WallExtension::mirror;
    // Courant number of the convection phase, q = |u^a|Δt/Δr ≤ this (≤ 1: one upstream cell).
    double max_courant = 0.5;
    // Point insertion and merging (method.md §3 step R, fluid/src/ale/point_population.hpp): a
    // point whose widest neighbour gap exceeds insert_spacing_ratio Δr_t is split in two, two
    // points closer than merge_spacing_ratio Δr_t are merged, conserving mass, momentum and heat;
    // 0 = off.
    double insert_spacing_ratio = 1.9;  // 0 or in (√2, 4]
    double merge_spacing_ratio = 0.5;   // in [0, 1/√2)
  } ale;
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

}  // namespace boilcht::fluid

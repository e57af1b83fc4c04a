// Interface geometry for surface tension (seed eq. 14, method.md §4): the solver applies σκ as a
// ghost-fluid pressure jump across liquid–vapour pairs (fluid_solver_impl.hpp, capillary_jump),
// with κ from here. Stand-alone operator on a Cloud:
//   colour      C_i = 1 for liquid, 0 for vapour (fluid particles only; solids carry no colour),
//               optionally kernel-averaged
//   gradient    ∇C_i by the corrected gradient (operators.hpp), the operator of the pressure
//               gradient
//   band        particles with |∇C_i| Δr_i ≥ band_threshold (the interface layer, ~2 r_e thick)
//   normal      n̂_i = ∇C_i/|∇C_i| (points into the liquid)
//   adhesion    optional, Brackbill wall adhesion (method.md §4): on band particles of the first
//               row at a wall the normal is replaced by the one the contact angle prescribes (below),
//               before the curvature, so κ and the σκ jump see the contact angle
//   curvature   κ_i = −∇·n̂ by the corrected gradient over band neighbours (undefined where they
//               do not span the plane, min_conditioning), then a |∇C|-weighted kernel average
//               over the band (smoothing_passes times) that fills the undefined: a bubble has κ = −1/R, a
//               drop κ = +1/R (2-D), so P_vapour − P_liquid = −σκ across a resting interface
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "boilcht/fluid/particles.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

struct SurfaceTensionOptions {
  double band_threshold = 0.1;  // |∇C| Δr above which a particle belongs to the interface band
  int smoothing_passes = 2;     // |∇C|-weighted averages of κ over the band
  // Kernel averages of the colour before its gradient, C̃_i = Σ_j w_ij C_j / Σ_j w_ij (j = i
  // included); 0 = the sharp colour. A staircase interface on the lattice gives normals that
  // wobble at the particle scale, so −∇·n̂ carries O(1/Δr) noise; smoothing the colour first
  // removes most of it. Two passes (the solver's choice; cases/README.md, "Surface tension's
  // rules").
  int colour_smoothing_passes = 2;
  // κ_i is undefined where the band neighbours of i do not span the plane: the corrective matrix
  // of −∇·n̂, A = Σ_j w_ij r_ij r_ijᵀ/r_ij², has λ_min < min_conditioning · λ_max (a protruding
  // or detached particle whose band neighbours lie near one line). An undefined κ_i is no source
  // of the smoothing, whose first pass gives it the |∇C|-weighted average of its defined band
  // neighbours (0 when it has none, or without smoothing passes). Without the check a detached
  // particle read κΔr = 930 and the σκ jump shot a liquid particle into the bubble; 0.01 catches
  // such particles and leaves the contact angles as they were (cases/README.md, "Surface
  // tension's rules").
  double min_conditioning = 0.01;
};

// Brackbill, Kothe & Zemach (1992) wall adhesion, method.md §4. θ is the static contact angle
// measured through the liquid. With n_w the wall normal into the fluid and t_w the unit wall
// tangent pointing into the liquid (the tangential part of the particle's own n̂, which points
// into the liquid), the interface normal at the wall is
//   n̂ = t_w sin θ − n_w cos θ,
// Brackbill's n̂_w cos θ + t̂_w sin θ with his n̂_w directed into the wall. Check: θ = 90° gives
// n̂ = t_w (interface perpendicular to the wall); θ → 0 gives n̂ = −n_w (liquid under the vapour,
// complete wetting). It is imposed on band particles closer than thickness_ratio Δr_i to the wall
// surface (the first fluid row, centred Δr/2 from it); n_w is the kernel-weighted mean normal of
// the wall-layer neighbours within r_e (corner particles carry none). Where n̂ has no tangential
// part t_w is undefined and the normal is kept.
// One row and not all of r_e (method.md's wording, two rows at r_e = 2.1 Δr): two rows kept a
// kink in the interface at the wall.
// θ holds at the contact line, but the first row is centred a height d ≈ Δr/2 above it: there the
// interface normal has already turned by κ ℓ, ℓ = d / sin θ the arc up to that height, so the
// imposed normal is the wall's turned by κ ℓ (κ of the last step, `curvature`; none at the first
// step); the wall's own normal there read as a wetting bias (cases/README.md, "Surface tension's
// rules"; tests/fluid/test_contact_angle.cpp).
struct WallAdhesion {
  double contact_angle_rad = 0.0;              // θ in (0, π)
  std::span<const double> normal_x, normal_y;  // wall normal into the fluid, on solid particles
  std::span<const double> depth;               // distance of a solid particle behind the wall surface
  double thickness_ratio = 1.0;                // imposed where the distance from the wall < this · Δr_i
  std::span<const double> curvature;           // κ of the last step (empty: none)
};

// Per-particle interface geometry, length N (0 off the band).
struct InterfaceGeometry {
  std::vector<double> colour_grad_x, colour_grad_y;  // ∇C, 1/m
  std::vector<double> normal_x, normal_y;             // n̂ (after wall adhesion), on the band
  std::vector<double> curvature;                      // κ, 1/m
  std::vector<std::uint8_t> band;                     // 1 on the interface band
  std::vector<std::uint8_t> curvature_defined;        // 1 where κ was computed (min_conditioning)
  std::vector<double> colour, scratch;                 // (smoothed) colour; work array
};

// Colour gradient, band, normal and curvature over the fluid particles (kind == fluid) of the
// cloud. `ratio` is r_e/Δr of the gradient (the number-density radius of the solver).
void interface_geometry(const Cloud& cloud, double ratio, std::span<const Phase> phase,
                        std::span<const Kind> kind, const SurfaceTensionOptions& options,
                        InterfaceGeometry& out);
// The same with the wall-adhesion condition on the normals near walls (kind == wall particles).
void interface_geometry(const Cloud& cloud, double ratio, std::span<const Phase> phase,
                        std::span<const Kind> kind, const SurfaceTensionOptions& options,
                        const WallAdhesion& adhesion, InterfaceGeometry& out);

// Capillary time-step limit (Brackbill et al. 1992, method.md §7):
//   Δt ≤ sqrt((ρ_l + ρ_v) Δr³ / (4π σ)).
double capillary_time_step(double liquid_density_kg_m3, double vapour_density_kg_m3,
                           double spacing_m, double sigma_N_m);

}  // namespace boilcht::fluid

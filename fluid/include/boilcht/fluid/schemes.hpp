// The fluid's scheme choices: one enum each, with its scene names defined here once. The scene
// loader reads a name through choices(E{}) and the solver only ever sees the enum; the meaning of
// each value is documented in cases/README.md under its scene key.
#pragma once

#include <array>
#include <string_view>

namespace boilcht::fluid {

template <class E>
struct NamedChoice {
  std::string_view name;
  E value;
};

// Kernel of the γ source's number density (fluid.source_kernel): the seed's eq. 5, or Wendland's
// positive-definite C² function.
enum class KernelType { seed, wendland };
// Initial particle spacing (fluid.spacing.kind) and the side of its finest row (fluid.spacing.wall).
enum class SpacingLayout { uniform, graded };
enum class GradedFrom { bottom, top };
// Laplacian normalisation 2d/(λn): the lattice n⁰, λ⁰ or the particle's own (seed eq. 10).
enum class LaplacianNormalisation { reference, local };
// Two-phase viscous term: ⟨∇·(μ∇u)⟩ alone, or with (∇u)ᵀ·∇μ on interface particles.
enum class ViscousStress { laplacian, full };
// Linear solver of the pressure equation: Hypre PCG–BoomerAMG, or CHOLMOD (exact, for tests).
enum class PressureSolver { amg_cg, cholmod };
// Wall rows of the pressure equation: fluid + wall neighbours only, or hydrostatic dummy ghosts.
enum class WallPressure { truncated, neumann };
// Pair weights of the pressure Laplacian: pair average, or area-weighted (conservative).
enum class PressureLaplacian { pair_average, conservative };
// First-moment correction of the pressure Laplacian with the hydrostatic gradient.
enum class FirstMoment { none, hydrostatic };
// What the γ source measures the compression on: the number density n* (seed eq. 7, with
// re_source_density and source_kernel), or the divergence potential of kernel.hpp, which answers
// a displacement as the divergence does.
enum class SourceDensity { number_density, divergence_potential };
// Pressure level of a closed domain: free, or the sources made mean-free.
enum class Compatibility { none, mean_free };
// Computing-point motion (method.md §1): u^c = u, u^c = 0, or shifted from r^L.
enum class Motion { lagrangian, eulerian, ale };
// Strength of the ALE shift: per step, or scaled by the flow (U_max Δt).
enum class ShiftScaling { step, flow };
// Velocity of wall and dummy particles in the convection phase: the wall's own image, or the
// tangential component extended evenly.
enum class WallExtension { mirror, slip };
// Vapour properties ([fluid.vapour] properties): the scene's constants (saturated steam unless
// given), or each vapour particle's k, c_p, μ and ρ at its temperature from the IAPWS steam table.
enum class VapourProperties { constant, iapws };

constexpr auto choices(KernelType) {
  return std::array{NamedChoice<KernelType>{"seed", KernelType::seed}, NamedChoice<KernelType>{"wendland", KernelType::wendland}};
}
constexpr auto choices(SpacingLayout) {
  return std::array{NamedChoice<SpacingLayout>{"uniform", SpacingLayout::uniform},
                    NamedChoice<SpacingLayout>{"graded", SpacingLayout::graded}};
}
constexpr auto choices(GradedFrom) {
  return std::array{NamedChoice<GradedFrom>{"bottom", GradedFrom::bottom}, NamedChoice<GradedFrom>{"top", GradedFrom::top}};
}
constexpr auto choices(LaplacianNormalisation) {
  return std::array{NamedChoice<LaplacianNormalisation>{"reference", LaplacianNormalisation::reference},
                    NamedChoice<LaplacianNormalisation>{"local", LaplacianNormalisation::local}};
}
constexpr auto choices(ViscousStress) {
  return std::array{NamedChoice<ViscousStress>{"laplacian", ViscousStress::laplacian},
                    NamedChoice<ViscousStress>{"full", ViscousStress::full}};
}
constexpr auto choices(PressureSolver) {
  return std::array{NamedChoice<PressureSolver>{"amg_cg", PressureSolver::amg_cg},
                    NamedChoice<PressureSolver>{"cholmod", PressureSolver::cholmod}};
}
constexpr auto choices(WallPressure) {
  return std::array{NamedChoice<WallPressure>{"truncated", WallPressure::truncated},
                    NamedChoice<WallPressure>{"neumann", WallPressure::neumann}};
}
constexpr auto choices(PressureLaplacian) {
  return std::array{NamedChoice<PressureLaplacian>{"pair_average", PressureLaplacian::pair_average},
                    NamedChoice<PressureLaplacian>{"conservative", PressureLaplacian::conservative}};
}
constexpr auto choices(SourceDensity) {
  return std::array{NamedChoice<SourceDensity>{"number_density", SourceDensity::number_density},
                    NamedChoice<SourceDensity>{"divergence_potential", SourceDensity::divergence_potential}};
}
constexpr auto choices(FirstMoment) {
  return std::array{NamedChoice<FirstMoment>{"none", FirstMoment::none},
                    NamedChoice<FirstMoment>{"hydrostatic", FirstMoment::hydrostatic}};
}
constexpr auto choices(Compatibility) {
  return std::array{NamedChoice<Compatibility>{"none", Compatibility::none},
                    NamedChoice<Compatibility>{"mean_free", Compatibility::mean_free}};
}
constexpr auto choices(Motion) {
  return std::array{NamedChoice<Motion>{"lagrangian", Motion::lagrangian}, NamedChoice<Motion>{"eulerian", Motion::eulerian},
                    NamedChoice<Motion>{"ale", Motion::ale}};
}
constexpr auto choices(ShiftScaling) {
  return std::array{NamedChoice<ShiftScaling>{"step", ShiftScaling::step}, NamedChoice<ShiftScaling>{"flow", ShiftScaling::flow}};
}
constexpr auto choices(WallExtension) {
  return std::array{NamedChoice<WallExtension>{"mirror", WallExtension::mirror},
                    NamedChoice<WallExtension>{"slip", WallExtension::slip}};
}
constexpr auto choices(VapourProperties) {
  return std::array{NamedChoice<VapourProperties>{"constant", VapourProperties::constant},
                    NamedChoice<VapourProperties>{"iapws", VapourProperties::iapws}};
}

// The scene name of a choice.
template <class E>
constexpr std::string_view name_of(E value) {
  for (const auto& c : choices(E{}))
    if (c.value == value) return c.name;
  return {};
}

}  // namespace boilcht::fluid

// The stop of a phase-change run whose balances drift ([phase-change] item 8): phase change
// conserves mass to round-off and energy (sensible + latent) to far below 1e-6 of its scale
// (about 1e-11 in every phase-change scene and test, cases/README.md), so a drift past these
// bounds is a defect to stop at, not a result.
#pragma once

#include <optional>
#include <string>

namespace boilcht {

inline constexpr double kPhaseChangeMassTolerance = 1e-9;
inline constexpr double kPhaseChangeEnergyTolerance = 1e-6;

// The failure message for the step ending at t_s, or nothing while both balances hold (a NaN
// balance fails).
std::optional<std::string> phase_change_balance_failure(double mass_balance_rel, double energy_balance_rel,
                                                        double t_s);

}  // namespace boilcht

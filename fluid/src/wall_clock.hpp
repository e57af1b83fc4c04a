// Wall-clock seconds for the step's time split (StepStats): one clock for the solver and its phases.
#pragma once

#include <chrono>

namespace boilcht::fluid {

inline double wall_clock_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace boilcht::fluid

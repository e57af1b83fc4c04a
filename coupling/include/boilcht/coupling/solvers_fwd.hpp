// The two region solvers the coupling drives, declared without their headers.
#pragma once

namespace boilcht::heater {
class HeaterSolver;
}
namespace boilcht::fluid {
class FluidSolver;
}

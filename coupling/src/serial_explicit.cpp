// serial-explicit: one Dirichlet–Neumann pair per window, the wall temperature taken at the
// window's start. Cheap; conditionally stable when the heater's capacity is small against the
// fluid's (tests/coupling shows where it fails).
#include "schemes.hpp"

#include <boilcht/heater/heater.hpp>

#include "window_pair.hpp"

namespace boilcht::coupling {

WindowReport SerialExplicit::advance(double t_end_s) {
  return fluid_then_heater(heater_.top_face_temperature(), t_end_s, heater_, fluid_, exchanger_);
}

}  // namespace boilcht::coupling

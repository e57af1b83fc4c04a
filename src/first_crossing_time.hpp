// The time inside one advance at which a condition on the heater first holds, by bisection over
// re-runs from the checkpoint at the advance's start: for events (boiling onset, CHF, film) and
// limits (melting) that the summary and the failure message must date more finely than the
// output interval.
#pragma once

#include <boilcht/heater/heater.hpp>

#include <functional>

namespace boilcht {

// `reached` holds at t_end but not at start.time_s. Returns the earliest time found (within
// kCrossingTolerance of the interval) and leaves the heater there.
double first_crossing_time(heater::HeaterSolver& heater, const heater::HeaterCheckpoint& start, double t_end,
                           const std::function<bool()>& reached);

}  // namespace boilcht

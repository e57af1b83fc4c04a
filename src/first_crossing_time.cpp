#include "first_crossing_time.hpp"

namespace boilcht {

namespace {
// Fraction of the advance the crossing time is located to (17 halvings).
constexpr double kCrossingTolerance = 1e-5;
}  // namespace

double first_crossing_time(heater::HeaterSolver& heater, const heater::HeaterCheckpoint& start, double t_end,
                           const std::function<bool()>& reached) {
  // Each re-run starts from the latest time known not to have reached it: about twice the
  // advance's work in all, however many halvings.
  heater::HeaterCheckpoint below = start;
  double hi = t_end;
  const double tolerance = kCrossingTolerance * (t_end - start.time_s);
  while (hi - below.time_s > tolerance) {
    const double mid = 0.5 * (below.time_s + hi);
    heater.restore(below);
    heater.advance_to(mid);
    if (reached()) {
      hi = mid;
    } else {
      below = heater.checkpoint();
    }
  }
  heater.restore(below);
  heater.advance_to(hi);
  return hi;
}

}  // namespace boilcht

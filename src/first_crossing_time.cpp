#include "first_crossing_time.hpp"

namespace boilcht {

namespace {
// Fraction of the advance the crossing time is located to (17 halvings).
constexpr double kCrossingTolerance = 1e-5;
}  // namespace

double first_crossing_time(heater::HeaterSolver& heater, const heater::HeaterCheckpoint& start, double t_end,
                           const std::function<bool()>& reached) {
  double lo = start.time_s, hi = t_end;
  const double tolerance = kCrossingTolerance * (t_end - start.time_s);
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    heater.restore(start);
    heater.advance_to(mid);
    (reached() ? hi : lo) = mid;
  }
  heater.restore(start);
  heater.advance_to(hi);
  return hi;
}

}  // namespace boilcht

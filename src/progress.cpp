#include "progress.hpp"

#include <fmt/format.h>

#include <cstdio>

#include <unistd.h>

namespace boilcht {

Progress::Progress(double end_time_s, bool quiet)
    : active_(!quiet && ::isatty(STDERR_FILENO) == 1),
      end_time_s_(end_time_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double time_s, long step, double dt_s, const std::function<std::string()>& physics) {
  if (!active_) return;
  // A few updates a second are enough to read; more would slow short steps down.
  if (printed_ && std::chrono::steady_clock::now() - last_print_ < std::chrono::milliseconds(200)) return;
  print(time_s, step, dt_s, physics);
}

void Progress::print(double time_s, long step, double dt_s, const std::function<std::string()>& physics) {
  const auto now = std::chrono::steady_clock::now();
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = end_time_s_ > 0.0 ? time_s / end_time_s_ : 1.0;
  // The first windows carry the set-up (neighbour lists, solver hierarchies): an ETA from them
  // alone overstates the run several times, so none is shown before 2 % or 2 s.
  const std::string eta = fraction >= 1.0                     ? "done"
                          : fraction > 0.02 || elapsed > 2.0 ? fmt::format("ETA {:.1f} s", elapsed * (1.0 - fraction) / fraction)
                                                              : "ETA ...";
  fmt::print(stderr, "\r  t = {:.6e} s ({:5.1f}%)  step {}  dt = {:.3e} s  {}  {}   ", time_s, 100.0 * fraction, step,
             dt_s, physics ? physics() : std::string(), eta);
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish(double time_s, long step, double dt_s, const std::function<std::string()>& physics) {
  if (!active_) return;
  print(time_s, step, dt_s, physics);
  finish();
}

void Progress::finish() {
  if (active_ && printed_) {
    fmt::print(stderr, "\n");
    printed_ = false;
  }
}

}  // namespace boilcht

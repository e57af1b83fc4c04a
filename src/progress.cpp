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

void Progress::update(double time_s, long step, double dt_s) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  // A few updates a second are enough to read; more would slow short steps down.
  if (printed_ && now - last_print_ < std::chrono::milliseconds(200)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = end_time_s_ > 0.0 ? time_s / end_time_s_ : 1.0;
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  fmt::print(stderr, "\r  t = {:.6e} s ({:5.1f}%)  step {}  dt = {:.3e} s  ETA {:.1f} s   ", time_s,
             100.0 * fraction, step, dt_s, eta);
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (active_ && printed_) {
    fmt::print(stderr, "\n");
    printed_ = false;
  }
}

}  // namespace boilcht

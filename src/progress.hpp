// Progress on a terminal only: simulated time, step, dt and ETA on one rewritten line of stderr.
// Silent when stderr is not a terminal or --quiet was given (interface.md).
#pragma once

#include <chrono>

namespace boilcht {

class Progress {
 public:
  Progress(double end_time_s, bool quiet);
  ~Progress();
  void update(double time_s, long step, double dt_s);
  void finish();

 private:
  bool active_;
  double end_time_s_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  bool printed_ = false;
};

}  // namespace boilcht

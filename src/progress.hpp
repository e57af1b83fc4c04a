// Progress on a terminal only: simulated time, step, dt, ETA and what the scene is about (its
// physics line) on one rewritten line of stderr. Silent when stderr is not a terminal or --quiet
// was given (interface.md).
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace boilcht {

class Progress {
 public:
  Progress(double end_time_s, bool quiet);
  ~Progress();
  // physics() is called only when the line is printed (a few times a second).
  void update(double time_s, long step, double dt_s, const std::function<std::string()>& physics);
  // The last line, always printed (at 100 % when the run reached its end), then a newline.
  void finish(double time_s, long step, double dt_s, const std::function<std::string()>& physics);
  void finish();  // a newline only (a failed run)

 private:
  void print(double time_s, long step, double dt_s, const std::function<std::string()>& physics);
  bool active_;
  double end_time_s_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  bool printed_ = false;
};

}  // namespace boilcht

// SIGINT / SIGTERM as a request to stop: the run finishes its step, writes what is due and exits
// 128 + signal. A second signal ends the process at once (the outputs stay valid: every file is
// replaced atomically).
#pragma once

#include <signal.h>

namespace boilcht {

class StopSignal {
 public:
  // Installs the handlers for the life of the object and restores the previous ones after.
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  // The signal received (SIGINT or SIGTERM), or 0.
  int received() const;

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

}  // namespace boilcht

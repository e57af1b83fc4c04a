#include "stop_signal.hpp"

#include <csignal>

namespace boilcht {

namespace {

// A signal handler can only reach state through a static object of this type (C++ [support.signal]);
// it is the one place where the run's state is global, and StopSignal is its only user.
volatile std::sig_atomic_t received_signal = 0;

extern "C" void on_stop_signal(int signal) {
  if (received_signal != 0) {
    // Second signal: stop now, as if there were no handler.
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  received_signal = signal;
}

}  // namespace

StopSignal::StopSignal() {
  received_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // file writes and waits are resumed, not failed with EINTR
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopSignal::~StopSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int StopSignal::received() const { return received_signal; }

}  // namespace boilcht

// The two failures a user must be able to tell apart by exit status (interface.md):
// InputError -> exit 2 (bad scene, option or file, before any computation);
// RunFailure -> exit 3 (a solver failed or the run diverged; outputs so far stay valid).
#pragma once

#include <stdexcept>
#include <string>

namespace boilcht {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum ExitCode : int { exit_ok = 0, exit_other = 1, exit_input = 2, exit_failure = 3 };

}  // namespace boilcht

// run.log: what was run, solver statistics and timings; rewritten atomically on each flush.
#pragma once

#include <boilcht/heater/heater.hpp>

#include <filesystem>
#include <string>

namespace boilcht {

// CPU seconds (user + system, every thread) this process has used so far.
double process_cpu_s();

class RunLog {
 public:
  explicit RunLog(std::filesystem::path file) : file_(std::move(file)) {}
  void line(const std::string& text) { text_ += text + "\n"; }
  void resume(const std::string& previous) { text_ = previous; }
  void statistics(const heater::SolverStatistics& s);
  void flush();

 private:
  std::filesystem::path file_;
  std::string text_;
};

}  // namespace boilcht

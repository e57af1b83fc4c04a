// Runs the boilcht executable as a user would and captures its exit status and messages.
#pragma once

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

namespace boilcht::testing {

struct CommandResult {
  int status = -1;
  std::string output;   // stdout and stderr
};

// Any shell command line, its stdout and stderr captured.
inline CommandResult run_command(const std::string& command_line) {
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() / fmt::format("boilcht_cli_{}.log", ::getpid());
  const std::string command = fmt::format("{} > '{}' 2>&1 < /dev/null", command_line, log.string());
  const int raw = std::system(command.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  r.output = s.str();
  std::filesystem::remove(log);
  return r;
}

// timeout_s > 0: killed (SIGKILL, status 137) after that many seconds.
inline CommandResult run_boilcht(const std::string& arguments, int timeout_s = 0) {
  const std::string limit = timeout_s > 0 ? fmt::format("timeout -s KILL {} ", timeout_s) : std::string();
  return run_command(fmt::format("{}'{}' {}", limit, BOILCHT_EXE, arguments));
}

// boilcht started as a child that the test can signal (output to /dev/null); returns its pid.
inline pid_t spawn_boilcht(std::vector<std::string> arguments) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::string exe = BOILCHT_EXE;
    std::vector<char*> argv = {exe.data()};
    for (auto& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(BOILCHT_EXE, argv.data());
    ::_exit(127);
  }
  return pid;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh empty folder for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("boilcht_{}_{}", name, ::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

// The stems of every scene in cases/, sorted.
inline std::vector<std::string> shipped_scenes() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(CASES_DIR))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// One bad `--set` on a shipped scene: `check` and `run` must both exit 2 with every expected
// fragment in the message, and the run must not even create its output folder.
struct BadSet {
  std::string name;
  std::string set;
  std::vector<std::string> expected;   // fragments the message must contain
};

inline void expect_rejected(const std::string& scene_file, const BadSet& c) {
  const auto out = scratch_dir("badset_" + c.name) / "out";
  for (const std::string verb : {"check", "run"}) {
    const auto r = run_boilcht(fmt::format("{} '{}' --set '{}'{}", verb, scene_file, c.set,
                                           verb == std::string("run") ? " --out '" + out.string() + "'" : ""));
    EXPECT_EQ(r.status, 2) << verb << ": " << r.output;
    for (const auto& fragment : c.expected) {
      EXPECT_NE(r.output.find(fragment), std::string::npos) << verb << ": lacks '" << fragment << "':\n" << r.output;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << "the run started";
}

}  // namespace boilcht::testing

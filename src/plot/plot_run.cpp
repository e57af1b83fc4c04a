#include "plot/plot_run.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "errors.hpp"
#include "plot/plot_script.hpp"

namespace boilcht {

namespace {

constexpr const char* python = "/usr/bin/python3";

}  // namespace

int plot_run(const std::filesystem::path& run_dir) {
  if (!std::filesystem::is_regular_file(run_dir / "timeseries.csv")) {
    throw InputError(fmt::format("{}: no timeseries.csv here: give the output folder of a run", run_dir.string()));
  }
  if (::access(python, X_OK) != 0) {
    throw RunFailure(fmt::format("{} is missing: plotting needs Python 3 with matplotlib (Debian: apt-get install "
                                 "python3-matplotlib)", python));
  }
  char name[] = "/tmp/boilcht_plot_XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0) throw RunFailure("cannot create a temporary file for the plotting script");
  ::close(fd);
  std::ofstream(name) << plot_script;
  const std::string dir = run_dir.string();
  const pid_t child = ::fork();
  if (child == 0) {
    ::execl(python, python, name, dir.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = -1;
  if (child > 0) ::waitpid(child, &status, 0);
  std::remove(name);
  if (child < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw RunFailure(fmt::format("plotting {} failed (the messages above say why)", dir));
  }
  return 0;
}

}  // namespace boilcht

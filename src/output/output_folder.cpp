#include "output_folder.hpp"

#include <fmt/format.h>

#include <array>
#include <string>

#include "errors.hpp"

namespace boilcht::output {

namespace {

// Everything a run or `boilcht plot` writes into its folder (interface.md, Outputs).
constexpr std::array<const char*, 9> run_outputs = {"scene.resolved.toml", "run.log",   "timeseries.csv",
                                                    "summary.json",        "heater.pvd", "fluid.pvd",
                                                    "heater",              "fluid",      "plots"};

}  // namespace

void prepare_output_folder(const std::filesystem::path& dir, bool overwrite) {
  std::string found;
  for (const char* name : run_outputs) {
    std::error_code ec;
    if (std::filesystem::exists(dir / name, ec)) found += (found.empty() ? "" : ", ") + std::string(name);
  }
  if (found.empty()) return;
  if (!overwrite) {
    throw InputError(fmt::format("{}: holds an earlier run ({}); give another --out, or --overwrite to clear it first",
                                 dir.string(), found));
  }
  for (const char* name : run_outputs) {
    std::error_code ec;
    std::filesystem::remove_all(dir / name, ec);
    if (ec) throw InputError(fmt::format("{}: --overwrite cannot remove {} ({})", dir.string(), name, ec.message()));
  }
}

}  // namespace boilcht::output

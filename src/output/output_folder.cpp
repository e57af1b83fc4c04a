#include "output_folder.hpp"

#include <fmt/format.h>

#include <array>
#include <string>

#include "errors.hpp"

namespace boilcht::output {

namespace {

// Everything a run or `boilcht plot` writes into its folder (interface.md, Outputs), and whether
// it is a folder. An entry of the other type is no earlier output (it is refused by the run's own
// check of blocked outputs, and never removed here).
struct RunOutput {
  const char* name;
  bool folder;
};
constexpr std::array<RunOutput, 10> run_outputs = {{{"scene.resolved.toml", false},
                                                    {"run.log", false},
                                                    {"timeseries.csv", false},
                                                    {"summary.json", false},
                                                    {"heater.pvd", false},
                                                    {"fluid.pvd", false},
                                                    {"checkpoint.bin", false},
                                                    {"heater", true},
                                                    {"fluid", true},
                                                    {"plots", true}}};

bool earlier_output(const std::filesystem::path& path, bool folder) {
  std::error_code ec;
  return folder ? std::filesystem::is_directory(path, ec) : std::filesystem::is_regular_file(path, ec);
}

}  // namespace

void prepare_output_folder(const std::filesystem::path& dir, bool overwrite) {
  std::string found;
  for (const RunOutput& o : run_outputs)
    if (earlier_output(dir / o.name, o.folder)) found += (found.empty() ? "" : ", ") + std::string(o.name);
  if (found.empty()) return;
  if (!overwrite) {
    throw InputError(fmt::format("{}: holds an earlier run ({}); give another --out, or --overwrite to clear it first",
                                 dir.string(), found));
  }
  for (const RunOutput& o : run_outputs) {
    if (!earlier_output(dir / o.name, o.folder)) continue;
    std::error_code ec;
    std::filesystem::remove_all(dir / o.name, ec);
    if (ec) throw InputError(fmt::format("{}: --overwrite cannot remove {} ({})", dir.string(), o.name, ec.message()));
  }
}

}  // namespace boilcht::output

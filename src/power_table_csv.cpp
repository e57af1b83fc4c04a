// The tabulated power pulse: a two-column CSV, checked row by row so that a user is told the
// line of the first bad value rather than meeting it later as a strange temperature.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "csv_text.hpp"
#include "errors.hpp"
#include "scene.hpp"

namespace boilcht {

void read_power_table(const std::filesystem::path& file, std::vector<double>& time_s,
                      std::vector<double>& power_density_W_m3) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: power table not found or unreadable", file.string()));
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  time_s.clear();
  power_density_W_m3.clear();
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      if (t != "time_s,power_density_W_m3") {
        throw InputError(fmt::format("{}:{}: header must be 'time_s,power_density_W_m3' (got '{}')",
                                     file.string(), line_no, t));
      }
      continue;
    }
    std::stringstream row(t);
    std::string a, b, extra;
    double tv = 0.0, qv = 0.0;
    if (!std::getline(row, a, ',') || !std::getline(row, b, ',') || std::getline(row, extra, ',') ||
        !parse_number(a, tv) || !parse_number(b, qv)) {
      throw InputError(fmt::format("{}:{}: expected two numbers 'time_s,power_density_W_m3' (got '{}')",
                                   file.string(), line_no, t));
    }
    if (!time_s.empty() && !(tv > time_s.back())) {
      throw InputError(fmt::format("{}:{}: time_s must increase strictly ({} after {})", file.string(),
                                   line_no, tv, time_s.back()));
    }
    if (qv < 0.0) {
      throw InputError(fmt::format("{}:{}: power_density_W_m3 must be >= 0 (got {})", file.string(), line_no, qv));
    }
    time_s.push_back(tv);
    power_density_W_m3.push_back(qv);
  }
  if (time_s.size() < 2) {
    throw InputError(fmt::format("{}: a power table needs at least two rows", file.string()));
  }
}

}  // namespace boilcht

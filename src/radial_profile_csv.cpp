// A radial profile about a circular block's centre: radius_m,temperature_K and optionally
// radial_velocity_m_s, checked row by row so that a user is told the line of the first bad value.
#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "csv_text.hpp"
#include "errors.hpp"
#include "scene.hpp"

namespace boilcht {

void read_radial_profile(const std::filesystem::path& file, fluid::FluidBlock::RadialProfile& profile) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: radial profile not found or unreadable", file.string()));
  const std::string two = "radius_m,temperature_K", three = two + ",radial_velocity_m_s";
  profile = {};
  std::string line;
  int line_no = 0;
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (columns == 0) {
      if (t != two && t != three)
        throw InputError(fmt::format("{}:{}: header must be '{}' or '{}' (got '{}')", file.string(), line_no, two,
                                     three, t));
      columns = t == two ? 2 : 3;
      continue;
    }
    std::stringstream row(t);
    std::string cell;
    double v[3] = {0.0, 0.0, 0.0};
    std::size_t n = 0;
    while (std::getline(row, cell, ',')) {
      if (n == columns || !parse_number(cell, v[n])) {
        n = columns + 1;
        break;
      }
      ++n;
    }
    if (n != columns)
      throw InputError(fmt::format("{}:{}: expected {} numbers '{}' (got '{}')", file.string(), line_no, columns,
                                   columns == 2 ? two : three, t));
    if (v[0] < 0.0 || (!profile.radius_m.empty() && !(v[0] > profile.radius_m.back())))
      throw InputError(fmt::format("{}:{}: radius_m must be >= 0 and rise strictly (got {})", file.string(), line_no,
                                   v[0]));
    if (!(v[1] > 0.0))
      throw InputError(fmt::format("{}:{}: temperature_K must be > 0 (got {})", file.string(), line_no, v[1]));
    profile.radius_m.push_back(v[0]);
    profile.temperature_K.push_back(v[1]);
    if (columns == 3) profile.radial_velocity_m_s.push_back(v[2]);
  }
  if (profile.radius_m.size() < 2)
    throw InputError(fmt::format("{}: a radial profile needs at least two rows", file.string()));
}

}  // namespace boilcht

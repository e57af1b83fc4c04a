// Test support: timeseries.csv read back by column name (header row of quantity_unit names).
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace boilcht::testing {

struct TimeseriesTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] != name) continue;
      std::vector<double> out;
      for (const auto& r : rows) out.push_back(r.at(k));
      return out;
    }
    throw std::out_of_range("no column " + name);
  }
};

inline TimeseriesTable read_timeseries(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  TimeseriesTable t;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(s, cell, ',')) {
      if (header) {
        t.names.push_back(cell);
      } else {
        row.push_back(std::stod(cell));
      }
    }
    if (!header) t.rows.push_back(row);
    header = false;
  }
  return t;
}

}  // namespace boilcht::testing

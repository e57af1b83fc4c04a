// Test support: timeseries.csv read back by column name (header row of quantity_unit names).
#pragma once

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace boilcht::testing {

struct TimeseriesTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;         // numbers; NaN in a text column
  std::vector<std::vector<std::string>> cells;   // every cell as written
  std::vector<std::string> text_column(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] != name) continue;
      std::vector<std::string> out;
      for (const auto& r : cells) out.push_back(r.at(k));
      return out;
    }
    throw std::out_of_range("no column " + name);
  }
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
    std::vector<std::string> cells;
    while (std::getline(s, cell, ',')) {
      if (header) {
        t.names.push_back(cell);
      } else {
        // A cell that does not start with a number is text (boiling_mode); "nan"/"inf" are numbers.
        std::size_t used = 0;
        double v = std::numeric_limits<double>::quiet_NaN();
        try {
          v = std::stod(cell, &used);
        } catch (const std::invalid_argument&) {
          used = 0;
        }
        row.push_back(used == cell.size() ? v : std::numeric_limits<double>::quiet_NaN());
        cells.push_back(cell);
      }
    }
    if (!header) {
      t.rows.push_back(row);
      t.cells.push_back(cells);
    }
    header = false;
  }
  return t;
}

}  // namespace boilcht::testing

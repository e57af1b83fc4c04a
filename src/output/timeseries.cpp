#include "timeseries.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"

namespace boilcht::output {

Timeseries::Timeseries(std::filesystem::path file, std::vector<std::string> columns,
                       std::vector<std::string> text_columns)
    : file_(std::move(file)), columns_(std::move(columns)), text_columns_(text_columns.size()) {
  columns_.insert(columns_.end(), text_columns.begin(), text_columns.end());
  text_ = fmt::format("{}\n", fmt::join(columns_, ","));
}

void Timeseries::resume(std::size_t rows) {
  std::ifstream in(file_, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string old = s.str();
  if (old.compare(0, text_.size(), text_) != 0) {
    throw std::invalid_argument(fmt::format("{}: missing, or its columns are not this scene's", file_.string()));
  }
  std::size_t end = text_.size();
  for (std::size_t k = 0; k < rows; ++k) {
    const auto newline = old.find('\n', end);
    if (newline == std::string::npos) {
      throw std::invalid_argument(fmt::format("{}: holds {} rows, the checkpoint needs {}", file_.string(), k, rows));
    }
    end = newline + 1;
  }
  text_ = old.substr(0, end);
}

std::vector<double> Timeseries::column(const std::string& name) const {
  const auto at = std::find(columns_.begin(), columns_.end(), name);
  if (at == columns_.end() || at - columns_.begin() >= static_cast<long>(columns_.size() - text_columns_))
    throw std::invalid_argument(fmt::format("{}: no numeric column {}", file_.string(), name));
  const auto index = static_cast<std::size_t>(at - columns_.begin());
  std::vector<double> values;
  std::istringstream rows(text_.substr(text_.find('\n') + 1));
  for (std::string line; std::getline(rows, line);) {
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t k = 0; k <= index; ++k) std::getline(cells, cell, ',');
    values.push_back(std::strtod(cell.c_str(), nullptr));
  }
  return values;
}

void Timeseries::append(const std::vector<double>& row, const std::vector<std::string>& text) {
  if (row.size() + text_columns_ != columns_.size() || text.size() != text_columns_) {
    throw std::logic_error(fmt::format("timeseries row has {} values and {} texts for {} columns", row.size(),
                                       text.size(), columns_.size()));
  }
  for (std::size_t k = 0; k < row.size(); ++k) {
    text_ += fmt::format("{}{:.12g}", k ? "," : "", row[k]);
  }
  for (const std::string& t : text) text_ += "," + t;
  text_ += '\n';
  write_file_atomically(file_, text_);
}

}  // namespace boilcht::output

#include "timeseries.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "atomic_file.hpp"

namespace boilcht::output {

Timeseries::Timeseries(std::filesystem::path file, std::vector<std::string> columns,
                       std::vector<std::string> text_columns)
    : file_(std::move(file)), columns_(std::move(columns)), text_columns_(text_columns.size()) {
  columns_.insert(columns_.end(), text_columns.begin(), text_columns.end());
  text_ = fmt::format("{}\n", fmt::join(columns_, ","));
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

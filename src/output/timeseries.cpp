#include "timeseries.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "atomic_file.hpp"

namespace boilcht::output {

Timeseries::Timeseries(std::filesystem::path file, std::vector<std::string> columns)
    : file_(std::move(file)), columns_(std::move(columns)) {
  text_ = fmt::format("{}\n", fmt::join(columns_, ","));
}

void Timeseries::append(const std::vector<double>& row) {
  if (row.size() != columns_.size()) {
    throw std::logic_error(fmt::format("timeseries row has {} values for {} columns", row.size(), columns_.size()));
  }
  for (std::size_t k = 0; k < row.size(); ++k) {
    text_ += fmt::format("{}{:.12g}", k ? "," : "", row[k]);
  }
  text_ += '\n';
  write_file_atomically(file_, text_);
}

}  // namespace boilcht::output

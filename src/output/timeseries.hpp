// timeseries.csv: one header row of quantity_unit names and one row per output time.
// The whole file is rewritten atomically at each row (it is small), so a failed run keeps
// every complete row before the failure. Text columns (a regime's name) follow the numbers.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace boilcht::output {

class Timeseries {
 public:
  Timeseries(std::filesystem::path file, std::vector<std::string> columns,
             std::vector<std::string> text_columns = {});
  // throws std::logic_error on a width mismatch
  void append(const std::vector<double>& row, const std::vector<std::string>& text = {});
  // Restart: keeps the header and the first `rows` rows of the file a stopped run wrote (its rows
  // are the uninterrupted run's, character for character). Throws std::invalid_argument.
  void resume(std::size_t rows);
  // The rows written so far (a restart's included) of one numeric column; std::invalid_argument
  // when the file has no such column.
  std::vector<double> column(const std::string& name) const;

 private:
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::size_t text_columns_ = 0;
  std::string text_;
};

}  // namespace boilcht::output

// The text of one CSV cell: blanks trimmed, a number parsed whole (trailing text or a non-finite
// value is no number), shared by the scene's CSV readers.
#pragma once

#include <cmath>
#include <cstddef>
#include <exception>
#include <string>

namespace boilcht {

inline std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

inline bool parse_number(const std::string& text, double& value) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  std::size_t used = 0;
  try {
    value = std::stod(t, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == t.size() && std::isfinite(value);
}

}  // namespace boilcht

// Interval::text(), for the messages of validate() and the scene loader.
#include "boilcht/fluid/config_limits.hpp"

#include <fmt/format.h>

namespace boilcht::fluid {

std::string Interval::text() const {
  if (std::isinf(max)) return fmt::format("{} {}", min_open ? ">" : ">=", min);
  return fmt::format("{}{}, {}{}", min_open ? "(" : "[", min, max, max_open ? ")" : "]");
}

}  // namespace boilcht::fluid

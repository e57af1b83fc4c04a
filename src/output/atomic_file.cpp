#include "atomic_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace boilcht::output {

void replace_atomically(const std::filesystem::path& target,
                        const std::function<void(const std::filesystem::path& temporary)>& writer) {
  std::filesystem::path temporary = target;
  temporary += fmt::format(".tmp{}", ::getpid());
  writer(temporary);
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(
        fmt::format("{}: cannot rename the finished file into place ({})", target.string(), reason));
  }
}

void write_file_atomically(const std::filesystem::path& target, const std::string& content) {
  replace_atomically(target, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", temporary.string()));
  });
}

}  // namespace boilcht::output

// Every output file is written under a temporary name in the same folder and renamed into
// place, so a killed run never leaves a truncated file (interface.md).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace boilcht::output {

// Writes `content` to `target` atomically. Throws std::runtime_error on I/O failure.
void write_file_atomically(const std::filesystem::path& target, const std::string& content);

// Lets `writer` create the file at a temporary path, then renames it onto `target`.
void replace_atomically(const std::filesystem::path& target,
                        const std::function<void(const std::filesystem::path& temporary)>& writer);

}  // namespace boilcht::output

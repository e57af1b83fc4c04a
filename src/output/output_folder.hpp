// The output folder of a run: a folder holding an earlier run is refused (its frames would mix
// with the new ones) unless the user asked to overwrite it, which clears the earlier outputs.
#pragma once

#include <filesystem>

namespace boilcht::output {

// Throws InputError when `dir` holds an earlier run's outputs and !overwrite; with overwrite
// removes exactly those outputs (a user's other files stay).
void prepare_output_folder(const std::filesystem::path& dir, bool overwrite);

}  // namespace boilcht::output

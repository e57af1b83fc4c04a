// A ParaView collection (.pvd): the list of complete frames with their simulated times.
// Rewritten atomically after each frame, so it never names a frame that is not on disk.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace boilcht::output {

class PvdCollection {
 public:
  explicit PvdCollection(std::filesystem::path file) : file_(std::move(file)) {}
  // `relative_frame` is the frame's path relative to the .pvd's folder.
  void add_frame(double time_s, const std::string& relative_frame);
  // Restart: the frames already on disk, listed again at the next add_frame.
  void resume(std::vector<std::pair<double, std::string>> entries) { entries_ = std::move(entries); }

 private:
  std::filesystem::path file_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace boilcht::output

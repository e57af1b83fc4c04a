// checkpoint.bin: what `boilcht run --restart OUT_DIR` continues from. Binary, this machine's byte
// order: a magic line, the format version, the payload and an FNV-1a 64 checksum of all before it.
// Written atomically (temporary name, then renamed).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace boilcht::output {

constexpr std::uint32_t checkpoint_version = 1;

struct RunCheckpoint {
  std::uint64_t scene_fingerprint = 0;  // FNV-1a of the resolved scene: a restart runs the same scene
  std::uint64_t frames_written = 0;     // frames (and rows) on disk, all before time_s
  double time_s = 0.0;
  std::int64_t windows = 0;
  std::int64_t heater_steps = 0;        // CVODE steps before the checkpoint (the cumulative column)
  std::vector<double> heater_state;     // HeaterCheckpoint::state
  std::vector<double> heater_top_flux_W_m2;
};

std::uint64_t fnv1a(const std::string& bytes);

void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& checkpoint);
// Throws std::invalid_argument saying why (missing, another version, corrupt, another scene).
RunCheckpoint read_checkpoint(const std::filesystem::path& file, std::uint64_t scene_fingerprint);

}  // namespace boilcht::output
